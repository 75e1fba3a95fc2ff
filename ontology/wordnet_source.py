"""WordNet 3.0 through NLTK: find the data, and turn it into triples.

NLTK's own ``corpora/wordnet`` is used when ``nltk.data`` finds it.  Otherwise
Debian's ``wordnet-base`` + ``wordnet-sense-index`` files (``/usr/share/wordnet``)
are laid out as an NLTK corpus in the user's cache directory: copies of the
Debian files (NLTK 3.10 refuses symlinks and hard links out of its root) plus a generated ``lexnames`` (Debian does not ship it), and that
directory is appended to ``nltk.data.path``, because NLTK 3.10 only reads data
from there.  Both roads end in the same NLTK reader, so the store and the
language helpers (lemmatiser) see the same WordNet.
"""

from __future__ import annotations

import hashlib
import os
import shutil
from collections.abc import Iterator
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

from htask.core.errors import StoreError
from htask.ontology import relations, vocab

if TYPE_CHECKING:  # pragma: no cover
    from nltk.corpus.reader.wordnet import WordNetCorpusReader

DEBIAN_WORDNET = Path("/usr/share/wordnet")

# The 45 lexicographer files of WordNet 3.0, by number (lexnames(5WN)); the last
# column is the syntactic category (1 noun, 2 verb, 3 adjective, 4 adverb).
LEXNAMES: tuple[str, ...] = (
    "adj.all", "adj.pert", "adv.all", "noun.Tops", "noun.act", "noun.animal", "noun.artifact",
    "noun.attribute", "noun.body", "noun.cognition", "noun.communication", "noun.event",
    "noun.feeling", "noun.food", "noun.group", "noun.location", "noun.motive", "noun.object",
    "noun.person", "noun.phenomenon", "noun.plant", "noun.possession", "noun.process",
    "noun.quantity", "noun.relation", "noun.shape", "noun.state", "noun.substance", "noun.time",
    "verb.body", "verb.change", "verb.cognition", "verb.communication", "verb.competition",
    "verb.consumption", "verb.contact", "verb.creation", "verb.emotion", "verb.motion",
    "verb.perception", "verb.possession", "verb.social", "verb.stative", "verb.weather", "adj.ppl",
)
_CATEGORY = {"noun": 1, "verb": 2, "adj": 3, "adv": 4}
_DATA_POS = {"noun": "noun", "verb": "verb", "adj": "adj", "adv": "adv"}

# The files NLTK's reader opens; all come from the two Debian packages except lexnames.
WORDNET_FILES = (
    "cntlist.rev", "index.sense", "index.adj", "index.adv", "index.noun", "index.verb",
    "data.adj", "data.adv", "data.noun", "data.verb", "adj.exc", "adv.exc", "noun.exc", "verb.exc",
)
# The files whose checksums identify the WordNet a store was built from.
CHECKSUM_FILES = ("lexnames", "data.adj", "data.adv", "data.noun", "data.verb", "index.sense")


def lexnames_text() -> str:
    """The ``lexnames`` file NLTK expects: ``NN<TAB>name<TAB>category`` per line."""
    lines = [f"{i:02d}\t{name}\t{_CATEGORY[name.split('.')[0]]}" for i, name in enumerate(LEXNAMES)]
    return "\n".join(lines) + "\n"


def check_lexnames(root: Path) -> None:
    """Check that every synset's lexicographer file number names a file of its part of speech.

    A wrong ``lexnames`` table would silently mislabel synsets, so a generated
    one is checked against the numbers the data files actually use.
    """
    names = [line.split()[1] for line in (root / "lexnames").read_text().splitlines() if line.strip()]
    for pos in _DATA_POS:
        seen: set[int] = set()
        with open(root / f"data.{pos}", "rb") as fp:
            for line in fp:
                if line.startswith(b"  "):
                    continue  # licence header
                seen.add(int(line.split(b" ", 2)[1]))
        for number in sorted(seen):
            if number >= len(names) or names[number].split(".")[0] != pos:
                raise StoreError(
                    f"lexnames does not match {root / f'data.{pos}'}: file number {number:02d} "
                    f"is {names[number] if number < len(names) else 'missing'}"
                )


def cache_dir() -> Path:
    """htask's cache directory (``HTASK_CACHE`` or the platform's user cache dir)."""
    explicit = os.environ.get("HTASK_CACHE")
    if explicit:
        return Path(explicit)
    import platformdirs

    return Path(platformdirs.user_cache_dir("htask"))


def _prepare_debian_corpus(debian: Path, nltk_root: Path) -> Path:
    """Lay out Debian's WordNet as ``nltk_root/corpora/wordnet`` and return that directory."""
    missing = [name for name in WORDNET_FILES if not (debian / name).exists()]
    if missing:
        raise StoreError(
            f"WordNet 3.0 not found: NLTK has no corpora/wordnet and {debian} lacks {', '.join(missing)} "
            "(install the Debian packages wordnet-base and wordnet-sense-index, or run "
            "`python -m nltk.downloader wordnet`)"
        )
    target = nltk_root / "corpora" / "wordnet"
    target.mkdir(parents=True, exist_ok=True)
    for name in WORDNET_FILES:
        link = target / name
        if not link.exists():
            tmp = target / f".{name}.{os.getpid()}"
            # A copy (about 35 MB, once): NLTK 3.10 refuses symlinks that leave
            # its root and multiply-linked files, so neither kind of link works.
            shutil.copyfile(debian / name, tmp)
            os.replace(tmp, link)
    lexnames = target / "lexnames"
    text = lexnames_text()
    if not lexnames.exists() or lexnames.read_text() != text:
        tmp = target / f".lexnames.{os.getpid()}"
        tmp.write_text(text)
        os.replace(tmp, lexnames)
    check_lexnames(target)
    return target


