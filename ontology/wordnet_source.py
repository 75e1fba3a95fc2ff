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
from collections import Counter
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

from htask.core.errors import StoreError
from htask.ontology import ntriples, relations, vocab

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
    """NLTK's WordNet reader over WordNet 3.0, with the data found or prepared first.

    NLTK's reader maps the loaded WordNet onto WordNet 3.0 for the
    multilingual data when it opens, deciding whether to by comparing the data's
    version ("3.0") with a corpus name ("wordnet"), so it always reads
    ``index.sense`` twice and builds the identity map: 6 of its 11 seconds on
    two cores.  The data here is WordNet 3.0 itself, so the map is skipped; no
    part of htask uses the multilingual functions.
    """
    import warnings

    from nltk.corpus.reader.wordnet import WordNetCorpusReader as Reader

    class WordNet30Reader(Reader):
        def map_wn(self, version: str = "wordnet") -> None:
            return None

    root = wordnet_root()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # "multilingual functions are not available"
        return WordNet30Reader(str(root), None)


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


@dataclass
class WordNetCounts:
    synsets: int = 0
    senses: int = 0
    words: int = 0
    triples: int = 0
    relations: Counter[str] = field(default_factory=Counter)


def _key(pos: str, offset: int) -> tuple[str, int]:
    return ("a" if pos == "s" else pos, offset)


_SS_TYPE_FILE = {"1": "n", "2": "v", "3": "a", "4": "r", "5": "a"}  # sense-key ss_type -> data file


def tag_counts(root: Path | None = None) -> dict[tuple[str, str, int], int]:
    """(lemma, data-file pos, offset) -> how often the sense was tagged in WordNet's corpora.

    Read from ``index.sense`` (``sense_key offset sense_number tag_cnt``), the
    file WordNet's own tools take sense frequencies from.  Only non-zero
    counts are kept: most senses were never tagged.
    """
    root = root or wordnet_root()
    counts: dict[tuple[str, str, int], int] = {}
    with open(root / "index.sense", encoding="utf-8") as fp:
        for line in fp:
            parts = line.split()
            if len(parts) < 4 or parts[3] == "0":
                continue
            lemma, _, lex = parts[0].partition("%")
            counts[(lemma, _SS_TYPE_FILE.get(lex[:1], "?"), int(parts[1]))] = int(parts[3])
    return counts


def iter_ntriples(
    reader: WordNetCorpusReader | None = None,
    counts: WordNetCounts | None = None,
    known_words: set[str] | None = None,
) -> Iterator[str]:
    """All of WordNet as N-Triples text, one string (several lines) per synset.

    Per synset: type, label (NLTK name), pos, lexname, offset, gloss
    (``skos:definition``), semantic pointers to synsets.  Per lemma: a sense
    node (type, synset, word, rank within the word's senses of that part of
    speech, and its tag count when WordNet has one).  Per new word: type and label.  Lexical pointers (antonym,
    derivation, pertainym, participle, and lexical also-see/verb-group) stay
    between sense nodes, exactly as WordNet states them.  ``known_words``
    (normalised) already have a word node - ConceptNet's - and gains WordNet's.
    """
    wn = reader or open_wordnet()
    counts = counts if counts is not None else WordNetCounts()
    synsets = list(wn.all_synsets())
    names = {_key(s.pos(), s.offset()): s.name() for s in synsets}
    offsets_by_lemma = wn._lemma_pos_offset_map  # lemma -> pos -> [offsets in sense order]
    words_seen: set[str] = known_words if known_words is not None else set()
    rel_counts = counts.relations
    pointer_rows = {r.symbol: (r.predicate, r.key) for r in relations.WORDNET_RELATIONS}
    t = vocab.RDF_TYPE
    c_syn, c_sense, c_word = vocab.SYNSET_CLASS, vocab.SENSE_CLASS, vocab.WORD_CLASS
    label, p_pos, p_lex, p_off, p_def = vocab.RDFS_LABEL, vocab.P_POS, vocab.P_LEXNAME, vocab.P_OFFSET, vocab.SKOS_DEFINITION
    p_synset, p_word, p_rank, p_count = vocab.P_SYNSET, vocab.P_WORD, vocab.P_RANK, vocab.P_COUNT
    tagged = tag_counts()
    xsd_int = vocab.XSD_INTEGER
    lit = ntriples.literal

    for syn in synsets:
        name, pos, offset = syn.name(), syn.pos(), syn.offset()
        s = vocab.synset(name)
        counts.synsets += 1
        lines = [
            f"<{s}> <{t}> <{c_syn}> .\n<{s}> <{label}> {lit(name)} .\n<{s}> <{p_pos}> \"{pos}\" .\n"
            f"<{s}> <{p_lex}> \"{syn.lexname()}\" .\n<{s}> <{p_off}> \"{offset}\"^^<{xsd_int}> .\n"
            f"<{s}> <{p_def}> {lit(syn.definition(), language='en')} .\n"
        ]
        n = 6
        for symbol, targets in syn._pointers.items():
            predicate, key = pointer_rows[symbol]
            rel_counts[key] += len(targets)
            n += len(targets)
            lines.extend(f"<{s}> <{predicate}> <{vocab.synset(names[_key(tp, to)])}> .\n" for tp, to in targets)
        for lemma in syn.lemmas():
            lname = lemma.name()
            sense = vocab.sense(name, lname)
            norm = vocab.normalise_word(lname)
            w = vocab.word(norm)
            counts.senses += 1
            lines.append(f"<{sense}> <{t}> <{c_sense}> .\n<{sense}> <{p_synset}> <{s}> .\n<{sense}> <{p_word}> <{w}> .\n")
            n += 3
            order = offsets_by_lemma.get(lname.lower(), {}).get(pos, [])
            if offset in order:
                lines.append(f"<{sense}> <{p_rank}> \"{order.index(offset) + 1}\"^^<{xsd_int}> .\n")
                n += 1
            tag_count = tagged.get((lname.lower(), _key(pos, offset)[0], offset))
            if tag_count:
                lines.append(f"<{sense}> <{p_count}> \"{tag_count}\"^^<{xsd_int}> .\n")
                n += 1
            if norm not in words_seen:
                words_seen.add(norm)
                counts.words += 1
                lines.append(f"<{w}> <{t}> <{c_word}> .\n<{w}> <{label}> {lit(norm)} .\n")
                n += 2
        for (source_lemma, symbol), targets in syn._lemma_pointers.items():
            predicate, key = pointer_rows[symbol]
            source = vocab.sense(name, source_lemma)
            rel_counts[key] += len(targets)
            n += len(targets)
            for t_pos, t_off, t_index in targets:
                target = wn.synset_from_pos_and_offset(t_pos, t_off)
                lines.append(f"<{source}> <{predicate}> <{vocab.sense(target.name(), target.lemmas()[t_index].name())}> .\n")
        counts.triples += n
        yield "".join(lines)
    # NLTK keeps every synset it parsed (half a gigabyte); drop them so a
    # ConceptNet import that follows does not carry them.  It is only a cache.
    del synsets, names
    wn._synset_offset_cache.clear()
