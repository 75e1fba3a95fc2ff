"""WordNet's lexicon read from the store: base forms, senses, derivations, hypernyms.

Lingual perception needs a little of WordNet per remark - the base form of
each word, its senses in WordNet's order, the words derived from a sense, a
synset's hypernyms - and NLTK's WordNet reader costs seconds to open in every
process (it parses all the index files first).  The store already holds all
of it (``docs/semantic-memory.md``): word nodes, sense nodes with their rank,
synsets with their part of speech, lexical and semantic pointers.  This module
answers those questions with a few pattern lookups each (microseconds), so a
command pays only for the words it reads.

Base forms follow WordNet's morphy (``morphy(7WN)``): a word listed in the
part of speech's exception file (``noun.exc``, ``verb.exc``, ...) takes the
forms listed there; otherwise one pass of the part of speech's suffix rules
(``-ies`` -> ``-y``, ``-ing`` -> ``-e`` or nothing, ...); of the word itself
and those candidates, the ones that are lemmas of that part of speech, in that
order.  The exception files are WordNet's own, read from the folder the store
was built from (or Debian's ``/usr/share/wordnet``).  ``tests/test_lexicon.py``
checks every answer against NLTK's reader on thousands of words.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING
from urllib.parse import unquote

from htask.ontology import vocab

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory

POS_LETTERS = ("n", "v", "a", "r")
EXCEPTION_FILES = {"n": "noun.exc", "v": "verb.exc", "a": "adj.exc", "r": "adv.exc"}

# WordNet's detachment rules, per part of speech (morphy(7WN)): (suffix, replacement).
SUFFIX_RULES: dict[str, tuple[tuple[str, str], ...]] = {
    "n": (("s", ""), ("ses", "s"), ("ves", "f"), ("xes", "x"), ("zes", "z"), ("ches", "ch"), ("shes", "sh"),
          ("men", "man"), ("ies", "y")),
    "v": (("s", ""), ("ies", "y"), ("es", "e"), ("es", ""), ("ed", "e"), ("ed", ""), ("ing", "e"), ("ing", "")),
    "a": (("er", ""), ("est", ""), ("er", "e"), ("est", "e")),
    "r": (),
}

DEBIAN_WORDNET = Path("/usr/share/wordnet")
UNRANKED = 10_000  # sorts a sense without hs:rank after every ranked one


@dataclass(frozen=True)
class Sense:
    """One sense of a word: its synset, the lemma as WordNet spells it there, and its rank."""

    synset: str  # NLTK name, e.g. ``tea.n.01``
    lemma: str  # e.g. ``tea`` (case as in WordNet: ``Earl_Grey``)
    pos: str  # the synset's letter: n, v, a, s (adjective satellite), r
    rank: int  # 1 = the word's most frequent sense of that part of speech

    @property
    def iri(self) -> str:
        return vocab.sense(self.synset, self.lemma)


def _pos_matches(synset_pos: str, pos: str) -> bool:
    return synset_pos == pos or (pos == "a" and synset_pos == "s")


def _sense_order(senses: Iterable[Sense | None]) -> tuple[Sense, ...]:
    """Senses by part of speech (satellites with adjectives), then rank, then synset name; None dropped."""
    return tuple(sorted((s for s in senses if s is not None),
                        key=lambda s: ("a" if s.pos == "s" else s.pos, s.rank, s.synset)))


@lru_cache(maxsize=4)
def read_exceptions(folder: str) -> dict[str, dict[str, tuple[str, ...]]]:
    """pos -> inflected form -> base forms, from WordNet's ``*.exc`` files in ``folder`` (missing: empty)."""
    table: dict[str, dict[str, tuple[str, ...]]] = {}
    for pos, name in EXCEPTION_FILES.items():
        entries: dict[str, tuple[str, ...]] = {}
        try:
            with open(Path(folder) / name, encoding="utf-8") as fp:
                for line in fp:
                    terms = line.split()
                    if len(terms) >= 2:
                        entries[terms[0]] = tuple(terms[1:])
        except OSError:
            pass
        table[pos] = entries
    return table


def exceptions_folder(memory: SemanticMemory) -> Path:
    """Where the store's WordNet came from, if it is here; else Debian's WordNet."""
    for source in memory.manifest.get("sources", []):
        if source.get("kind") == "wordnet" and source.get("path"):
            candidate = Path(str(source["path"]))
            if (candidate / "verb.exc").is_file():
                return candidate
    return DEBIAN_WORDNET


