"""Compare texts that carry simulated measurements: words exact, decimals within a tolerance.

A physics run's numbers (times, potentials, tilts, placement errors) move in
their last digits with the floating-point paths that numpy, BLAS and Bullet
take on a given CPU and release.  What a golden file pins about such a run is
its account: which robot did which action in which order, every status, every
count.  So the words, the integers and the layout's order stay exact, and only
numbers with a decimal point may drift, by at most ``atol + rtol * |expected|``.
Whitespace runs compare as one space: a number that gains a digit shifts its
column's padding.
"""

from __future__ import annotations

import re

ATOL = 0.01
RTOL = 0.02

_TOKEN = re.compile(r"(?<![\w.])-?\d+\.\d+(?![\w.])|\s+|[^\s\d.-]+|.", re.S)
_DECIMAL = re.compile(r"-?\d+\.\d+")


def _tokens(text: str) -> list[str]:
    return [" " if t.isspace() else t for t in _TOKEN.findall(text)]


def mismatch(expected: str, actual: str, atol: float = ATOL, rtol: float = RTOL) -> str | None:
    """Where ``actual`` departs from ``expected`` beyond a measurement's drift, or None when it does not."""
    want, got = _tokens(expected), _tokens(actual)
    for i, (w, g) in enumerate(zip(want, got)):
        if w == g:
            continue
        if _DECIMAL.fullmatch(w) and _DECIMAL.fullmatch(g) and abs(float(w) - float(g)) <= atol + rtol * abs(float(w)):
            continue
        context = "".join(want[max(0, i - 12):i])
        return f"after {context!r}: expected {w!r}, got {g!r}"
    if len(want) != len(got):
        return f"expected {len(want)} tokens, got {len(got)}"
    return None


KEY_ATOL = {"tilt_deg": 1.0}
"""Wider margins for measurements that are noisier than their rounding: an object's tilt after
placing moves by tenths of a degree with the contact solver's path."""


def json_mismatch(expected: object, actual: object, where: str = "$") -> str | None:
    """Like :func:`mismatch`, for parsed JSON: keys, strings, booleans and integers exact, floats within tolerance."""
    if isinstance(expected, dict) and isinstance(actual, dict):
        if list(expected) != list(actual):
            return f"{where}: keys {list(expected)} != {list(actual)}"
        for key, value in expected.items():
            if isinstance(value, float) and isinstance(actual[key], (int, float)) and key in KEY_ATOL:
                if abs(value - actual[key]) > KEY_ATOL[key]:
                    return f"{where}.{key}: expected {value}, got {actual[key]}"
                continue
            problem = json_mismatch(value, actual[key], f"{where}.{key}")
            if problem:
                return problem
        return None
    if isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            return f"{where}: {len(expected)} items, got {len(actual)}"
        for i, (w, g) in enumerate(zip(expected, actual)):
            problem = json_mismatch(w, g, f"{where}[{i}]")
            if problem:
                return problem
        return None
    if isinstance(expected, float) and isinstance(actual, (int, float)) and not isinstance(actual, bool):
        if abs(expected - actual) <= ATOL + RTOL * abs(expected):
            return None
    elif type(expected) is type(actual) and expected == actual:
        return None
    return f"{where}: expected {expected!r}, got {actual!r}"
