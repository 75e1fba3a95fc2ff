"""Read-only SPARQL for ``htask ontology query``.

The query text is the user's, so it is checked before it runs: rdflib must
parse it as a query (SELECT, ASK, CONSTRUCT, DESCRIBE); anything that parses
as an update (INSERT, DELETE, LOAD, CLEAR, DROP...) is refused.  The store is
opened read-only as well, so this is a clear message rather than the only guard.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from htask.core.errors import InvalidInput

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory


@dataclass
class QueryResult:
    kind: str  # SELECT | ASK | CONSTRUCT
    variables: list[str] = field(default_factory=list)
    rows: list[list[str | None]] = field(default_factory=list)
    boolean: bool | None = None
    truncated: bool = False

    def as_dict(self) -> dict[str, Any]:
        doc: dict[str, Any] = {"kind": self.kind}
        if self.kind == "ASK":
            doc["boolean"] = self.boolean
            return doc
        doc["variables"] = self.variables
        doc["rows"] = [dict(zip(self.variables, row)) for row in self.rows]
        doc["truncated"] = self.truncated
        return doc


def check_read_only(sparql: str) -> None:
    """InvalidInput unless ``sparql`` is a well-formed read-only query."""
    from pyparsing import ParseException
    from rdflib.plugins.sparql.parser import parseQuery, parseUpdate

    if not sparql.strip():
        raise InvalidInput("empty SPARQL query")
    try:
        parseQuery(sparql)
        return
    except ParseException as exc:
        query_error = exc
    try:
        parseUpdate(sparql)
    except ParseException:
        pass
    else:
        raise InvalidInput("only read-only queries are allowed (SELECT, ASK, CONSTRUCT, DESCRIBE); updates are refused")
    raise InvalidInput(f"invalid SPARQL query: {query_error.msg} at line {query_error.lineno}, column {query_error.col}")


def _text(term: Any) -> str | None:
    return None if term is None else str(term)


def run_read_only(memory: SemanticMemory, sparql: str, limit: int | None = None) -> QueryResult:
    """Run a user's query after :func:`check_read_only`; rows as plain strings."""
    check_read_only(sparql)
    try:
        result = memory.graph.query(sparql)
    except Exception as exc:  # the engine's own errors (unknown function, bad IRI...)
        raise InvalidInput(f"SPARQL query failed: {exc}") from exc
    if result.type == "ASK":
        return QueryResult(kind="ASK", boolean=bool(result.askAnswer))
    out = QueryResult(kind=result.type)
    if result.type == "SELECT":
        out.variables = [str(v) for v in result.vars or []]
        rows = (list(row) for row in result)
    else:
        out.variables = ["subject", "predicate", "object"]
        rows = (list(t) for t in result)
    for row in rows:
        if limit is not None and len(out.rows) >= limit:
            out.truncated = True
            break
        out.rows.append([_text(v) for v in row])
    return out