class SortedIndex:
    """Lookups in WordNet's sorted ``index.<pos>`` files by binary search, as WordNet's own tools do."""

    FILES = {"n": "index.noun", "v": "index.verb", "a": "index.adj", "r": "index.adv"}

    def __init__(self, folder: Path) -> None:
        self.folder = folder

    def line(self, lemma: str, pos: str) -> str | None:
        """The index line of ``lemma`` (lower case, underscores) in ``pos``, or None."""
        try:
            fp = open(self.folder / self.FILES[pos], "rb")
        except OSError:
            return None
        target = lemma.encode("utf-8")
        with fp:

            def first_line_from(position: int) -> bytes:
                """The first whole line that starts at or after ``position``."""
                fp.seek(max(position - 1, 0))
                if position:
                    fp.readline()
                return fp.readline()

            def before(position: int) -> bool:  # that line sorts before the target (the header does)
                text = first_line_from(position)
                return bool(text) and (text.startswith(b"  ") or text.split(b" ", 1)[0] < target)

            fp.seek(0, 2)
            low, high = 0, fp.tell()
            while low < high:
                middle = (low + high) // 2
                if before(middle):
                    low = middle + 1
                else:
                    high = middle
            text = first_line_from(low)
        return text.decode("utf-8") if text.split(b" ", 1)[0] == target else None

    def offsets(self, lemma: str, pos: str) -> list[int]:
        """The synset offsets of ``lemma`` in ``pos``, in WordNet's sense order."""
        text = self.line(lemma, pos)
        if text is None:
            return []
        fields = text.split()
        pointers = int(fields[3])
        senses = int(fields[2])
        return [int(f) for f in fields[6 + pointers: 6 + pointers + senses]]


