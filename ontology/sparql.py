"""Read-only SPARQL for ``htask ontology query``.

The query text is the user's, so it is checked before it runs: rdflib must
parse it as a query (SELECT, ASK, CONSTRUCT, DESCRIBE); anything that parses
as an update (INSERT, DELETE, LOAD, CLEAR, DROP...) is refused.  The store is
opened read-only as well, so this is a clear message rather than the only guard.

A read-only query makes no outbound requests either, unless asked: ``SERVICE``
(federation: the engine sends the inner pattern to another endpoint over
HTTP) and ``FROM`` / ``FROM NAMED`` (which some engines dereference) are
refused unless ``allow_service`` is set (``htask ontology query
--allow-service``).  The engine evaluates rows lazily, so errors raised while
iterating them are caught like those raised by ``query()`` itself.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from htask.core.errors import InvalidInput
from htask.core.reading import has_surrogates

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.store import SemanticMemory


@dataclass
class QueryResult:
    """A query's answer, its terms kept as rdflib gave them (for the standard serialisations)."""

    kind: str  # SELECT | ASK | CONSTRUCT | DESCRIBE
    variables: list[str] = field(default_factory=list)
    terms: list[list[Any]] = field(default_factory=list)  # rows (SELECT) or triples (CONSTRUCT, DESCRIBE)
    boolean: bool | None = None
    truncated: bool = False

    @property
    def rows(self) -> list[list[str | None]]:
        """The rows as plain text (the tab-separated output)."""
        return [[_text(v) for v in row] for row in self.terms]

    def to_sparql_json(self) -> dict[str, Any]:
        """The W3C SPARQL 1.1 Query Results JSON document of a SELECT or ASK."""
        if self.kind == "ASK":
            return {"head": {}, "boolean": bool(self.boolean)}
        bindings = [{var: _binding(term) for var, term in zip(self.variables, row) if term is not None}
                    for row in self.terms]
        return {"head": {"vars": self.variables}, "results": {"bindings": bindings}}

    def to_rdf(self, form: str) -> str:
        """A CONSTRUCT or DESCRIBE answer as ``turtle``, ``ntriples`` or ``json-ld`` text."""
        import rdflib

        graph = rdflib.Graph()
        for triple in self.terms:
            graph.add(tuple(triple))
        return graph.serialize(format={"ntriples": "nt"}.get(form, form))


def _binding(term: Any) -> dict[str, str]:
    """One RDF term as the results format writes it: uri, literal (with language or datatype) or bnode."""
    from rdflib import BNode, Literal

    if isinstance(term, Literal):
        out = {"type": "literal", "value": str(term)}
        if term.language:
            out["xml:lang"] = term.language
        elif term.datatype is not None:
            out["datatype"] = str(term.datatype)
        return out
    if isinstance(term, BNode):
        return {"type": "bnode", "value": str(term)}
    return {"type": "uri", "value": str(term)}


MAX_QUERY_CHARS = 100_000
FEDERATION = {"ServiceGraphPattern": "SERVICE", "DatasetClause": "FROM / FROM NAMED"}


def _federation(parsed: Any) -> str | None:
    """The first federating clause in a parsed query (walked without recursion), or None."""
    from rdflib.plugins.sparql.parserutils import CompValue

    todo = [parsed]
    while todo:
        item = todo.pop()
        if isinstance(item, CompValue):
            if item.name in FEDERATION:
                return FEDERATION[item.name]
            todo.extend(item.values())
        elif isinstance(item, (list, tuple)) or hasattr(item, "asList"):
            todo.extend(item)
    return None


def check_read_only(sparql: str, *, allow_service: bool = False) -> None:
    """InvalidInput unless ``sparql`` is a well-formed read-only query (without federation unless allowed)."""
    from pyparsing import ParseException
    from rdflib.plugins.sparql.parser import parseQuery, parseUpdate

    if not sparql.strip():
        raise InvalidInput("empty SPARQL query")
    if has_surrogates(sparql):
        raise InvalidInput("the SPARQL query contains bytes that are not UTF-8")
    if len(sparql) > MAX_QUERY_CHARS:
        raise InvalidInput(f"the SPARQL query is longer than {MAX_QUERY_CHARS} characters")
    try:
        parsed = parseQuery(sparql)
    except ParseException as exc:
        query_error = exc
    except RecursionError:
        raise InvalidInput("the SPARQL query is nested too deeply") from None
    else:
        clause = None if allow_service else _federation(parsed)
        if clause is not None:
            raise InvalidInput(f"{clause} is refused: it makes the query engine fetch data from elsewhere "
                               "(give --allow-service to allow it)")
        return
    try:
        parseUpdate(sparql)
    except (ParseException, RecursionError):
        pass
    else:
        raise InvalidInput("only read-only queries are allowed (SELECT, ASK, CONSTRUCT, DESCRIBE); updates are refused")
    raise InvalidInput(f"invalid SPARQL query: {query_error.msg} at line {query_error.lineno}, column {query_error.col}")


def _text(term: Any) -> str | None:
    return None if term is None else str(term)


def run_read_only(memory: SemanticMemory, sparql: str, limit: int | None = None, *,
                  allow_service: bool = False) -> QueryResult:
    """Run a user's query after :func:`check_read_only`; rows as plain strings."""
    check_read_only(sparql, allow_service=allow_service)
    try:
        return _collect(memory, sparql, limit)
    except InvalidInput:
        raise
    except Exception as exc:  # the engine's own errors (unknown function, bad IRI, a SERVICE that fails...)
        raise InvalidInput(f"SPARQL query failed: {_one_line(exc)}") from exc


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 300 else text[:297] + "..."


def _collect(memory: SemanticMemory, sparql: str, limit: int | None) -> QueryResult:
    """Evaluate and gather the rows (lazily produced by the engine, hence inside the caller's guard)."""
    result = memory.graph.query(sparql)
    if result.type == "ASK":
        return QueryResult(kind="ASK", boolean=bool(result.askAnswer))
    out = QueryResult(kind=result.type)
    if result.type == "SELECT":
        out.variables = [str(v) for v in result.vars or []]
        rows = (list(row) for row in result)
    else:
        rows = (list(t) for t in result)
    for row in rows:
        if limit is not None and len(out.terms) >= limit:
            out.truncated = True
            break
        out.terms.append(row)
    return out
