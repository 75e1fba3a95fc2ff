"""A remark's point seeds the remark's walk: what follows a contrast is what the speaker means."""

from __future__ import annotations

import pytest

from _store_access import store_location
from htask.agent.choice import choose, understand
from htask.agent.contrast import contrast_start
from htask.ontology.objects import skill_uses
from htask.ontology.pipeline import CONTEXT_WORD, perceive
from htask.ontology.store import open_memory
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.scene import resolve_scene

SET_UP = "It's freezing outside, but I'm famished"


@pytest.mark.slow
def test_the_words_after_but_choose_the_skill(request) -> None:
    """The cold is set up and put aside; the walk from the whole remark still leans to tea, the walk from its
    point (the hunger) to the sandwich, and the assistant's understanding walks from the point."""
    memory = open_memory(store_location(request, "wordnet"))
    scene, uses = resolve_scene("table-1"), skill_uses(load_builtin_recipes())

    def chosen(focus) -> str | None:
        perceived = perceive(SET_UP, scene, memory, focus=focus)
        return choose([p for p in perceived.pairs if p.word == CONTEXT_WORD], uses).skill

    assert chosen(None) == "tea"
    assert chosen(contrast_start) == "sandwich"
    assert understand(SET_UP, scene, memory, uses=uses).choice.skill == "sandwich"


@pytest.mark.slow
def test_a_focus_past_every_word_seeds_from_them_all(request) -> None:
    """A point with no content word after it leaves the walk to the whole remark, never to nothing."""
    memory = open_memory(store_location(request, "wordnet"))
    scene = resolve_scene("table-1")
    whole = perceive(SET_UP, scene, memory)
    beyond = perceive(SET_UP, scene, memory, focus=lambda analysis: len(analysis.tokens))
    assert beyond.lifts == whole.lifts and beyond.lifts