class Lexicon:
    """WordNet questions answered from one open store (local or endpoint), memoised per instance."""

    def __init__(self, memory: SemanticMemory, exceptions: dict[str, dict[str, tuple[str, ...]]] | None = None) -> None:
        self._memory = memory
        self._folder = exceptions_folder(memory)
        self._given_exceptions = exceptions
        self._index = SortedIndex(self._folder)
        self._senses: dict[str, tuple[Sense, ...]] = {}
        self._objects: dict[tuple[str, str], tuple[str, ...]] = {}
        self._subjects_of: dict[tuple[str, str], tuple[str, ...]] = {}
        self._iris: dict[str, tuple[str, ...]] = {}

    # ------------------------------------------------------------------ raw access

    def _targets(self, subject: str, predicate: str) -> tuple[str, ...]:
        """Objects of ``subject predicate ?o`` (IRIs or literal values), memoised."""
        key = (subject, predicate)
        found = self._objects.get(key)
        if found is None:
            db = self._memory.db
            if db is not None:
                import pyoxigraph as ox

                found = tuple(q.object.value for q in db.quads_for_pattern(ox.NamedNode(subject), ox.NamedNode(predicate),
                                                                          None, None))
            else:
                from rdflib import URIRef

                found = tuple(str(o) for o in self._memory.graph.objects(URIRef(subject), URIRef(predicate)))
            self._objects[key] = found
        return found

    def _subjects(self, predicate: str, obj: str) -> tuple[str, ...]:
        """Subjects of ``?s predicate obj``, memoised (a synset's senses are asked for again by each relation)."""
        key = (predicate, obj)
        found = self._subjects_of.get(key)
        if found is None:
            db = self._memory.db
            if db is not None:
                import pyoxigraph as ox

                found = tuple(q.subject.value
                              for q in db.quads_for_pattern(None, ox.NamedNode(predicate), ox.NamedNode(obj), None))
            else:
                from rdflib import URIRef

                found = tuple(str(s) for s in self._memory.graph.subjects(URIRef(predicate), URIRef(obj)))
            self._subjects_of[key] = found
        return found

    # ------------------------------------------------------------------ senses

    def _sense(self, iri: str) -> Sense | None:
        """The sense a sense IRI names, with its synset's part of speech and its rank.

        The IRI spells the synset's name and the lemma (:func:`vocab.sense_parts`), so
        only the rank is looked up; an IRI of another shape is read through its triples.
        """
        parts = self._synset_and_lemma(iri)
        if parts is None:
            return None
        name, lemma = parts
        rank = self._targets(iri, vocab.P_RANK)
        return Sense(name, lemma, vocab.synset_pos(name), int(rank[0]) if rank else UNRANKED)

    def _synset_and_lemma(self, iri: str) -> tuple[str, str] | None:
        """(synset name, lemma) of a sense IRI: spelled in the IRI, else read from its triples; None if neither."""
        parts = vocab.sense_parts(iri)
        if parts is None:
            synsets = self._targets(iri, vocab.P_SYNSET)
            if not synsets:
                return None
            name = vocab.synset_name(synsets[0])
            parts = (name, unquote(iri[len(vocab.WN_SENSE):])[len(name) + 1:])
        return parts

    def _sense_iris(self, key: str) -> tuple[str, ...]:
        """The sense IRIs of the normalised word ``key`` (word nodes are shared with ConceptNet's concepts)."""
        found = self._iris.get(key)
        if found is None:
            found = self._iris[key] = tuple(iri for iri in self._subjects(vocab.P_WORD, vocab.word(key))
                                            if iri.startswith(vocab.WN_SENSE))
        return found

    def all_senses(self, word: str) -> tuple[Sense, ...]:
        """Every WordNet sense of ``word`` (any part of speech), by part of speech then rank."""
        key = vocab.normalise_word(word)
        found = self._senses.get(key)
        if found is None:
            found = self._senses[key] = _sense_order(self._sense(iri) for iri in self._sense_iris(key))
        return found

    def senses(self, word: str, pos: str) -> tuple[Sense, ...]:
        """The senses of ``word`` in part of speech ``pos`` (``a`` includes satellites), in WordNet's order.

        The order is the index file's (``index.adj`` lists a word's head and
        satellite adjectives in one sequence, which per-kind ranks cannot
        give); the index is sorted, so one binary search finds the line.
        """
        found = [s for s in self.all_senses(word) if _pos_matches(s.pos, pos)]
        if pos == "a" and len({s.pos for s in found}) > 1:
            order = {offset: i for i, offset in enumerate(self._index.offsets(vocab.normalise_word(word), pos))}
            found.sort(key=lambda s: order.get(self._offset(s.synset), len(order)))
        return tuple(found)

    def tag_count(self, sense: Sense) -> int:
        """How often the sense was tagged in WordNet's corpora (the store keeps only counts above 0)."""
        values = self._targets(sense.iri, vocab.P_COUNT)
        return int(values[0]) if values else 0

    def _offset(self, synset: str) -> int:
        values = self._targets(vocab.synset(synset), vocab.P_OFFSET)
        return int(values[0]) if values else -1

    def synsets(self, word: str, pos: str) -> list[str]:
        """Synset names of ``word``'s base forms in ``pos``, each form's most frequent first.

        As ``wn.synsets(word, pos)``: "quadratics" gives the synsets of
        "quadratics" and then those of "quadratic".
        """
        names = (s.synset for form in self.base_forms(word, pos) for s in self.senses(form, pos))
        return list(dict.fromkeys(names))

    def is_lemma(self, word: str, pos: str) -> bool:
        """Whether ``word`` has a sense in ``pos``: read from the sense IRIs alone (morphy asks this of every
        candidate form, and most are no word at all)."""
        key = vocab.normalise_word(word)
        if key in self._senses:
            return bool(self.senses(word, pos))
        for iri in self._sense_iris(key):
            parts = vocab.sense_parts(iri)
            if parts is None:
                return bool(self.senses(word, pos))
            if _pos_matches(vocab.synset_pos(parts[0]), pos):
                return True
        return False

    # ------------------------------------------------------------------ morphology

    @property
    def _exceptions(self) -> dict[str, dict[str, tuple[str, ...]]]:
        if self._given_exceptions is None:
            self._given_exceptions = read_exceptions(str(self._folder))
        return self._given_exceptions

    def base_forms(self, word: str, pos: str) -> list[str]:
        """WordNet's base forms of ``word`` in ``pos`` (morphy), the word itself first when it is a lemma."""
        form = word.lower()
        listed = self._exceptions.get(pos, {}).get(form)
        if listed is not None:
            candidates: Iterable[str] = (form, *listed)
        else:
            candidates = (form, *(form[: -len(old)] + new for old, new in SUFFIX_RULES.get(pos, ()) if form.endswith(old)))
        return [c for c in dict.fromkeys(candidates) if self.is_lemma(c, pos)]

    # ------------------------------------------------------------------ relations

    def lemma_names(self, synset: str) -> list[str]:
        """The lemmas of a synset, as WordNet spells them."""
        names = (self._synset_and_lemma(iri) for iri in self._subjects(vocab.P_SYNSET, vocab.synset(synset)))
        return sorted(n[1] for n in names if n is not None)

    def derived(self, sense: Sense) -> list[Sense]:
        """The senses WordNet marks as derivationally related to ``sense``."""
        found = (self._sense(t) for t in self._targets(sense.iri, vocab.wordnet_relation("derivation")))
        return [s for s in found if s is not None]

    def antonyms(self, sense: Sense) -> list[Sense]:
        """The senses WordNet marks as the opposites of ``sense`` (cold.a.01.cold -> hot.a.01.hot)."""
        found = (self._sense(t) for t in self._targets(sense.iri, vocab.wordnet_relation("antonym")))
        return [s for s in found if s is not None]

    def derived_synsets(self, synset: str) -> tuple[str, ...]:
        """The synsets of the senses derivationally related to any sense of ``synset``.

        What ``{d.synset() for l in s.lemmas() for d in l.derivationally_related_forms()}`` gives,
        in a third of the store lookups: a related sense's synset is all that is read of it.
        """
        out: list[str] = []
        for iri in self._subjects(vocab.P_SYNSET, vocab.synset(synset)):
            for target in self._targets(iri, vocab.wordnet_relation("derivation")):
                found = self._synset_and_lemma(target)
                if found is not None:
                    out.append(found[0])
        return tuple(dict.fromkeys(out))

    def hypernym_closure(self, synset: str, *, instances: bool = True) -> frozenset[str]:
        """``synset`` and every synset above it (hypernyms, and instance hypernyms unless told not to)."""
        predicates = [vocab.wordnet_relation("hypernym")]
        if instances:
            predicates.append(vocab.wordnet_relation("instance_hypernym"))
        seen = {synset}
        todo = [vocab.synset(synset)]
        while todo:
            node = todo.pop()
            for predicate in predicates:
                for parent in self._targets(node, predicate):
                    name = vocab.synset_name(parent)
                    if name not in seen:
                        seen.add(name)
                        todo.append(parent)
        return frozenset(seen)


