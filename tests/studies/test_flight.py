"""FLIGHT.toml loading (hp67.studies.flight) and register placement for programs 1 and 2.

The register columns below are appendix G's "Input storage" columns of the
program 1 and program 2 check cases, as printed (with the storage maps of
appendixes A and B naming what each register holds).
"""

from __future__ import annotations

import pytest

from hp67.studies import flight as F
from hp67.studies import reference as ref

# Appendix G, check case for program 1: input storage.
PROGRAM1_REGISTERS = {
    "R0": "10.463784", "R1": "90909.1", "R2": "1.2929", "R3": "-0.000248411", "R4": "-1.115",
    "R5": "9.80665", "R6": "77.12", "R7": "-0.052359878", "R8": "2.0", "R9": "0.0",
    "S0": "0.529", "S1": "4.87", "S2": "0.283", "S3": "0.0889", "S4": "0.038",
    "S5": "0.0", "S6": "0.0", "S7": "-0.241", "S8": "-0.707", "S9": "0.0",
    "A": "7.0104", "B": "267.1", "C": "7.03", "D": "0.705", "E": "0.0", "I": "20",
}

# Appendix G, check case for program 2: input storage.
PROGRAM2_REGISTERS = {
    "R0": "9.80665", "R1": "77.12", "R2": "1.2929", "R3": "267.1", "R4": "43.4",
    "R5": "6.559296", "R6": "2.0", "R7": "-0.5", "R8": "-1.28016", "R9": "12.249912",
    "S0": "-0.057", "S1": "0.173", "S2": "-0.0182", "S3": "0.0", "S4": "-0.21",
    "S5": "-0.111", "S6": "0.0614", "S7": "0.0", "S8": "-0.866", "S9": "0.0",
    "A": "90909.1", "B": "0.0881", "C": "-0.052359878", "D": "0.0539", "E": "0.0", "I": "24",
}


def test_program1_registers_are_the_check_case():
    assert F.registers_for_program1(F.default_longitudinal()) == PROGRAM1_REGISTERS


def test_program2_registers_are_the_check_case():
    assert F.registers_for_program2(F.default_lateral()) == PROGRAM2_REGISTERS


def test_registers_come_in_storage_map_order():
    order = [f"R{n}" for n in range(10)] + [f"S{n}" for n in range(10)] + list("ABCDE") + ["I"]
    assert list(F.registers_for_program1(F.default_longitudinal())) == order
    assert list(F.registers_for_program2(F.default_lateral())) == order


def test_defaults_are_the_check_case_airplane():
    """The default flights give appendix G's outputs (a3 of program 1, with errata; b13 of program 2)."""
    assert f'{ref.longitudinal(F.default_longitudinal())["outputs"]["a3"]:.7f}' == "1.3980958"
    assert f'{ref.lateral(F.default_lateral())["program2"]["b13"]:.7f}' == "-0.1278111"


def test_defaults_are_fresh_copies():
    d = F.default_lateral()
    d["U_ss"] = 1.0
    assert F.default_lateral()["U_ss"] == 77.12


@pytest.mark.parametrize("kind", F.KINDS)
def test_template_loads_back_to_the_default(kind, tmp_path):
    text = F.template(kind)
    path = tmp_path / "FLIGHT.toml"
    path.write_text(text, encoding="utf-8")
    flight = F.load_flight(path)
    assert flight["kind"] == kind
    if kind == "longitudinal":
        assert flight == F.default_longitudinal()
    elif kind == "lateral":
        assert flight == F.default_lateral()
    else:
        assert set(flight) - {"kind", "title"} == set(F.FIELDS)
        assert F.registers_for_program2(flight) == PROGRAM2_REGISTERS
        p1 = F.registers_for_program1(flight)
        assert {k: v for k, v in p1.items() if k != "R9"} == {k: v for k, v in PROGRAM1_REGISTERS.items() if k != "R9"}
        assert p1["R9"] == "-0.5"  # sigma_w of the lateral case


@pytest.mark.parametrize("kind", F.KINDS)
def test_template_comments_every_input(kind):
    text = F.template(kind)
    for name in F.fields_for(kind):
        line = next(ln for ln in text.splitlines() if ln.startswith(f"{name} ="))
        assert "#" in line and F.FIELDS[name][0] in line


def test_fields_for_kinds():
    lon, lat = set(F.fields_for("longitudinal")), set(F.fields_for("lateral"))
    assert len(lon) == 22 and len(lat) == 24  # registers of programs 1 and 2 less the constants
    assert lon & lat == {"U_ss", "gamma_ss", "sigma_u", "sigma_w", "g", "rho", "m", "S"}
    assert set(F.fields_for("both")) == lon | lat == set(F.FIELDS)


# --- strictness -------------------------------------------------------------


def lateral_text(**changes) -> str:
    lines = []
    for ln in F.template("lateral").splitlines():
        key = ln.split("=")[0].strip() if "=" in ln and not ln.startswith("#") else None
        if key in changes:
            if changes[key] is None:
                continue
            ln = f"{key} = {changes[key]}"
        lines.append(ln)
    return "\n".join(lines) + "\n"


