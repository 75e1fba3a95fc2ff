"""N-Triples text for bulk loads.

A build hands Oxigraph N-Triples text rather than Python term objects: parsing
then happens in Rust, and the sources can write a whole synset or assertion
as one formatted string - several times faster than a term object per triple.
IRIs come from :mod:`htask.ontology.vocab`, which percent-encodes everything
N-Triples forbids in an IRI, so only literals need escaping here.
"""

from __future__ import annotations

_ESCAPES = str.maketrans({"\\": "\\\\", '"': '\\"', "\n": "\\n", "\r": "\\r"})


def literal(text: str, datatype: str | None = None, language: str | None = None) -> str:
    """A literal term: ``"text"``, ``"text"@en`` or ``"text"^^<datatype>``."""
    body = '"' + text.translate(_ESCAPES) + '"'
    if language:
        return f"{body}@{language}"
    if datatype:
        return f"{body}^^<{datatype}>"
    return body


def triple(s: str, p: str, o: str) -> str:
    """One line with IRIs ``s``, ``p`` and object ``o`` (an IRI, or a term from :func:`literal`)."""
    obj = o if o.startswith('"') else f"<{o}>"
    return f"<{s}> <{p}> {obj} .\n"
