"""A small logistic regression: the probability that the skill Algorithm 1 proposes is what the person wants.

Fitted by Newton's method (iteratively reweighted least squares) with an L2
penalty on every weight but the bias; numpy is all it needs.  The fit, the
cross-validation that picks the penalty and the act/offer thresholds, and the
file it is kept in are :mod:`bench.calibrate_decision`'s; this module only
fits and predicts.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

MAX_NEWTON_STEPS = 50
TOLERANCE = 1e-8


@dataclass(frozen=True)
class Logistic:
    """Weights over named features (the first is the bias)."""

    features: tuple[str, ...]
    weights: tuple[float, ...]

    def probability(self, x: Sequence[float]) -> float:
        z = float(np.dot(np.asarray(self.weights), np.asarray(x, dtype=float)))
        return float(1.0 / (1.0 + np.exp(-np.clip(z, -40.0, 40.0))))

    def to_json(self) -> dict[str, float]:
        return {name: round(w, 6) for name, w in zip(self.features, self.weights)}


def fit(features: Sequence[str], X: Sequence[Sequence[float]], y: Sequence[int], penalty: float) -> Logistic:
    """Maximum penalised likelihood; ``penalty`` is the L2 strength (the bias is not penalised)."""
    A = np.asarray(X, dtype=float)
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