# --------------------------------------------------------------------------- the reader's API, over the store
#
# Code written against NLTK's reader (``wn.synsets(w, pos)``, ``synset.lemmas()``,
# ``synset.closure(lambda s: s.hypernyms())``, ``wn._morphy``) runs unchanged on
# these views.  Every local store holds the same WordNet 3.0, so the lexicon of
# the store a command opened answers for all of them.


class SynsetView:
    """One synset, as much of NLTK's ``Synset`` as htask uses."""

    def __init__(self, lexicon: Lexicon, name: str) -> None:
        self._lexicon, self._name = lexicon, name

    def name(self) -> str:
        return self._name

    def pos(self) -> str:
        return vocab.synset_pos(self._name)

    def lemmas(self) -> list[LemmaView]:
        senses = (self._lexicon._sense(iri) for iri in self._lexicon._subjects(vocab.P_SYNSET, vocab.synset(self._name)))
        return [LemmaView(self._lexicon, s) for s in sorted((s for s in senses if s is not None), key=_lemma_order)]

    def _related(self, key: str) -> list[SynsetView]:
        targets = self._lexicon._targets(vocab.synset(self._name), vocab.wordnet_relation(key))
        return [SynsetView(self._lexicon, vocab.synset_name(t)) for t in targets]

    def hypernyms(self) -> list[SynsetView]:
        return self._related("hypernym")

    def instance_hypernyms(self) -> list[SynsetView]:
        return self._related("instance_hypernym")

    def hyponyms(self) -> list[SynsetView]:
        return self._related("hyponym")

    def definition(self) -> str:
        values = self._lexicon._targets(vocab.synset(self._name), vocab.SKOS_DEFINITION)
        return values[0] if values else ""

    def lexname(self) -> str:
        """The synset's lexicographer file ("verb.change", "noun.food"), as the store recorded it."""
        values = self._lexicon._targets(vocab.synset(self._name), vocab.P_LEXNAME)
        return values[0] if values else ""

    def similar_tos(self) -> list[SynsetView]:
        return self._related("similar_to")

    def also_sees(self) -> list[SynsetView]:
        return self._related("also_see")

    def part_holonyms(self) -> list[SynsetView]:
        return self._related("part_holonym")

    def derived_synsets(self) -> list[SynsetView]:
        """Not NLTK's: :meth:`Lexicon.derived_synsets`, the synsets of every lemma's derivationally related forms."""
        return [SynsetView(self._lexicon, n) for n in self._lexicon.derived_synsets(self._name)]

    def closure(self, relatives, depth: int = -1):  # noqa: ANN001, ANN201 - NLTK's signature
        """Every synset reachable by ``relatives`` (breadth first, each once, ``self`` excluded)."""
        seen, queue, out = {self._name}, [(self, 0)], []
        while queue:
            node, level = queue.pop(0)
            if depth != -1 and level >= depth:
                continue
            for other in relatives(node):
                if other.name() not in seen:
                    seen.add(other.name())
                    out.append(other)
                    queue.append((other, level + 1))
        return out

    def __eq__(self, other: object) -> bool:
        return isinstance(other, SynsetView) and other._name == self._name

    def __hash__(self) -> int:
        return hash(self._name)

    def __repr__(self) -> str:
        return f"Synset('{self._name}')"


