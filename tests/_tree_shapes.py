"""Hypothesis strategy for the shapes of random THEN/AND/OR trees, shared by the property tests.

A shape is ``"leaf"`` or ``(kind, [shape, ...])``; THEN and AND take one child or
more, OR at least two (the recipe format's own minimums).
"""

from __future__ import annotations

from typing import Any

from hypothesis import strategies as st

Shape = Any


def tree_shapes(max_children: int, max_leaves: int) -> st.SearchStrategy[Shape]:
    return st.recursive(
        st.just("leaf"),
        lambda inner: st.one_of(
            st.tuples(st.sampled_from(["then", "and"]), st.lists(inner, min_size=1, max_size=max_children)),
            st.tuples(st.just("or"), st.lists(inner, min_size=2, max_size=max_children)),
        ),
        max_leaves=max_leaves,
    )
