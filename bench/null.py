"""The null: WordNet 3.0's example sentences, which ask the robot for nothing.

Issue 11 measures the false-act rate on a seeded sample of them
(:func:`evaluation_null`, ``python -m bench.policy_eval``).  The decision's
calibration keeps its act threshold within a budget of false starts on a
second sample (:func:`calibration_null`) that shares no sentence with the
first, so the evaluation's null stays unseen by the procedure.
"""

from __future__ import annotations

import random
from functools import lru_cache

NULL_SIZE = 1000
NULL_SEED = 7
"""The evaluation null: ``NULL_SIZE`` sentences drawn with this seed."""
CALIBRATION_NULL_SIZE = 1000
CALIBRATION_NULL_SEED = 17
"""The calibration null: as many again, drawn with this seed from the sentences the evaluation did not draw."""


@lru_cache(maxsize=1)
def _all_examples() -> tuple[str, ...]:
    """Every distinct example sentence of three words or more, sorted (a fixed population to draw from)."""
    from htask.ontology.wordnet_source import open_wordnet

    wn = open_wordnet()
    return tuple(sorted({e.strip() for s in wn.all_synsets() for e in s.examples() if len(e.split()) >= 3}))


def example_sentences(size: int, seed: int) -> list[str]:
    """A seeded sample of WordNet's example sentences, each once, in a fixed order."""
    found = list(_all_examples())
    return random.Random(seed).sample(found, min(size, len(found)))


def evaluation_null(size: int = NULL_SIZE) -> list[str]:
    return example_sentences(size, NULL_SEED)


def calibration_null() -> list[str]:
    """:data:`CALIBRATION_NULL_SIZE` sentences that the evaluation null (at its full size) does not hold."""
    taken = set(evaluation_null())
    rest = [s for s in _all_examples() if s not in taken]
    return random.Random(CALIBRATION_NULL_SEED).sample(rest, min(CALIBRATION_NULL_SIZE, len(rest)))
