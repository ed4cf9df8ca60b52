"""LN, LOG, eˣ, 10ˣ and yˣ as the HP-67 firmware computes them.

Both directions use Meggitt's pseudo-division and pseudo-multiplication by
the factors 1 + 10⁻ᵏ, on the 13-digit internal numbers of
:mod:`hp67.core.internal`; the constants ln(1 + 10⁻ᵏ) are the firmware's own
(rounded to 12 digits at their scale).  The forms were measured on the HP-67
microcode and checked against it on thousands of random arguments
(docs/number-model.md):

* **ln x**, x = M·10ᵉ.  With e = 0 the firmware works on z = (M − 1)/M (one
  13-digit division); otherwise on z = 1 − M/10, exactly, which gives
  ln(10/M); ln x is then −ln(10/M) for e = −1 and (ln 10 − ln(10/M)) + e·ln 10
  or −(ln(10/M) + (−e−1)·ln 10) otherwise.  Only z of the e = 0 and e = −1
  paths is normalised first, so the other paths lose digits for M near 10.
  The digits of z are then taken out factor by factor (7 stages, never past
  k = 11) and the ln(1 + 10⁻ᵏ) summed back.
* **eᵛ**: v (13 or 14 digits) is cut to 12 decimals, reduced modulo the
  13-digit ln 10, the remainder divided down by the ln(1 + 10⁻ᵏ), k = 0…6, and
  the product of the factors rebuilt on 13 digits.
* **10ˣ** is e^(ln 10 · x) and **yˣ** is e^(ln y · x), the products formed by
  the 13-by-10-digit multiply and kept with their carry digit; **LOG** is
  ln x / ln 10 by the 13-digit divide.
"""

from __future__ import annotations

from decimal import Decimal

from . import internal as W

TOP = W.TOP
LN10 = 2302585092994  # ln 10 to 13 digits
#: ln(1 + 10⁻ᵏ)·10¹²⁺ᵏ as the firmware holds them (k = 0 is ln 2).
LN_STEP = (693147180560, 953101798043, 995033085317, 999500333084, 999950003333,
           999995000033, 999999500000, 999999950000, 999999995000, 999999999500,
           999999999950, 999999999995, 999999999999)


def _log_digits(w: int, first: int) -> int:
    """Σ qₖ·ln(1+10⁻ᵏ) + remainder for the complement w = 1 − 1/M at stage ``first``.

    ``w`` is scaled by 10¹²⁺ᶠⁱʳˢᵗ; the result is ln M scaled the same way.
    """
    last = min(first + 6, 11)
    counts = []
    for k in range(first, last + 1):
        s = 10**k
        n = 0
        t = w + w // s
        while t >= TOP:  # the factor still fits: take it out
            w = t - TOP
            n += 1
            t = w + w // s
        counts.append(n)
        w *= 10
    acc = w
    for k in range(last, first - 1, -1):
        acc = acc // 10 + counts[k - first] * LN_STEP[k]
    return acc


def _ten_over(m: int, normalise: bool) -> tuple[int, int]:
    """ln(10/M) as (digits, stage), from z = 1 − M/10 taken exactly."""
    z = 10 * TOP - (m - m % 1000)
    first = 0
    while normalise and z < TOP:
        z *= 10
        first += 1
    return _log_digits(z // 10, first), first


def _with_decades(acc: int, n: int) -> tuple[int, int]:
    """acc + n·ln 10 by the firmware's multiply-accumulate (n < 100)."""
    if n < 10:
        return W.normal(acc + n * LN10, 0)
    return W.normal((acc + n % 10 * LN10) // 10 + n // 10 * LN10, 1)


def ln_wide(x: Decimal) -> tuple[int, int, int]:
    """(sign, m, e) of ln x on 13 digits, x > 0; (0, 0, 0) for x = 1."""
    _, m, e = W.wide(x)
    if e == 0:
        if m == TOP:
            return 0, 0, 0
        d, de = W.normal(m - TOP, 0)
        q, shift = W.divide(d, m)
        first = -(de + shift) - 1
        return (0, *W.normal(_log_digits(q // 10, first), -first))
    digits, first = _ten_over(m, e == -1)
    if e == -1:
        return (1, *W.normal(digits, -first))
    if e > 0:
        return (0, *_with_decades(LN10 - digits, e))
    return (1, *_with_decades(digits, -e - 1))


def exp_wide(sign: int, m: int, e: int) -> tuple[int, int]:
    """e^(±m·10^(e−12)) as (13-digit mantissa, exponent); m may carry a 14th digit."""
    v = W.fixed12(m, e)  # |v| cut to 12 decimals, ×10¹²
    decades, r = divmod(v, LN10)
    if sign:
        decades = -decades
        if r:
            decades, r = decades - 1, LN10 - r
    counts = []
    for step in LN_STEP[:7]:  # how many times each ln(1 + 10⁻ᵏ) goes into r
        n, r = divmod(r, step)
        counts.append(n)
        r *= 10
    p = r // 10  # the product so far, less one
    for k in range(6, -1, -1):
        s = 10**k
        for _ in range(counts[k]):
            p = p + p // s + TOP
        if k:
            p //= 10
    return p + TOP, decades


def _exp_of(sign: int, m: int, e: int) -> Decimal:
    """e^v for a wide v, saturating far outside the range."""
    if m and e > 3:  # |v| >= 10000: the firmware would overflow or underflow
        return Decimal("1E+1000") if not sign else Decimal(0)
    if m == 0:
        return Decimal(1)
    mant, decades = exp_wide(sign, m, e)
    return W.result(0, mant, decades)


def ln(x: Decimal) -> Decimal:
    """LN for x > 0 (unclamped)."""
    sign, m, e = ln_wide(x)
    return W.result(sign, m, e) if m else Decimal(0)


def log10(x: Decimal) -> Decimal:
    """LOG for x > 0 (unclamped)."""
    sign, m, e = ln_wide(x)
    if not m:
        return Decimal(0)
    q, shift = W.divide(m, LN10)
    return W.result(sign, q, e + shift)


def exp(x: Decimal) -> Decimal:
    """eˣ (unclamped; huge results come back above the range)."""
    if not x:
        return Decimal(1)
    return _exp_of(*W.wide(x))


def _times(sign: int, m: int, e: int, x: Decimal) -> tuple[int, int, int]:
    """(±m·10^(e−12)) · x with the 13-by-10-digit multiply, keeping the carry digit."""
    xs, xm, xe = W.wide(x)
    return sign ^ xs, W.multiply(m, xm, first=3), e + xe


def pow10(x: Decimal) -> Decimal:
    """10ˣ (unclamped)."""
    if not x:
        return Decimal(1)
    return _exp_of(*_times(0, LN10, 0, x))


def power(y: Decimal, x: Decimal) -> Decimal:
    """|y|ˣ for y ≠ 0 (unclamped)."""
    sign, m, e = ln_wide(abs(y))
    if not m or not x:
        return Decimal(1)
    return _exp_of(*_times(sign, m, e, x))
