"""Keep chosen triples as a build's N-Triples stream flows into the store.

The walk graph (:mod:`htask.ontology.ppr`) is made of about 1.4 million
triples of a dozen predicates.  Reading them back out of Oxigraph costs
20-30 microseconds a triple (each one's strings are looked up in RocksDB),
about 40 s on two cores, right after the build had every one of them in hand as
text.  A :class:`PredicateTap` sees each chunk before the bulk load and keeps
the (subject, object) text of the predicates asked for, so the graph of a new
store is made from the same triples without that second pass.

What it keeps is what the store answers for the same pattern: a triple
given twice is kept once (a store is a set), IRIs as written, and literals
unescaped (:mod:`htask.ontology.ntriples` escapes only backslash, quote,
newline and carriage return).  Blank nodes are not written by any source.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator

_UNESCAPE = {"\\\\": "\\", '\\"': '"', "\\n": "\n", "\\r": "\r"}


def _literal_text(term: str) -> str:
    """The lexical form of an N-Triples object: an IRI's text, or a literal's unescaped value."""
    if term[0] == "<":
        return term[1:-1]
    body = term[1:term.rindex('"')]
    if "\\" not in body:
        return body
    out, i = [], 0
    while i < len(body):
        ch = body[i]
        if ch == "\\" and i + 1 < len(body):
            out.append(_UNESCAPE.get(body[i:i + 2], body[i:i + 2]))
            i += 2
        else:
            out.append(ch)
            i += 1
    return "".join(out)


class PredicateTap:
    """Called with each N-Triples chunk of a build; keeps the triples whose predicate was asked for."""

    def __init__(self, predicates: Iterable[str]) -> None:
        self._kept: dict[str, dict[tuple[str, str], None]] = {f"<{p}>": {} for p in predicates}

    def __call__(self, chunk: str) -> None:
        kept = self._kept
        for line in chunk.split("\n"):  # not splitlines(): it also breaks at U+2028 and others inside literals
            if not line:
                continue
            subject, _, rest = line.partition(" ")
            predicate, _, obj = rest.partition(" ")
            bucket = kept.get(predicate)
            if bucket is not None:
                bucket[(subject[1:-1], _literal_text(obj[:-2].rstrip()))] = None

    def __len__(self) -> int:
        """How many distinct triples the tap kept."""
        return sum(len(bucket) for bucket in self._kept.values())

    def pairs(self, predicate: str) -> Iterator[tuple[str, str]]:
        """(subject, object) text of every kept triple with ``predicate``, each once."""
        bucket = self._kept.get(f"<{predicate}>")
        if bucket is None:
            raise KeyError(f"the tap was not asked to keep {predicate}")
        return iter(bucket)

    def tapped(self, chunks: Iterable[str]) -> Iterator[str]:
        """``chunks`` unchanged, each seen by the tap on its way."""
        for chunk in chunks:
            self(chunk)
            yield chunk