@lru_cache(maxsize=1)
def wordnet_root() -> Path:
    """The directory NLTK reads WordNet from, preparing the Debian layout if need be."""
    import nltk

    try:
        return Path(str(nltk.data.find("corpora/wordnet")))
    except LookupError:
        pass
    nltk_root = cache_dir() / "nltk_data"
    _prepare_debian_corpus(Path(os.environ.get("HTASK_WORDNET_DIR", DEBIAN_WORDNET)), nltk_root)
    if str(nltk_root) not in nltk.data.path:
        nltk.data.path.append(str(nltk_root))
    try:
        return Path(str(nltk.data.find("corpora/wordnet")))
    except LookupError as exc:  # pragma: no cover - the layout was just made
        raise StoreError(f"NLTK cannot read the WordNet prepared in {nltk_root}") from exc


@lru_cache(maxsize=1)
def open_wordnet() -> WordNetCorpusReader:
    """NLTK's WordNet reader (``nltk.corpus.wordnet``), with the data found or prepared first."""
    import warnings

    wordnet_root()
    from nltk.corpus import wordnet

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "multilingual functions are not available"
        wordnet.ensure_loaded()
    return wordnet


def source_checksums(root: Path | None = None) -> dict[str, str]:
    """sha256 of the WordNet files a build reads, for the store's manifest."""
    root = root or wordnet_root()
    sums = {}
    for name in CHECKSUM_FILES:
        digest = hashlib.sha256()
        with open(root / name, "rb") as fp:
            for block in iter(lambda: fp.read(1 << 20), b""):
                digest.update(block)
        sums[name] = digest.hexdigest()
    return sums


# A literal object is a plain tuple (text, XSD datatype IRI or None, language or None):
# a build makes over a million of them, and tuples cost a tenth of a dataclass.
Lit = tuple[str, "str | None", "str | None"]


def lit(value: str, datatype: str | None = None, language: str | None = None) -> Lit:
    """A literal object; an IRI object is a plain ``str``."""
    return (value, datatype, language)


Triple = tuple[str, str, "str | Lit"]  # (subject IRI, predicate IRI, IRI or literal)


@dataclass
class WordNetCounts:
    synsets: int = 0
    senses: int = 0
    words: int = 0
    synset_pointers: int = 0
    sense_pointers: int = 0


def _key(pos: str, offset: int) -> tuple[str, int]:
    return ("a" if pos == "s" else pos, offset)


def iter_triples(reader: WordNetCorpusReader | None = None, counts: WordNetCounts | None = None) -> Iterator[Triple]:
    """Every WordNet triple of the store, synset by synset.

    Lexical pointers (antonym, derivation, pertainym, participle, and the
    lexical also-see/verb-group pointers) stay between sense nodes, exactly as
    WordNet states them; semantic pointers are between synsets.
    """
    wn = reader or open_wordnet()
    counts = counts if counts is not None else WordNetCounts()
    synsets = list(wn.all_synsets())
    names = {_key(s.pos(), s.offset()): s.name() for s in synsets}
    offsets_by_lemma = wn._lemma_pos_offset_map  # lemma -> pos -> [offsets in sense order]
    words_seen: set[str] = set()
    t_synset, t_sense, t_word = vocab.SYNSET_CLASS, vocab.SENSE_CLASS, vocab.WORD_CLASS
    rdf_type, xsd_int = vocab.RDF_TYPE, vocab.XSD_INTEGER

    for syn in synsets:
        name = syn.name()
        pos = syn.pos()
        s_iri = vocab.synset(name)
        counts.synsets += 1
        yield s_iri, rdf_type, t_synset
        yield s_iri, vocab.RDFS_LABEL, (name, None, None)
        yield s_iri, vocab.P_POS, (pos, None, None)
        yield s_iri, vocab.P_LEXNAME, (syn.lexname(), None, None)
        yield s_iri, vocab.P_OFFSET, (str(syn.offset()), xsd_int, None)
        yield s_iri, vocab.SKOS_DEFINITION, (syn.definition(), None, "en")
        for symbol, targets in syn._pointers.items():
            predicate = relations.wordnet_pointer(symbol).predicate
            for t_pos, t_off in targets:
                counts.synset_pointers += 1
                yield s_iri, predicate, vocab.synset(names[_key(t_pos, t_off)])
        lemmas = syn.lemmas()
        for lemma in lemmas:
            lname = lemma.name()
            sense_iri = vocab.sense(name, lname)
            norm = vocab.normalise_word(lname)
            w_iri = vocab.word(norm)
            counts.senses += 1
            yield sense_iri, rdf_type, t_sense
            yield sense_iri, vocab.RDFS_LABEL, (lname, None, None)
            yield sense_iri, vocab.P_SYNSET, s_iri
            yield sense_iri, vocab.P_WORD, w_iri
            order = offsets_by_lemma.get(lname.lower(), {}).get(pos, [])
            if syn.offset() in order:
                yield sense_iri, vocab.P_RANK, (str(order.index(syn.offset()) + 1), xsd_int, None)
            if norm not in words_seen:
                words_seen.add(norm)
                counts.words += 1
                yield w_iri, rdf_type, t_word
                yield w_iri, vocab.RDFS_LABEL, (norm, None, None)
        for (source_lemma, symbol), targets in syn._lemma_pointers.items():
            predicate = relations.wordnet_pointer(symbol).predicate
            source_iri = vocab.sense(name, source_lemma)
            for t_pos, t_off, t_index in targets:
                target = wn.synset_from_pos_and_offset(t_pos, t_off)
                counts.sense_pointers += 1
                yield source_iri, predicate, vocab.sense(target.name(), target.lemmas()[t_index].name())
