"""A small logistic regression: the probability that the skill Algorithm 1 proposes is what the person wants.

Fitted by Newton's method (iteratively reweighted least squares) with an L2
penalty on every weight but the bias; numpy is all it needs.  The fit, the
cross-validation that picks the penalty and the act/offer thresholds, and the
file it is kept in are :mod:`bench.calibrate_decision`'s; this module only
fits and predicts.

Evidence often counts only together: a bodily sensation is a need when the
speaker feels it now, not when it is narrated of last week.  So a model may
also weigh *crossed* features, named ``a*b``: the product of the base
features ``a`` and ``b``.  A model is given the base vector (the evidence's
:data:`htask.agent.evidence.FEATURES` values) and crosses it itself, so the
crossings are part of the fitted model, not of the evidence.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

MAX_NEWTON_STEPS = 50
TOLERANCE = 1e-8


CROSS = "*"
"""Joins the two base features of a crossed feature's name (``bodily_state*first_person``)."""


def crossed(a: str, b: str) -> str:
    return f"{a}{CROSS}{b}"


def crossing(features: Sequence[str]) -> tuple[int, tuple[tuple[int, int], ...]]:
    """(how many base features, the base index pairs of the crossed ones) of a feature list whose crossed
    features come after its base ones; ValueError when a crossed name's parts are not base features."""
    base = [f for f in features if CROSS not in f]
    if list(features[:len(base)]) != base:
        raise ValueError("crossed features must follow the base features")
    at = {f: i for i, f in enumerate(base)}
    pairs = []
    for name in features[len(base):]:
        parts = name.split(CROSS)
        if len(parts) != 2 or not all(p in at for p in parts):
            raise ValueError(f"the crossed feature {name!r} is not two base features")
        pairs.append((at[parts[0]], at[parts[1]]))
    return len(base), tuple(pairs)


def inputs(features: Sequence[str], X: Sequence[Sequence[float]]) -> np.ndarray:
    """The model's input rows for base rows ``X``: each row's base values, then the products its crossings name."""
    return _crossed_rows(X, *crossing(features))


def _crossed_rows(X: Sequence[Sequence[float]], n: int, pairs: tuple[tuple[int, int], ...]) -> np.ndarray:
    A = np.asarray(X, dtype=float).reshape(len(X), -1)[:, :n]
    if not pairs:
        return A
    left, right = (np.array(side, dtype=int) for side in zip(*pairs))
    return np.hstack([A, A[:, left] * A[:, right]])


@dataclass(frozen=True)
class Logistic:
    """Weights over named features: the bias and the other base features, then any crossed ones (``a*b``)."""

    features: tuple[str, ...]
    weights: tuple[float, ...]

    @cached_property
    def _crossing(self) -> tuple[int, tuple[tuple[int, int], ...]]:
        return crossing(self.features)  # read once: a decision asks for one probability, a calibration for many

    def probability(self, x: Sequence[float]) -> float:
        """P(right) for the base vector ``x`` (crossed by the model's own crossings)."""
        z = float(np.dot(np.asarray(self.weights), _crossed_rows([x], *self._crossing)[0]))
        return float(1.0 / (1.0 + np.exp(-np.clip(z, -40.0, 40.0))))

    def to_json(self) -> dict[str, float]:
        return {name: round(w, 6) for name, w in zip(self.features, self.weights)}


def fit(features: Sequence[str], X: Sequence[Sequence[float]], y: Sequence[int], penalty: float) -> Logistic:
    """Maximum penalised likelihood over base rows ``X`` crossed as ``features`` says; ``penalty`` is the L2
    strength (the bias is not penalised)."""
    A = inputs(features, X)
    t = np.asarray(y, dtype=float)
    w = np.zeros(A.shape[1])
    ridge = np.full(A.shape[1], penalty)
    ridge[0] = 1e-6
    for _ in range(MAX_NEWTON_STEPS):
        p = 1.0 / (1.0 + np.exp(-np.clip(A @ w, -40.0, 40.0)))
        grad = A.T @ (p - t) + ridge * w
        hess = (A * (p * (1 - p))[:, None]).T @ A + np.diag(ridge)
        step = np.linalg.solve(hess, grad)
        w -= step
        if float(np.max(np.abs(step))) < TOLERANCE:
            break
    return Logistic(tuple(features), tuple(float(v) for v in w))


def log_loss(model: Logistic, X: Sequence[Sequence[float]], y: Sequence[int]) -> float:
    eps = 1e-12
    total = 0.0
    for x, t in zip(X, y):
        p = min(max(model.probability(x), eps), 1 - eps)
        total -= t * np.log(p) + (1 - t) * np.log(1 - p)
    return float(total / max(len(y), 1))
