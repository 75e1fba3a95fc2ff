"""The one relation table: WordNet pointers and ConceptNet relations as RDF predicates.

Each row says what a relation is called, which predicate the store uses for it,
how it reads in an explanation ("{0} is a kind of {1}"), and whether it counts
for the neighbourhoods used in scoring.  Loading, neighbourhoods, ``htask
ontology info`` and explanations all read this table, so adding a relation is
one new row here.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from htask.ontology import vocab


@dataclass(frozen=True)
class Relation:
    """One relation type of the semantic memory.

    ``symbol`` is the WordNet pointer symbol (data.* files) or the ConceptNet
    relation URI.  ``level`` is ``synset`` for semantic pointers, ``sense`` for
    WordNet's lexical pointers (between lemmas) and ``concept`` for ConceptNet.
    ``inverse`` names the relation WordNet stores the other way round (so the
    neighbourhood need not follow edges backwards); ``symmetric`` relations hold
    both ways.  ``neighbourhood`` says whether the relation links a term to its
    neighbours for scoring; ``negated`` marks ConceptNet's ``/r/Not...`` forms,
    which are stored but never counted as relatedness.
    """

    key: str
    source: str  # "wordnet" | "conceptnet"
    symbol: str
    level: str  # "synset" | "sense" | "concept"
    template: str
    neighbourhood: bool = True
    symmetric: bool = False
    inverse: str | None = None
    negated: bool = False

    @property
    def predicate(self) -> str:
        """The predicate IRI, minted by :mod:`htask.ontology.vocab`."""
        if self.source == "wordnet":
            return vocab.wordnet_relation(self.key)
        return vocab.conceptnet_relation(self.key)

    def explain(self, subject: str, obj: str) -> str:
        """The relation as an English sentence about two labels."""
        return self.template.format(subject, obj)


def _wn(key: str, symbol: str, template: str, level: str = "synset", **kw: object) -> Relation:
    return Relation(key=key, source="wordnet", symbol=symbol, level=level, template=template, **kw)  # type: ignore[arg-type]


# WordNet 3.0 pointer symbols (wninput(5WN)).  Every symbol that occurs in the
# data files has a row, so nothing is dropped; the domain, verb-group and
# participle pointers are stored but kept out of neighbourhoods (domains link a
# word to a whole field such as "cooking", which would make everything related).
WORDNET_RELATIONS: tuple[Relation, ...] = (
    _wn("hypernym", "@", "{0} is a kind of {1}", inverse="hyponym"),
    _wn("instance_hypernym", "@i", "{0} is an instance of {1}", inverse="instance_hyponym"),
    _wn("hyponym", "~", "{1} is a kind of {0}", inverse="hypernym"),
    _wn("instance_hyponym", "~i", "{1} is an instance of {0}", inverse="instance_hypernym"),
    _wn("member_holonym", "#m", "{0} is a member of {1}", inverse="member_meronym"),
    _wn("substance_holonym", "#s", "{0} is a substance of {1}", inverse="substance_meronym"),
    _wn("part_holonym", "#p", "{0} is a part of {1}", inverse="part_meronym"),
    _wn("member_meronym", "%m", "{1} is a member of {0}", inverse="member_holonym"),
    _wn("substance_meronym", "%s", "{1} is a substance of {0}", inverse="substance_holonym"),
    _wn("part_meronym", "%p", "{1} is a part of {0}", inverse="part_holonym"),
    _wn("attribute", "=", "{0} is an attribute value of {1}", symmetric=True),
    _wn("entailment", "*", "{0} entails {1}"),
    _wn("cause", ">", "{0} causes {1}"),
    _wn("also_see", "^", "see also: {0} and {1}", symmetric=True),
    _wn("verb_group", "$", "{0} and {1} are similar verb senses", symmetric=True, neighbourhood=False),
    _wn("similar_to", "&", "{0} is similar to {1}", symmetric=True),
    _wn("antonym", "!", "{0} is the opposite of {1}", level="sense", symmetric=True),
    _wn("derivation", "+", "{0} and {1} are derivationally related forms", level="sense", symmetric=True),
    _wn("pertainym", "\\", "{0} pertains to {1}", level="sense"),
    _wn("participle", "<", "{0} is a participle of {1}", level="sense", neighbourhood=False),
    _wn("topic_domain", ";c", "{0} belongs to the topic {1}", neighbourhood=False, inverse="topic_member"),
    _wn("region_domain", ";r", "{0} belongs to the region {1}", neighbourhood=False, inverse="region_member"),
    _wn("usage_domain", ";u", "{0} is used as {1}", neighbourhood=False, inverse="usage_member"),
    _wn("topic_member", "-c", "{1} belongs to the topic {0}", neighbourhood=False, inverse="topic_domain"),
    _wn("region_member", "-r", "{1} belongs to the region {0}", neighbourhood=False, inverse="region_domain"),
    _wn("usage_member", "-u", "{1} is used as {0}", neighbourhood=False, inverse="usage_domain"),
)


def _cn(name: str, template: str, **kw: object) -> Relation:
    return Relation(key=name, source="conceptnet", symbol="/r/" + name, level="concept", template=template, **kw)  # type: ignore[arg-type]


# ConceptNet 5 relations (and the ConceptNet 4 ones its English data still uses).
_CONCEPTNET_POSITIVE: tuple[Relation, ...] = (
    _cn("RelatedTo", "{0} is related to {1}", symmetric=True),
    _cn("FormOf", "{0} is a form of {1}"),
    _cn("IsA", "{0} is a kind of {1}"),
    _cn("PartOf", "{0} is a part of {1}"),
    _cn("HasA", "{0} has {1}"),
    _cn("UsedFor", "{0} is used for {1}"),
    _cn("CapableOf", "{0} can {1}"),
    _cn("AtLocation", "{0} is found at {1}"),
    _cn("Causes", "{0} causes {1}"),
    _cn("HasSubevent", "{1} happens as part of {0}"),
    _cn("HasFirstSubevent", "{0} begins with {1}"),
    _cn("HasLastSubevent", "{0} ends with {1}"),
    _cn("HasPrerequisite", "{0} needs {1}"),
    _cn("HasProperty", "{0} is {1}"),
    _cn("MotivatedByGoal", "{0} is done to {1}"),
    _cn("ObstructedBy", "{0} is obstructed by {1}"),
    _cn("Desires", "{0} wants {1}"),
    _cn("CreatedBy", "{0} is created by {1}"),
    _cn("Synonym", "{0} means the same as {1}", symmetric=True),
    _cn("Antonym", "{0} is the opposite of {1}", symmetric=True),
    _cn("DistinctFrom", "{0} is distinct from {1}", symmetric=True),
    _cn("DerivedFrom", "{0} is derived from {1}"),
    _cn("SymbolOf", "{0} symbolises {1}"),
    _cn("DefinedAs", "{0} is defined as {1}"),
    _cn("MannerOf", "{0} is a way to {1}"),
    _cn("LocatedNear", "{0} is found near {1}", symmetric=True),
    _cn("HasContext", "{0} is used in the context of {1}"),
    _cn("SimilarTo", "{0} is similar to {1}", symmetric=True),
    _cn("EtymologicallyRelatedTo", "{0} is etymologically related to {1}", symmetric=True),
    _cn("EtymologicallyDerivedFrom", "{0} is etymologically derived from {1}"),
    _cn("CausesDesire", "{0} makes you want {1}"),
    _cn("MadeOf", "{0} is made of {1}"),
    _cn("ReceivesAction", "{0} can be {1}"),
    _cn("InstanceOf", "{0} is an instance of {1}"),
    _cn("Entails", "{0} entails {1}"),
    _cn("SimilarSize", "{0} is about the size of {1}", symmetric=True),
    _cn("InheritsFrom", "{0} inherits from {1}"),
    _cn("HasPainIntensity", "{0} has pain intensity {1}"),
    _cn("HasPainCharacter", "{0} has pain character {1}"),
    _cn("ExternalURL", "{0} is described at {1}", neighbourhood=False),
)

# The negated forms ConceptNet uses: stored (they are knowledge too), never neighbours.
_NEGATABLE = (
    "IsA HasProperty UsedFor AtLocation CapableOf HasSubevent HasFirstSubevent HasLastSubevent "
    "HasPrerequisite HasA Causes MotivatedByGoal Desires CausesDesire PartOf MadeOf CreatedBy "
    "ReceivesAction DefinedAs LocatedNear RelatedTo"
).split()
CONCEPTNET_RELATIONS: tuple[Relation, ...] = _CONCEPTNET_POSITIVE + tuple(
    _cn("Not" + name, "it is not true that " + next(r.template for r in _CONCEPTNET_POSITIVE if r.key == name),
        neighbourhood=False, negated=True)
    for name in _NEGATABLE
)

ALL_RELATIONS: tuple[Relation, ...] = WORDNET_RELATIONS + CONCEPTNET_RELATIONS


@lru_cache(maxsize=None)
def _by_symbol() -> dict[str, Relation]:
    return {r.symbol: r for r in WORDNET_RELATIONS}


@lru_cache(maxsize=None)
def _by_predicate() -> dict[str, Relation]:
    return {r.predicate: r for r in ALL_RELATIONS}


@lru_cache(maxsize=None)
def _by_key() -> dict[tuple[str, str], Relation]:
    return {(r.source, r.key): r for r in ALL_RELATIONS}


def wordnet_pointer(symbol: str) -> Relation:
    """The row for a WordNet pointer symbol; KeyError for a symbol WordNet 3.0 does not define."""
    return _by_symbol()[symbol]


def wordnet(key: str) -> Relation:
    """The row for a WordNet relation key (``hypernym``)."""
    return _by_key()[("wordnet", key)]


def conceptnet(relation_uri: str) -> Relation:
    """The row for a ConceptNet relation URI (``/r/IsA``).

    A relation the table does not list (ConceptNet 5.7 has a few ``/r/dbpedia/...``
    ones) gets a row made on the fly: ``Not...`` names are negated, the others
    count as plain relatedness with a generic template.
    """
    name = relation_uri[3:] if relation_uri.startswith("/r/") else relation_uri
    found = _by_key().get(("conceptnet", name))
    if found is not None:
        return found
    negated = name.startswith("Not") and name[3:4].isupper()
    return _cn(name, "{0} " + name + " {1}", neighbourhood=not negated, negated=negated)


def by_predicate(predicate: str) -> Relation | None:
    """The row for a predicate IRI, or None for a predicate that is not a relation."""
    found = _by_predicate().get(predicate)
    if found is None and predicate.startswith(vocab.CN_REL):
        return conceptnet(predicate[len(vocab.CN_REL) :])
    return found
