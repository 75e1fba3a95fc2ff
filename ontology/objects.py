"""What the objects on the table are, and which skill uses which object.

Two sources, deliberately separate:

* ``data/objects.ttl`` (project-written Turtle) says only which concept each
  object category denotes: a WordNet synset and a ConceptNet node.
* Which objects a skill uses is read from the recipes (their ``objects:``
  lists), never written twice; :func:`skill_use_triples` states it as triples
  in the same vocabulary, for anyone who wants it in the graph.

Parsing goes through pyoxigraph (the store's own engine), which is already
imported when a store is open, so the score path pays nothing extra.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from pathlib import Path

from htask.core.errors import InvalidInput
from htask.ontology import vocab

OBJECT = vocab.BASE + "object/"
SKILL = vocab.BASE + "skill/"
C_OBJECT_CATEGORY = vocab.schema("ObjectCategory")
P_OBJECT_SYNSET = vocab.schema("synset")
P_OBJECT_CONCEPT = vocab.schema("concept")
P_USES = vocab.schema("uses")


@dataclass(frozen=True)
class ObjectConcept:
    """The concept one object category denotes."""

    category: str
    synset: str | None  # NLTK synset name, e.g. ``cup.n.01``
    concept: str | None  # ConceptNet concept text, e.g. ``cup``


def objects_path() -> Path:
    return Path(str(resources.files("htask.ontology").joinpath("data", "objects.ttl")))


def object_iri(category: str) -> str:
    return OBJECT + vocab.normalise_word(category)


@lru_cache(maxsize=4)
def load_object_concepts(path: str | None = None) -> dict[str, ObjectConcept]:
    """Category -> concept, from ``objects.ttl`` (or another Turtle file in the same vocabulary)."""
    import pyoxigraph as ox

    source = Path(path) if path else objects_path()
    try:
        quads = list(ox.parse(path=str(source), format=ox.RdfFormat.TURTLE))
    except (OSError, SyntaxError, ValueError) as exc:
        raise InvalidInput(f"{source}: cannot read object concepts: {exc}") from None
    by_subject: dict[str, dict[str, str]] = {}
    for q in quads:
        by_subject.setdefault(q.subject.value, {})[q.predicate.value] = q.object.value
    result: dict[str, ObjectConcept] = {}
    for subject, props in by_subject.items():
        if props.get(vocab.RDF_TYPE) != C_OBJECT_CATEGORY or not subject.startswith(OBJECT):
            continue
        category = props.get(vocab.RDFS_LABEL, subject[len(OBJECT):])
        synset = props.get(P_OBJECT_SYNSET)
        concept = props.get(P_OBJECT_CONCEPT)
        result[category] = ObjectConcept(
            category,
            vocab.synset_name(synset) if synset else None,
            vocab.concept_text(concept) if concept else None,
        )
    return result


def skill_uses(recipes: Mapping[str, Any]) -> dict[str, tuple[str, ...]]:
    """Skill id -> the object categories its recipe lists, in recipe order.

    The caller loads the recipes (``htask.recipes.loader``): the semantic
    memory reads skills, it does not import the layer that defines them.
    """
    return {skill: tuple(dict.fromkeys(tree.categories)) for skill, tree in sorted(recipes.items())}


def skill_use_triples(recipes: Mapping[str, Any]) -> list[tuple[str, str, str]]:
    """``skill hs:uses object`` triples generated from the recipes."""
    return [
        (SKILL + skill, P_USES, object_iri(category))
        for skill, categories in skill_uses(recipes).items()
        for category in categories
    ]
