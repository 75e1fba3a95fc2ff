"""Stream a ConceptNet 5 assertions file into triples.

The official dump (``conceptnet-assertions-5.7.0.csv.gz``) and the files under
``../shared/conceptnet`` share one layout: one assertion per line, tab-separated
edge URI, relation URI, start URI, end URI, JSON metadata with ``weight``.  Only
edges with both ends English (``/c/en/...``) are kept; ``/c/en/cup/n/wn/artifact``
and ``/c/en/cup`` are the one concept ``/c/en/cup`` (see :func:`vocab.concept`).

Each kept edge is a direct triple ``<start> <relation> <end>``, so plain SPARQL
reads naturally.  Its weight is 1.0 - ConceptNet's usual weight (89% of the
ConceptNet 4 English edges) - unless the triple has an edge node (IRI minted
from start, relation and end by :func:`vocab.edge`)::

    <edge> hs:subject <start> ; hs:relation <relation> ; hs:object <end> ; hs:weight 2.0 .

and then its weight is the largest ``hs:weight`` of that node.  Several
assertions can give one triple (``/c/en/cup/n`` and ``/c/en/cup`` are one
concept); each adds its weight to the node, a weight-1.0 one included once the
triple has a node.  Writing nodes only where the weight is not 1.0 halves the
triples of an import.

Negated relations (``/r/NotDesires``) are stored the same way under their own
predicates; :mod:`htask.ontology.relations` marks them negated, and
neighbourhoods never follow them.  Every concept links to the word node its
text names (``hs:word``), where it meets WordNet's lemmas.
"""

from __future__ import annotations

import gzip
import json
import re
import zlib
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

from htask.core.errors import StoreError
from htask.ontology import ntriples, relations, vocab

_WEIGHT = re.compile(rb'"weight":\s*(-?[0-9.]+(?:[eE][-+]?[0-9]+)?)')
_EN = b"/c/en/"
_PLAIN, _NODED = 0, 1


@dataclass
class ConceptNetCounts:
    lines: int = 0
    edges: int = 0
    skipped_not_english: int = 0
    negated_edges: int = 0
    weighted_edges: int = 0
    concepts: int = 0
    new_words: int = 0
    relations: Counter[str] = field(default_factory=Counter)

    def as_dict(self) -> dict[str, object]:
        return {
            "lines": self.lines,
            "edges": self.edges,
            "skipped_not_english": self.skipped_not_english,
            "negated_edges": self.negated_edges,
            "weighted_edges": self.weighted_edges,
            "concepts": self.concepts,
            "new_words": self.new_words,
        }


@dataclass(frozen=True)
class Assertion:
    """One English edge as read from the file."""

    uri: str
    relation: str  # /r/IsA
    start: str  # normalised concept text
    end: str
    weight: float


