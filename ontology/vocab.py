"""The one place that mints IRIs for the semantic memory.

Every other module asks this one for an IRI, so the store, the SPARQL queries,
the endpoint and the project's Turtle files always agree on spelling.  IRIs are
plain strings here (no rdflib import) so the bulk loader stays fast; callers
wrap them in rdflib/pyoxigraph terms as they need.

Layout (``BASE`` is a reserved ``.invalid`` host: these are names, not addresses):

* synset   ``BASE/wn/cup.n.01``            (NLTK's synset name, percent-encoded)
* sense    ``BASE/wn/sense/cup.n.01.cup``  (a lemma of a synset: NLTK's lemma name)
* word     ``BASE/word/cup``               (shared by WordNet lemmas and ConceptNet concepts)
* concept  ``http://conceptnet.io/c/en/cup`` (ConceptNet's own IRI for the concept)
* edge     ``BASE/edge/<hash>``            (a ConceptNet triple's node, carries its weights)
* WordNet predicates ``BASE/wnrel/hypernym``; ConceptNet predicates ``http://conceptnet.io/r/IsA``
* schema terms ``BASE/schema#Synset`` and friends.
"""

from __future__ import annotations

from htask.core.reading import clean_text

import hashlib
import re
from urllib.parse import quote, unquote

BASE = "http://htask.invalid/"
SCHEMA = BASE + "schema#"
WN = BASE + "wn/"
WN_SENSE = BASE + "wn/sense/"
WORD = BASE + "word/"
WN_REL = BASE + "wnrel/"
EDGE = BASE + "edge/"
MANIFEST = BASE + "manifest"
CONCEPTNET = "http://conceptnet.io"
CN_CONCEPT_EN = CONCEPTNET + "/c/en/"
CN_REL = CONCEPTNET + "/r/"

RDF_TYPE = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
RDFS_LABEL = "http://www.w3.org/2000/01/rdf-schema#label"
SKOS_DEFINITION = "http://www.w3.org/2004/02/skos/core#definition"
XSD_DOUBLE = "http://www.w3.org/2001/XMLSchema#double"
XSD_INTEGER = "http://www.w3.org/2001/XMLSchema#integer"

# Characters kept as they are in a local name; everything else is percent-encoded
# (UTF-8), so any lemma or ConceptNet text gives a valid, reversible IRI.
_SAFE = "_-.~'"
_SPACES = re.compile(r"\s+")


_PLAIN = re.compile(r"[A-Za-z0-9_.~'-]*")


def _local(text: str) -> str:
    # Most names need no escaping; skipping quote() for them halves a WordNet build's IRI cost.
    if _PLAIN.fullmatch(text):
        return text
    # A lone surrogate (an undecodable byte from argv or stdin) has no UTF-8 form; it
    # becomes U+FFFD, so an IRI can always be built and simply names no node.
    return quote(clean_text(text)[0], safe=_SAFE)


def schema(name: str) -> str:
    """A class or property of htask's own schema (``Synset``, ``word``, ``weight``...)."""
    return SCHEMA + name


# Classes and properties, named once so a typo is an AttributeError, not a silent miss.
SYNSET_CLASS = schema("Synset")
SENSE_CLASS = schema("Sense")
WORD_CLASS = schema("Word")
CONCEPT_CLASS = schema("Concept")
EDGE_CLASS = schema("Edge")
P_POS = schema("pos")
P_LEXNAME = schema("lexname")
P_OFFSET = schema("offset")
P_SENSE = schema("sense")  # word -> sense
P_SYNSET = schema("synset")  # sense -> synset
P_RANK = schema("rank")  # sense's rank among the word's senses of that part of speech (1 = most frequent)
P_COUNT = schema("count")  # sense's tagged-corpus frequency (cntlist)
P_WORD = schema("word")  # sense or concept -> word
P_EDGE_SUBJECT = schema("subject")
P_EDGE_RELATION = schema("relation")
P_EDGE_OBJECT = schema("object")
P_WEIGHT = schema("weight")
P_DATASET = schema("dataset")
P_SOURCE_URI = schema("sourceUri")


def normalise_word(text: str) -> str:
    """The key under which WordNet lemmas and ConceptNet concepts meet.

    Lower case, surrounding space stripped, inner runs of whitespace as one
    underscore: WordNet's ``ice_cream`` and ConceptNet's ``/c/en/ice_cream``
    and a user's ``Ice cream`` all give ``ice_cream``.
    """
    return _SPACES.sub("_", text.strip()).lower()


def synset(name: str) -> str:
    """IRI of a WordNet synset from its NLTK name, e.g. ``cup.n.01``."""
    return WN + _local(name)


