"""Compare texts that carry measurements: words exact, decimals within a tolerance.

Two kinds of numbers move in their last digits from one machine to another
with nothing wrong:

* a physics run's (times, potentials, tilts, placement errors), with the
  floating-point paths that numpy, BLAS and Bullet take on a given CPU and
  release (:data:`PHYSICS`);
* similarity scores, which come from single-precision walks over 2.7 million
  edges: numpy and SciPy sum them in the order of the SIMD instructions the
  CPU has (AVX-512 or AVX2), so the seventh significant digit moves, and a
  printed sixth decimal can round the other way (:data:`WALK`).

What a golden file pins about such output is its account: which words, which
skill, which robot did which action in which order, every status, every
count.  So the words, the integers and the layout's order stay exact, and only
numbers with a decimal point may move, by at most ``atol + rtol * |expected|``
plus one unit of the expected number's last printed digit (the rounding of a
value that sits on a boundary).  Whitespace runs compare as one space: a
number that gains a digit shifts its column's padding.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Tolerance:
    atol: float
    rtol: float
    key_atol: dict[str, float] = field(default_factory=dict)
    """Wider absolute margins for JSON keys that are noisier than the rest."""

    def allows(self, expected: float, actual: float, shown: str, key: str | None = None) -> bool:
        """Whether ``actual`` is within the margin of ``expected``, printed as ``shown``."""
        if key in self.key_atol:
            return abs(expected - actual) <= self.key_atol[key]
        return abs(expected - actual) <= self.atol + self.rtol * abs(expected) + _last_place(shown)


def _last_place(shown: str) -> float:
    """One unit of the last digit of a number as printed ("0.096" -> 0.001); 0 for exponents and integers."""
    if "e" in shown.lower() or "." not in shown:
        return 0.0
    return 10.0 ** -len(shown.rsplit(".", 1)[1])


PHYSICS = Tolerance(0.01, 0.02, {"tilt_deg": 1.0})
"""A simulated run: 0.01 + 2%; an object's tilt after placing moves by tenths of a degree with the
contact solver's path, so it gets 1 degree."""

WALK = Tolerance(0.0, 1e-4)
"""Similarity scores, probabilities and lifts of single-precision walks: 0.01%."""

_TOKEN = re.compile(r"(?<![\w.])-?\d+\.\d+(?![\w.])|\s+|[^\s\d.-]+|.", re.S)
_DECIMAL = re.compile(r"-?\d+\.\d+")


def _tokens(text: str) -> list[str]:
    return [" " if t.isspace() else t for t in _TOKEN.findall(text)]


def mismatch(expected: str, actual: str, tolerance: Tolerance = PHYSICS) -> str | None:
    """Where ``actual`` departs from ``expected`` beyond a measurement's drift, or None when it does not."""
    want, got = _tokens(expected), _tokens(actual)
    for i, (w, g) in enumerate(zip(want, got)):
        if w == g:
            continue
        if _DECIMAL.fullmatch(w) and _DECIMAL.fullmatch(g) and tolerance.allows(float(w), float(g), w):
            continue
        context = "".join(want[max(0, i - 12):i])
        return f"after {context!r}: expected {w!r}, got {g!r}"
    if len(want) != len(got):
        return f"expected {len(want)} tokens, got {len(got)}"
    return None


def json_mismatch(expected: object, actual: object, tolerance: Tolerance = PHYSICS, where: str = "$",
                  key: str | None = None) -> str | None:
    """Like :func:`mismatch`, for parsed JSON: keys, strings, booleans and integers exact, floats within tolerance."""
    if isinstance(expected, dict) and isinstance(actual, dict):
        if list(expected) != list(actual):
            return f"{where}: keys {list(expected)} != {list(actual)}"
        for name, value in expected.items():
            problem = json_mismatch(value, actual[name], tolerance, f"{where}.{name}", name)
            if problem:
                return problem
        return None
    if isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            return f"{where}: {len(expected)} items, got {len(actual)}"
        for i, (w, g) in enumerate(zip(expected, actual)):
            problem = json_mismatch(w, g, tolerance, f"{where}[{i}]", key)
            if problem:
                return problem
        return None
    if isinstance(expected, float) and isinstance(actual, (int, float)) and not isinstance(actual, bool):
        if tolerance.allows(expected, float(actual), repr(expected), key):
            return None
    elif type(expected) is type(actual) and expected == actual:
        return None
    return f"{where}: expected {expected!r}, got {actual!r}"