class LemmaView:
    """One sense (a lemma of a synset), as much of NLTK's ``Lemma`` as htask uses."""

    def __init__(self, lexicon: Lexicon, sense: Sense) -> None:
        self._lexicon, self._sense = lexicon, sense

    def name(self) -> str:
        return self._sense.lemma

    def synset(self) -> SynsetView:
        return SynsetView(self._lexicon, self._sense.synset)

    def derivationally_related_forms(self) -> list[LemmaView]:
        return [LemmaView(self._lexicon, s) for s in self._lexicon.derived(self._sense)]

    def antonyms(self) -> list[LemmaView]:
        return [LemmaView(self._lexicon, s) for s in self._lexicon.antonyms(self._sense)]

    def count(self) -> int:
        """How often WordNet's sense-tagged corpora use this sense (``cntlist``; 0 when never), as NLTK's."""
        return self._lexicon.tag_count(self._sense)


def _lemma_order(sense: Sense) -> tuple[int, str]:
    # NLTK lists a synset's lemmas in the data file's order, which the store does not keep; the
    # synset's own name is its first lemma, then alphabetical.
    return (0 if sense.synset.rsplit(".", 2)[0] == sense.lemma.lower() else 1, sense.lemma)


class WordNetView:
    """NLTK's reader API (``synsets``, ``synset``, ``_morphy``) over a :class:`Lexicon`."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon

    def synsets(self, lemma: str, pos: str | None = None) -> list[SynsetView]:
        letters = (pos,) if pos else POS_LETTERS
        names = [name for p in letters for name in self.lexicon.synsets(lemma, p)]
        return [SynsetView(self.lexicon, n) for n in dict.fromkeys(names)]

    def synset(self, name: str) -> SynsetView:
        return SynsetView(self.lexicon, name)

    def _morphy(self, form: str, pos: str) -> list[str]:
        return self.lexicon.base_forms(form, pos)


_shared: Lexicon | None = None


def share(memory: SemanticMemory) -> None:
    """Let WordNet questions in this process be answered from ``memory`` (a local store), when it holds WordNet.

    A store built without WordNet (its manifest lists no WordNet source) knows no sense of any word; had it
    become the process's WordNet, every question after it would be answered "no such word", and the answers
    that the agent's modules memoise would stay wrong for any store opened later in the process."""
    global _shared
    sources = memory.manifest.get("sources", []) if isinstance(memory.manifest, dict) else []
    has_wordnet = any(isinstance(s, dict) and s.get("kind") == "wordnet" for s in sources)
    if memory.db is not None and has_wordnet and (_shared is None or _shared._memory is not memory):
        _shared = Lexicon(memory)


def wordnet() -> WordNetView | object:
    """WordNet for this process: a view over the store a command opened, else NLTK's reader (seconds to open)."""
    if _shared is not None:
        return WordNetView(_shared)
    from htask.ontology.wordnet_source import open_wordnet

    return open_wordnet()