def load_error(text: str) -> F.FlightInputError:
    with pytest.raises(F.FlightInputError) as info:
        F.loads_flight(text, file="FLIGHT.toml")
    err = info.value
    assert "\n" not in str(err)
    return err


def test_missing_field():
    err = load_error(lateral_text(k_Z=None))
    assert err.field == "k_Z" and "k_Z" in str(err) and "missing" in str(err)


def test_unknown_field_names_its_line():
    text = lateral_text() + "C_n_q = 0.1\n"
    err = load_error(text)
    assert err.field == "C_n_q" and "unknown" in str(err)
    assert str(err).startswith(f"FLIGHT.toml:{len(text.splitlines())}: C_n_q:")


def test_field_of_the_other_kind_is_rejected():
    err = load_error(lateral_text() + "C_L_alpha = 4.87\n")
    assert err.field == "C_L_alpha" and "not an input of a lateral flight" in str(err)


@pytest.mark.parametrize("value", ['"77.12"', "true", "[77.12]", "nan", "inf", "-inf"])
def test_non_numeric_or_non_finite_value(value):
    err = load_error(lateral_text(U_ss=value))
    assert err.field == "U_ss"


def test_integer_values_are_numbers():
    flight = F.loads_flight(lateral_text(C_Y_betadot="0"))
    assert flight["C_Y_betadot"] == 0.0 and isinstance(flight["C_Y_betadot"], float)


@pytest.mark.parametrize("gamma", ["0.2", "-0.17454", "0.17454"])
def test_lateral_gamma_outside_the_valid_range(gamma):
    err = load_error(lateral_text(gamma_ss=gamma))
    assert err.field == "gamma_ss" and "-0.17453..0.17453" in str(err)


@pytest.mark.parametrize("gamma", ["0.17453", "-0.17453", "0.0"])
def test_lateral_gamma_at_the_limits(gamma):
    assert F.loads_flight(lateral_text(gamma_ss=gamma))["gamma_ss"] == float(gamma)


def test_longitudinal_gamma_is_not_limited():
    text = F.template("longitudinal").replace("gamma_ss = -0.052359878", "gamma_ss = 0.3")
    assert F.loads_flight(text)["gamma_ss"] == 0.3


def test_gamma_limit_also_guards_program2_registers():
    flight = dict(F.default_lateral(), gamma_ss=0.2)
    with pytest.raises(F.FlightInputError) as info:
        F.registers_for_program2(flight)
    assert info.value.field == "gamma_ss"


@pytest.mark.parametrize("field", ["m", "rho", "S", "b", "U_ss", "g", "k_X", "k_Z"])
def test_non_positive_physical_inputs(field):
    err = load_error(lateral_text(**{field: "0.0"}))
    assert err.field == field and "positive" in str(err)


def test_negative_k_XZ_is_allowed():
    """Storage map of program 2: 'If k_XZ is imaginary, enter k_XZ as a negative number.'"""
    assert F.loads_flight(lateral_text(k_XZ="-1.28016"))["k_XZ"] == -1.28016


def test_zero_C_L_alpha():
    text = F.template("longitudinal").replace("C_L_alpha = 4.87", "C_L_alpha = 0")
    err = load_error(text)
    assert err.field == "C_L_alpha"


def test_kind_is_required_and_checked():
    text = F.template("lateral")
    assert load_error(text.replace('kind = "lateral"', "")).field == "kind"
    assert load_error(text.replace('kind = "lateral"', 'kind = "sideways"')).field == "kind"


def test_tables_are_rejected():
    err = load_error(lateral_text() + "[extra]\nx = 1\n")
    assert err.field == "extra"


def test_bad_toml_and_missing_file(tmp_path):
    err = load_error("U_ss = = 3\n")
    assert err.field is None and "TOML" in str(err)
    with pytest.raises(F.FlightInputError) as info:
        F.load_flight(tmp_path / "nope.toml")
    assert info.value.field is None and "nope.toml" in str(info.value)


def test_registers_need_the_programs_inputs():
    with pytest.raises(F.FlightInputError) as info:
        F.registers_for_program1(F.default_lateral())
    assert info.value.field in F.fields_for("longitudinal")
    with pytest.raises(F.FlightInputError):
        F.registers_for_program2(F.default_longitudinal())


def test_flight_input_error_is_an_input_error():
    from hp67.core.errors import InputError

    err = F.FlightInputError("U_ss", "must be positive, not -1.0", file="f.toml", line=3)
    assert isinstance(err, InputError)
    assert str(err) == "f.toml:3: U_ss: must be positive, not -1.0"
    assert err.field == "U_ss"


# --- value strings ----------------------------------------------------------


@pytest.mark.parametrize("x, text", [
    (77.12, "77.12"), (2.0, "2.0"), (0.0, "0.0"), (-0.0, "0.0"), (-0.000248411, "-0.000248411"),
    (1e-05, "0.00001"), (90909.1, "90909.1"),
    (0.12345678905, "0.1234567891"),      # 10 significant digits, half away from zero
    (-0.12345678905, "-0.1234567891"),
    (123456789012.0, "1.23456789E+11"), (-2.5e-11, "-2.5E-11"),
])
def test_value_string(x, text):
    assert F.value_string(x) == text
