"""Gradient-boosted trees for the decision, fitted by scikit-learn and kept as htask's own arrays.

Why scikit-learn: boosting is the fit of many small trees to the gradient
of the log loss, with subsampling and leaf-size limits against overfitting;
scikit-learn's ``GradientBoostingClassifier`` does it well and is seeded.
Only the calibration needs it (``pip install -e '.[calibrate]'``): the fitted
trees are copied out of its public ``tree_`` arrays into
:class:`htask.agent.model.BoostedTrees`, which htask evaluates itself, so
``htask say`` never imports it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from htask.agent.model import LEAF, BoostedTrees, Tree


@dataclass(frozen=True)
class TreeConfig:
    """One setting of the boosting's sizes: how many trees, how deep, how much each counts."""

    trees: int
    depth: int
    rate: float
    min_leaf: int = 10
    subsample: float = 0.8
    seed: int = 0

    @property
    def name(self) -> str:
        return f"trees{self.trees}-depth{self.depth}-rate{self.rate}"


TREE_CONFIGS = (TreeConfig(150, 3, 0.05), TreeConfig(300, 4, 0.03), TreeConfig(300, 5, 0.03))
"""The sizes the calibration tries, chosen by cross-validated log loss like the logistic penalty.  No more than
300 trees of depth 5: on ten blocks 400 or 500 trees gained under 0.002 in log loss, and each tree is a few
kilobytes of ``decision.json`` and a level of work per remark."""


def fit_boosted(features: Sequence[str], X: Sequence[Sequence[float]], y: Sequence[int],
                config: TreeConfig) -> BoostedTrees:
    """Boosted trees on base rows ``X`` (their first column, the bias, is constant and never split on)."""
    import numpy as np
    from sklearn.ensemble import GradientBoostingClassifier

    A = np.asarray(X, dtype=float).reshape(len(X), -1)
    t = np.asarray(y, dtype=int)
    booster = GradientBoostingClassifier(n_estimators=config.trees, max_depth=config.depth,
                                         learning_rate=config.rate, min_samples_leaf=config.min_leaf,
                                         subsample=config.subsample, random_state=config.seed)
    booster.fit(A, t)
    trees = tuple(_tree(estimator.tree_) for estimator in booster.estimators_[:, 0])
    # The log-odds before any tree: what the booster's raw score is less the trees' sum, on any row.
    raw = float(booster.decision_function(A[:1])[0])
    base_score = raw - config.rate * sum(tree.output(A[0].astype(np.float32).tolist()) for tree in trees)
    return BoostedTrees(tuple(features), base_score, config.rate, trees)


def _tree(tree) -> Tree:  # noqa: ANN001 - sklearn.tree._tree.Tree
    """htask's copy of a fitted tree.  scikit-learn compares single-precision inputs with double-precision
    thresholds; the largest single-precision value at or below a threshold sends every such input the same
    way, and is written in fewer digits."""
    import numpy as np

    leaf = tree.children_left == -1
    feature = [LEAF if is_leaf else int(f) for f, is_leaf in zip(tree.feature, leaf)]
    threshold = []
    for t, is_leaf in zip(tree.threshold, leaf):
        below = np.float32(t)
        if float(below) > t:
            below = np.nextafter(below, np.float32(-np.inf))
        threshold.append(0.0 if is_leaf else float(below))
    return Tree(tuple(feature), tuple(threshold),
                tuple(int(v) for v in tree.children_left), tuple(int(v) for v in tree.children_right),
                tuple(float(v) for v in tree.value[:, 0, 0]))