def synset_name(iri: str) -> str:
    """Inverse of :func:`synset`."""
    if not iri.startswith(WN) or iri.startswith(WN_SENSE):
        raise ValueError(f"not a synset IRI: {iri}")
    return unquote(iri[len(WN) :])


def synset_parts(iri: str) -> tuple[str, str, int]:
    """(lemma, part-of-speech letter, sense number) of a synset IRI: ``cup.n.01`` -> ("cup", "n", 1)."""
    lemma, pos, number = synset_name(iri).rsplit(".", 2)
    return lemma, pos, int(number)


_SENSE_PARTS = re.compile(r"^(.*?\.[nvasr]\.\d{2})\.(.*)$", re.S)


def sense_parts(iri: str) -> tuple[str, str] | None:
    """(synset name, lemma) of a sense IRI (inverse of :func:`sense`); None for an IRI of another shape.

    The synset's name ends in its part of speech and a two-digit number, so the
    first such ending splits it from the lemma (all 206,978 senses of WordNet 3.0
    split so, as ``tests/test_lexicon.py`` checks against the store's triples).
    """
    if not iri.startswith(WN_SENSE):
        return None
    found = _SENSE_PARTS.match(unquote(iri[len(WN_SENSE):]))
    return (found.group(1), found.group(2)) if found else None


def synset_pos(name: str) -> str:
    """The part of speech of the synset NLTK names ``name`` (``s`` for a satellite adjective).

    NLTK spells it into the name, and the build writes the store's ``pos``
    triple from the same synset, so reading it here saves a lookup per sense.
    """
    return name.rsplit(".", 2)[1]


def sense(synset_name_: str, lemma_name: str) -> str:
    """IRI of one lemma of one synset (a WordNet sense), e.g. ``cup.n.01.cup``."""
    return WN_SENSE + _local(f"{synset_name_}.{lemma_name}")


def word(text: str) -> str:
    """IRI of a word node; ``text`` is normalised with :func:`normalise_word`."""
    return WORD + _local(normalise_word(text))


def word_text(iri: str) -> str:
    """Inverse of :func:`word`: the normalised text."""
    if not iri.startswith(WORD):
        raise ValueError(f"not a word IRI: {iri}")
    return unquote(iri[len(WORD) :])


def wordnet_relation(key: str) -> str:
    """Predicate IRI of a WordNet pointer type (``hypernym``, ``antonym``...)."""
    return WN_REL + key


def conceptnet_relation(name: str) -> str:
    """Predicate IRI of a ConceptNet relation from its name or URI (``IsA`` or ``/r/IsA``)."""
    if name.startswith("/r/"):
        name = name[3:]
    return CN_REL + "/".join(_local(part) for part in name.split("/"))


def concept(text: str) -> str:
    """IRI of an English ConceptNet concept from its text (``cup``) or URI (``/c/en/cup/n``).

    The part of speech and sense suffixes of a ConceptNet URI are dropped, so
    every ``/c/en/cup/...`` is the one concept ``/c/en/cup``.
    """
    return CN_CONCEPT_EN + _local(concept_text(text))


def concept_text(uri_or_text: str) -> str:
    """The normalised text of a ConceptNet concept URI (``/c/en/ice_cream/n`` -> ``ice_cream``)."""
    if uri_or_text.startswith(CONCEPTNET):
        uri_or_text = uri_or_text[len(CONCEPTNET) :]
    if uri_or_text.startswith("/c/"):
        parts = uri_or_text.split("/")
        if len(parts) < 4:
            raise ValueError(f"not a concept URI: {uri_or_text}")
        return normalise_word(unquote(parts[3]))
    return normalise_word(uri_or_text)


def edge(key: str) -> str:
    """IRI of a weighted ConceptNet edge node, from a string naming the edge (hashed: short, and safe)."""
    digest = hashlib.blake2b(key.encode("utf-8"), digest_size=12).hexdigest()
    return EDGE + digest


def kind_of(iri: str) -> str:
    """Which kind of node an IRI names: synset, sense, word, concept, edge or other."""
    if iri.startswith(WN_SENSE):
        return "sense"
    if iri.startswith(WN):
        return "synset"
    if iri.startswith(WORD):
        return "word"
    if iri.startswith(CN_CONCEPT_EN):
        return "concept"
    if iri.startswith(EDGE):
        return "edge"
    return "other"


def label(iri: str) -> str:
    """A short human label for a node IRI (``cup.n.01``, ``/c/en/cup``, ``cup``)."""
    kind = kind_of(iri)
    if kind == "synset":
        return synset_name(iri)
    if kind == "sense":
        return unquote(iri[len(WN_SENSE) :])
    if kind == "word":
        return word_text(iri)
    if kind == "concept":
        return "/c/en/" + unquote(iri[len(CN_CONCEPT_EN) :])
    return iri
