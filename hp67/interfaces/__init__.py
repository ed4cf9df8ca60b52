"""The front ends over the calculator: each a thin shell over its API."""
