"""The decision's models: the probability that the skill Algorithm 1 proposes is what the person wants.

Two families, one interface (``features``, ``probability(x)``, ``to_json()``):

* :class:`Logistic`, a small logistic regression fitted here by Newton's
  method (iteratively reweighted least squares) with an L2 penalty on every
  weight but the bias; numpy is all it needs.  Evidence often counts only
  together - a bodily sensation is a need when the speaker feels it now, not
  when it is narrated of last week - so it may also weigh *crossed*
  features, named ``a*b``: the product of the base features ``a`` and ``b``.
  It is given the base vector (the evidence's
  :data:`htask.agent.evidence.FEATURES` values) and crosses it itself, so
  the crossings are part of the fitted model, not of the evidence.
* :class:`BoostedTrees`, gradient-boosted regression trees over the base
  features, which find such interactions (and thresholds on lift and lead)
  without being told which pairs to cross.  They are fitted by
  scikit-learn at calibration time (:mod:`bench.boosting`) and kept as
  plain arrays, so htask evaluates them with no dependency beyond Python.

Which family decides, and with which penalty or tree sizes, is
:mod:`bench.calibrate_decision`'s choice (the lowest cross-validated log
loss); this module only fits the logistic model and predicts.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np

LOGISTIC = "logistic"
BOOSTED_TREES = "boosted_trees"
KINDS = (LOGISTIC, BOOSTED_TREES)
"""The model families a decision file may hold (its entries' ``kind``; an entry without one is logistic)."""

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
    kind = LOGISTIC

    @cached_property
    def _crossing(self) -> tuple[int, tuple[tuple[int, int], ...]]:
        return crossing(self.features)  # read once: a decision asks for one probability, a calibration for many

    def probability(self, x: Sequence[float]) -> float:
        """P(right) for the base vector ``x`` (crossed by the model's own crossings)."""
        z = float(np.dot(np.asarray(self.weights), _crossed_rows([x], *self._crossing)[0]))
        return float(1.0 / (1.0 + np.exp(-np.clip(z, -40.0, 40.0))))

    def to_json(self) -> dict[str, float]:
        return {name: round(w, 6) for name, w in zip(self.features, self.weights)}


LEAF = -1
"""A tree node's feature index when the node is a leaf."""


def single(value: float) -> float:
    """``value`` rounded to single precision, the precision trees compare in."""
    return float(np.float32(value))


@dataclass(frozen=True)
class Tree:
    """One regression tree as parallel arrays, node 0 the root: a node sends ``x`` left when
    ``x[feature] <= threshold``, right otherwise, and a leaf (``feature == LEAF``) outputs ``value``.

    Thresholds are single-precision values (:func:`single`), and so are the inputs compared with them."""

    feature: tuple[int, ...]
    threshold: tuple[float, ...]
    left: tuple[int, ...]
    right: tuple[int, ...]
    value: tuple[float, ...]

    def __post_init__(self) -> None:
        n = len(self.feature)
        if not n or any(len(a) != n for a in (self.threshold, self.left, self.right, self.value)):
            raise ValueError("a tree's arrays must be non-empty and of one length")
        for node, f in enumerate(self.feature):
            if f < LEAF:
                raise ValueError(f"node {node} of a tree splits on feature {f}, which no vector has")
            if f != LEAF and not (node < self.left[node] < n and node < self.right[node] < n):
                raise ValueError(f"node {node} of a tree points outside it, or back up it")

    def output(self, x: Sequence[float]) -> float:
        node = 0
        feature, threshold = self.feature, self.threshold
        while feature[node] != LEAF:
            node = self.left[node] if x[feature[node]] <= threshold[node] else self.right[node]
        return self.value[node]

    def to_json(self) -> dict[str, list[Any]]:
        """The arrays, a threshold in the fewest digits that name its single-precision value, a leaf's value in
        six significant digits (a tree's output is one of many small steps)."""
        return {"feature": list(self.feature), "threshold": [float(str(np.float32(t))) for t in self.threshold],
                "left": list(self.left), "right": list(self.right), "value": [float(f"{v:.6g}") for v in self.value]}

    @classmethod
    def from_json(cls, doc: dict[str, Any]) -> Tree:
        return cls(tuple(int(f) for f in doc["feature"]), tuple(single(float(t)) for t in doc["threshold"]),
                   tuple(int(i) for i in doc["left"]), tuple(int(i) for i in doc["right"]),
                   tuple(float(v) for v in doc["value"]))


@dataclass(frozen=True)
class BoostedTrees:
    """Gradient-boosted trees over the base features: P = sigmoid(base_score + rate * sum of the trees' outputs).

    The trees compare single-precision values, as scikit-learn's do when it
    fits them: a threshold lies between two float32 values of the training
    rows, and a float64 input could fall on the other side of it.
    """

    features: tuple[str, ...]
    base_score: float
    rate: float
    trees: tuple[Tree, ...]
    kind = BOOSTED_TREES

    def __post_init__(self) -> None:
        width = len(self.features)
        if any(f >= width for tree in self.trees for f in tree.feature):
            raise ValueError("a tree splits on a feature the model does not have")

    @cached_property
    def _packed(self) -> tuple[np.ndarray, ...]:
        """All trees' nodes in flat arrays (tree ``t``'s node ``n`` at ``t * width + n``), each leaf a node whose
        children are itself: one probability then walks every tree at once, a level per step, with no test
        for leaves (about 40 microseconds for 300 trees, where a tree at a time in Python takes 200)."""
        width = max(len(t.feature) for t in self.trees)
        feature, threshold, left, right, value = (np.zeros(len(self.trees) * width, dtype=d)
                                                  for d in (np.int64, np.float64, np.int64, np.int64, np.float64))
        for t, tree in enumerate(self.trees):
            at = t * width
            for node, f in enumerate(tree.feature):
                here = at + node
                threshold[here], value[here] = tree.threshold[node], tree.value[node]
                if f == LEAF:
                    left[here] = right[here] = here  # whichever way the input goes, a leaf stays put
                else:
                    feature[here], left[here], right[here] = f, at + tree.left[node], at + tree.right[node]
        roots = np.arange(len(self.trees), dtype=np.int64) * width
        return feature, threshold, left, right, value, roots, np.int64(_depth(self.trees))

    def probability(self, x: Sequence[float]) -> float:
        """P(right) for the base vector ``x``."""
        z = self.base_score
        if self.trees:
            feature, threshold, left, right, value, node, depth = self._packed
            x32 = np.asarray(x, dtype=np.float32).astype(np.float64)
            for _ in range(int(depth)):
                node = np.where(x32[feature[node]] <= threshold[node], left[node], right[node])
            z += self.rate * float(value[node].sum())
        return float(1.0 / (1.0 + np.exp(-np.clip(z, -40.0, 40.0))))

    def to_json(self) -> dict[str, Any]:
        return {"base_score": round(self.base_score, 9), "rate": self.rate,
                "trees": [tree.to_json() for tree in self.trees]}

    @classmethod
    def from_json(cls, features: Sequence[str], doc: dict[str, Any]) -> BoostedTrees:
        return cls(tuple(features), float(doc["base_score"]), float(doc["rate"]),
                   tuple(Tree.from_json(t) for t in doc["trees"]))


def _depth(trees: Sequence[Tree]) -> int:
    """The most splits from a root to a leaf in any of ``trees``."""
    deepest = 0
    for tree in trees:
        level = {0: 0}
        for node, f in enumerate(tree.feature):  # children follow their parent (Tree checks it)
            if f != LEAF:
                level[tree.left[node]] = level[tree.right[node]] = level[node] + 1
        deepest = max(deepest, max(level.values()))
    return deepest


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
