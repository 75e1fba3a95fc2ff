"""``--explain``: the paths in the semantic memory that link a person's words to the chosen object.

A Jaccard score says *that* "thirsty" and "tea" share neighbours, not *why*.
The why is a chain of stored relations, e.g. ``thirsty -> thirst -> drink ->
beverage -> tea``, and each link reads as its relation's explanation template
from :mod:`htask.ontology.relations` ("tea.n.01 is a kind of beverage.n.01").

The search walks exactly the edges the neighbourhoods use
(:mod:`htask.ontology.neighbours`): WordNet pointers whose relation row has
``neighbourhood=True`` between synsets, WordNet's lexical pointers between
senses lifted to their synsets, and ConceptNet edges that are neither negated
nor excluded.  Edges are followed either way round (a path may climb a
hypernym on one side and descend it on the other) but each step is rendered in
the direction the store states it.  A word node is only ever a start: the
neighbourhoods do not pass through words, so neither do explanations.

It is a bounded bidirectional breadth-first search: from the word's node on
one side and the seeds of the object's neighbourhood (the ones its score
used) on the other, expanding
the smaller frontier one level at a time, until the two meet, the path would
exceed :data:`MAX_HOPS` edges, or :data:`MAX_NODES` nodes have been visited.
All shortest paths through distinct meeting nodes are kept, up to
:data:`MAX_PATHS`, so the answer is deterministic and small.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from htask.ontology import relations, vocab
from htask.ontology.store_access import local_db

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.pipeline import Understanding
    from htask.ontology.store import SemanticMemory

MAX_HOPS = 8
"""Longest path reported, in edges (a word's senses count as one)."""
MAX_NODES = 60_000
"""Nodes visited per search, both sides together; beyond it the search gives up."""
MAX_PATHS = 3
"""Shortest paths kept per word (through different meeting nodes)."""

SENSE_OF = "word_sense"
CONCEPT_OF = "word_concept"


@dataclass(frozen=True)
class Step:
    """One edge of a path, as the store states it."""

    source: str  # IRI on the word's side
    target: str  # IRI on the object's side
    relation: str  # "wordnet:hypernym", "conceptnet:IsA", or a word link
    text: str  # the relation's explanation template, filled in

    def to_json(self) -> dict[str, Any]:
        return {"from": vocab.label(self.source), "to": vocab.label(self.target),
                "relation": self.relation, "text": self.text}


@dataclass(frozen=True)
class Path:
    """A chain of steps from a word to an object category."""

    word: str
    item: str
    steps: tuple[Step, ...]

    @property
    def nodes(self) -> list[str]:
        return [self.steps[0].source] + [s.target for s in self.steps] if self.steps else []

    def short(self) -> str:
        """``thirsty -> thirst -> ... -> tea``: each node by its head word."""
        names = [_head(n) for n in self.nodes]
        if names and self.item and names[-1] != self.item:
            names[-1] = f"{names[-1]} (a sense of '{self.item}')"  # e.g. kernel.n.03, one of the senses of "meat"
        out: list[str] = []
        for name in names:
            if not out or out[-1] != name:
                out.append(name)
        return " -> ".join(out)

    def to_json(self) -> dict[str, Any]:
        return {"word": self.word, "item": self.item, "length": len(self.steps), "path": self.short(),
                "steps": [s.to_json() for s in self.steps]}


@dataclass(frozen=True)
class Explanation:
    """The paths for every content word of an utterance to the chosen object."""

    item: str | None
    paths: tuple[Path, ...]
    notes: tuple[str, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        return {"item": self.item, "paths": [p.to_json() for p in self.paths], "notes": list(self.notes)}

    def render(self) -> list[str]:
        lines = [f"Why {self.item}:" if self.item else "Why:"]
        for path in self.paths:
            lines.append(f"  {path.short()}   ({len(path.steps)} steps)")
            lines.extend(f"      {step.text}" for step in path.steps)
        lines.extend(f"  {n}" for n in self.notes)
        return lines


def _head(iri: str) -> str:
    kind = vocab.kind_of(iri)
    if kind == "synset":
        return vocab.synset_parts(iri)[0].replace("_", " ")
    if kind == "concept":
        return vocab.concept_text(iri).replace("_", " ")
    if kind == "word":
        return vocab.word_text(iri).replace("_", " ")
    return vocab.label(iri)


def _name(iri: str) -> str:
    """How a node is named inside a sentence: synset names exactly, words and concepts quoted."""
    kind = vocab.kind_of(iri)
    if kind == "word":
        return f"'{vocab.word_text(iri)}'"
    if kind == "concept":
        return vocab.label(iri)
    return vocab.label(iri)


# --------------------------------------------------------------------------- the graph


@lru_cache(maxsize=1)
def _predicate_rows() -> tuple[dict[str, relations.Relation], dict[str, relations.Relation]]:
    synset_level = {r.predicate: r for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "synset"}
    sense_level = {r.predicate: r for r in relations.WORDNET_RELATIONS if r.neighbourhood and r.level == "sense"}
    return synset_level, sense_level


class _Graph:
    """Undirected adjacency over the neighbourhood relations of a local store (pyoxigraph patterns)."""

    def __init__(self, memory: SemanticMemory) -> None:
        import pyoxigraph as ox

        db = local_db(memory)
        if db is None:
            raise ValueError("explanations need a local store")
        self.ox = ox
        self.db = db
        self.p_word = ox.NamedNode(vocab.P_WORD)
        self.p_synset = ox.NamedNode(vocab.P_SYNSET)
        self.p_subj = ox.NamedNode(vocab.P_EDGE_SUBJECT)
        self.p_obj = ox.NamedNode(vocab.P_EDGE_OBJECT)
        self.p_rel = ox.NamedNode(vocab.P_EDGE_RELATION)
        self.rdf_type = ox.NamedNode(vocab.RDF_TYPE)
        self._cache: dict[str, list[Step]] = {}

    def _objects(self, s: Any, p: Any) -> list[Any]:
        return [q.object for q in self.db.quads_for_pattern(s, p, None, None)]

    def _synset_of(self, sense: Any) -> str | None:
        found = self._objects(sense, self.p_synset)
        return found[0].value if found else None

    def starts(self, word: str) -> list[Step]:
        """The word's senses' synsets and its ConceptNet concept: the first step of any path."""
        w = vocab.word(word)
        steps: list[Step] = []
        for q in self.db.quads_for_pattern(None, self.p_word, self.ox.NamedNode(w), None):
            if q.subject.value.startswith(vocab.WN_SENSE):
                synset = self._synset_of(q.subject)
                if synset:
                    gloss = self._gloss(synset)
                    steps.append(Step(w, synset, SENSE_OF, f"'{word}' has the sense {vocab.synset_name(synset)}"
                                      + (f" ({gloss})" if gloss else "")))
        concept = vocab.concept(word)
        if any(True for _ in self.db.quads_for_pattern(self.ox.NamedNode(concept), self.rdf_type, None, None)):
            steps.append(Step(w, concept, CONCEPT_OF, f"'{word}' is the ConceptNet concept {vocab.label(concept)}"))
        return sorted(steps, key=lambda s: s.target)

    def _gloss(self, synset: str) -> str:
        found = self._objects(self.ox.NamedNode(synset), self.ox.NamedNode(vocab.SKOS_DEFINITION))
        return found[0].value if found else ""

    def around(self, node: str) -> list[Step]:
        """Every neighbourhood edge touching ``node``, as steps leaving it (rendered as stored)."""
        cached = self._cache.get(node)
        if cached is not None:
            return cached
        if node.startswith(vocab.CN_CONCEPT_EN):
            steps = self._concept_steps(node)
        elif node.startswith(vocab.WN) and not node.startswith(vocab.WN_SENSE):
            steps = self._synset_steps(node)
        else:
            steps = []
        steps = sorted(steps, key=lambda s: (s.target, s.relation))
        self._cache[node] = steps
        return steps

    def _step(self, here: str, there: str, row: relations.Relation, forward: bool,
              labels: tuple[str, str] | None = None) -> Step:
        a, b = labels if labels else (_name(here), _name(there))
        text = row.explain(a, b) if forward else row.explain(b, a)
        return Step(here, there, f"{row.source}:{row.key}", text)

    def _synset_steps(self, synset: str) -> list[Step]:
        synset_level, sense_level = _predicate_rows()
        node = self.ox.NamedNode(synset)
        steps: list[Step] = []
        for predicate, other, forward in self._links(node):
            row = synset_level.get(predicate)
            if row is not None:
                steps.append(self._step(synset, other.value, row, forward))
        for sq in self.db.quads_for_pattern(None, self.p_synset, node, None):
            sense = sq.subject
            mine = f"{_sense_lemma(sense.value)} ({vocab.synset_name(synset)})"
            for predicate, other, forward in self._links(sense):
                row = sense_level.get(predicate)
                target = self._synset_of(other) if row is not None else None
                if row is not None and target is not None:
                    theirs = f"{_sense_lemma(other.value)} ({vocab.synset_name(target)})"
                    steps.append(self._step(synset, target, row, forward, (mine, theirs)))
        return steps

    def _links(self, node: Any) -> list[tuple[str, Any, bool]]:
        """(predicate IRI, the other end, whether ``node`` is the subject) for every triple touching ``node``."""
        out = [(q.predicate.value, q.object, True) for q in self.db.quads_for_pattern(node, None, None, None)]
        out += [(q.predicate.value, q.subject, False) for q in self.db.quads_for_pattern(None, None, node, None)]
        return out

    def _concept_steps(self, concept: str) -> list[Step]:
        node = self.ox.NamedNode(concept)
        steps: list[Step] = []
        for here, there, forward in ((self.p_subj, self.p_obj, True), (self.p_obj, self.p_subj, False)):
            for eq in self.db.quads_for_pattern(None, here, node, None):
                rel = self._objects(eq.subject, self.p_rel)
                other = self._objects(eq.subject, there)
                if not rel or not other or not other[0].value.startswith(vocab.CN_CONCEPT_EN):
                    continue
                row = relations.by_predicate(rel[0].value)
                if row is None or row.negated or not row.neighbourhood:
                    continue
                steps.append(self._step(concept, other[0].value, row, forward))
        return steps


def _sense_lemma(sense_iri: str) -> str:
    """``thirst`` from ``.../wn/sense/thirst.n.01.thirst`` (the lemma after the synset name)."""
    text = vocab.label(sense_iri)
    parts = text.split(".", 3)
    return (parts[3] if len(parts) == 4 else text).replace("_", " ")


# --------------------------------------------------------------------------- the search


def _reverse(step: Step) -> Step:
    """The same stored edge, walked from its other end (the sentence does not change)."""
    return Step(step.target, step.source, step.relation, step.text)


def find_paths(
    memory: SemanticMemory,
    words: Sequence[str],
    item_seeds: Iterable[str],
    *,
    word_label: str | None = None,
    item: str = "",
    max_hops: int = MAX_HOPS,
    max_nodes: int = MAX_NODES,
    max_paths: int = MAX_PATHS,
    graph: _Graph | None = None,
) -> list[Path]:
    """Shortest paths from any of ``words`` (terms of one content word) to any of ``item_seeds``."""
    graph = graph or _Graph(memory)
    goals = sorted(set(item_seeds))
    # forward side: node -> step that reached it (None for a start); backward side likewise
    fwd: dict[str, Step | None] = {}
    bwd: dict[str, Step | None] = {g: None for g in goals}
    fwd_front: list[str] = []
    for w in words:
        start = vocab.word(w)
        fwd.setdefault(start, None)
    first = [s for w in words for s in graph.starts(w)]
    for step in first:
        if step.target not in fwd:
            fwd[step.target] = step
            fwd_front.append(step.target)
    if not fwd_front:
        return []
    fwd_depth, bwd_depth = 1, 0
    bwd_front = list(goals)
    meets = sorted(n for n in fwd_front if n in bwd)
    while not meets and fwd_front and bwd_front and fwd_depth + bwd_depth < max_hops:
        if len(fwd) + len(bwd) > max_nodes:
            break
        expand_fwd = len(fwd_front) <= len(bwd_front)
        seen, other = (fwd, bwd) if expand_fwd else (bwd, fwd)
        front = fwd_front if expand_fwd else bwd_front
        new: list[str] = []
        for node in front:
            for step in graph.around(node):
                if step.target.startswith(vocab.WORD) or step.target in seen:
                    continue
                seen[step.target] = step
                new.append(step.target)
        if expand_fwd:
            fwd_front, fwd_depth = new, fwd_depth + 1
        else:
            bwd_front, bwd_depth = new, bwd_depth + 1
        meets = sorted(n for n in new if n in other)
    paths: list[Path] = []
    for meet in meets[:max_paths]:
        steps: list[Step] = []
        node: str | None = meet
        while node is not None and fwd.get(node) is not None:
            step = fwd[node]
            assert step is not None
            steps.append(step)
            node = step.source
        steps.reverse()
        node = meet
        while node is not None and bwd.get(node) is not None:
            step = bwd[node]
            assert step is not None
            steps.append(_reverse(step))
            node = step.source
        paths.append(Path(word_label or words[0], item, tuple(steps)))
    return sorted(paths, key=lambda p: (len(p.steps), p.short()))


def item_seeds(memory: SemanticMemory, category: str) -> list[str]:
    """Where the object's side starts: the seeds of the item's neighbourhood, exactly as scoring takes them.

    The scorer compares N(category) over the category word's noun senses and
    its ConceptNet concept (:meth:`htask.ontology.similarity.Scorer._neighbourhood`),
    so the explanation starts from the same nodes; a path then shows the
    overlap a score came from.
    """
    from htask.ontology.neighbours import NeighbourhoodSpec, neighbourhood

    return sorted(neighbourhood(memory, category, "n", NeighbourhoodSpec(hops=0)).seeds)


def explain(memory: SemanticMemory, understanding: Understanding, item: str | None = None) -> Explanation:
    """Paths from each content word of ``understanding`` to ``item`` (default: the chosen object)."""
    target = item or understanding.choice.chosen_object
    if target is None:
        return Explanation(None, (), ("no object was chosen, so there is nothing to explain",))
    if local_db(memory) is None:
        return Explanation(target, (), ("explanations need a local store, not a SPARQL endpoint",))
    graph = _Graph(memory)
    seeds = item_seeds(memory, target)
    paths: list[Path] = []
    notes: list[str] = []
    seen: set[str] = set()
    # The deciding word first: the one Algorithm 1 chose over, or - when the
    # choice came from one walk over the whole remark (ppr) - the word whose
    # own score for the chosen object is highest.
    own = {p.word: p.score for p in understanding.pairs if p.item == target and p.score is not None}
    deciding = understanding.choice.word
    words = sorted(understanding.analysis.words,
                   key=lambda w: (w.lemma != deciding, -own.get(w.lemma, 0.0)))
    for word in words:
        if word.lemma in seen:
            continue
        seen.add(word.lemma)
        if word.lemma in understanding.unknown_words:
            notes.append(f"'{word.lemma}' is not in the semantic memory")
            continue
        found = find_paths(memory, list(word.terms), seeds, word_label=word.lemma, item=target, graph=graph)
        if found:
            paths.extend(found)
        else:
            notes.append(f"no path of at most {MAX_HOPS} steps links '{word.lemma}' to {target}")
    return Explanation(target, tuple(paths), tuple(notes))