class ConceptNetReader:
    """Reads one assertions file (``.csv`` or ``.gz``); ``bytes_read``/``total_bytes`` drive a progress bar."""

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise StoreError(f"ConceptNet file not found: {self.path}")
        self.total_bytes = self.path.stat().st_size
        self.bytes_read = 0
        self.counts = ConceptNetCounts()

    def _open(self) -> tuple[IO[bytes], IO[bytes]]:
        raw = open(self.path, "rb")
        magic = raw.read(2)
        raw.seek(0)
        if magic == b"\x1f\x8b":
            return raw, gzip.GzipFile(fileobj=raw, mode="rb")  # type: ignore[return-value]
        return raw, raw

    def assertions(self) -> Iterator[Assertion]:
        """The English-English assertions, in file order; StoreError for a malformed or truncated file."""
        raw, stream = self._open()
        counts = self.counts
        number = 0
        texts: dict[bytes, str] = {}  # concept URI -> normalised text; concepts repeat a lot
        try:
            with raw:
                for number, line in enumerate(stream, 1):
                    counts.lines = number
                    if number % 8192 == 0:
                        self.bytes_read = raw.tell()
                    parts = line.rstrip(b"\r\n").split(b"\t")
                    if len(parts) < 5 or not parts[1].startswith(b"/r/"):
                        if not line.strip():
                            continue
                        raise StoreError(f"{self.path}:{number}: not a ConceptNet assertion line (need 5 tab-separated fields)")
                    start, end = parts[2], parts[3]
                    if not (start.startswith(_EN) and end.startswith(_EN)):
                        counts.skipped_not_english += 1
                        continue
                    s_text = texts.get(start)
                    if s_text is None:
                        s_text = texts[start] = vocab.concept_text(start.decode("utf-8"))
                    e_text = texts.get(end)
                    if e_text is None:
                        e_text = texts[end] = vocab.concept_text(end.decode("utf-8"))
                    yield Assertion(
                        uri=parts[0].decode("utf-8"),
                        relation=parts[1].decode("utf-8"),
                        start=s_text,
                        end=e_text,
                        weight=self._weight(parts[4], number),
                    )
        except (OSError, EOFError, zlib.error, UnicodeDecodeError) as exc:
            raise StoreError(f"{self.path}:{number + 1}: cannot read ConceptNet data: {exc}") from exc
        self.bytes_read = self.total_bytes

    def _weight(self, meta: bytes, number: int) -> float:
        m = _WEIGHT.search(meta)
        if m is not None:
            return float(m.group(1))
        try:
            data = json.loads(meta)
        except ValueError as exc:
            raise StoreError(f"{self.path}:{number}: metadata is not JSON: {exc}") from exc
        return float(data.get("weight", 1.0)) if isinstance(data, dict) else 1.0

    def iter_ntriples(self, known_words: set[str] | None = None) -> Iterator[str]:
        """N-Triples text for every kept edge (one string each), with new concept and word nodes.

        ``known_words`` holds the normalised words already in the store
        (WordNet's), so a word node is typed and labelled only once.
        """
        words = known_words if known_words is not None else set()
        concept_iris: dict[str, str] = {}
        counts = self.counts
        t, c_class, w_class, p_word, label = (
            vocab.RDF_TYPE, vocab.CONCEPT_CLASS, vocab.WORD_CLASS, vocab.P_WORD, vocab.RDFS_LABEL,
        )
        p_subj, p_rel, p_obj, p_weight = vocab.P_EDGE_SUBJECT, vocab.P_EDGE_RELATION, vocab.P_EDGE_OBJECT, vocab.P_WEIGHT
        xsd_double = vocab.XSD_DOUBLE
        predicates: dict[str, tuple[str, str, bool]] = {}
        seen: dict[int, int] = {}  # hash of (start, relation, end) -> _PLAIN or _NODED
        for a in self.assertions():
            if not a.start or not a.end:
                continue
            found = predicates.get(a.relation)
            if found is None:
                row = relations.conceptnet(a.relation)
                found = predicates[a.relation] = (row.predicate, row.key, row.negated)
            predicate, key, negated = found
            lines = []
            for text in (a.start, a.end):
                if text not in concept_iris:
                    c = concept_iris[text] = vocab.concept(text)
                    counts.concepts += 1
                    w = vocab.word(text)
                    lines.append(f"<{c}> <{t}> <{c_class}> .\n<{c}> <{p_word}> <{w}> .\n")
                    if text not in words:
                        words.add(text)
                        counts.new_words += 1
                        lines.append(f"<{w}> <{t}> <{w_class}> .\n<{w}> <{label}> {ntriples.literal(text)} .\n")
            s, o = concept_iris[a.start], concept_iris[a.end]
            counts.edges += 1
            counts.relations[key] += 1
            if negated:
                counts.negated_edges += 1
            lines.append(f"<{s}> <{predicate}> <{o}> .\n")
            triple_key = hash((s, predicate, o))
            state = seen.get(triple_key)
            if a.weight != 1.0 or state == _NODED:
                e = vocab.edge(f"{s} {predicate} {o}")
                if state != _NODED:
                    counts.weighted_edges += 1
                    lines.append(f"<{e}> <{p_subj}> <{s}> .\n<{e}> <{p_rel}> <{predicate}> .\n<{e}> <{p_obj}> <{o}> .\n")
                    if state == _PLAIN:  # an earlier assertion of this triple had weight 1.0
                        lines.append(f"<{e}> <{p_weight}> \"1.0\"^^<{xsd_double}> .\n")
                    seen[triple_key] = _NODED
                lines.append(f"<{e}> <{p_weight}> \"{a.weight!r}\"^^<{xsd_double}> .\n")
            elif state is None:
                seen[triple_key] = _PLAIN
            yield "".join(lines)
