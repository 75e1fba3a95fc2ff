"""Lingual perception: an utterance becomes tokens, tags, content words and lemmas.

The paper's first stage.  Everything here is NLTK (plus textblob's offline
tagger lexicon), and nothing here knows any answer: which words matter is
decided by part of speech alone, and lemmas come from WordNet's own morphology.

Rules (documented in ``docs/semantic-memory.md`` by reference to this module):

* **Tokens**: NLTK's ``word_tokenize`` when its ``punkt_tab`` data is installed,
  otherwise NLTK's ``TreebankWordTokenizer`` (the same word rules, no data) over
  sentences split at ``.``, ``!`` and ``?``.
* **Tags** (Penn Treebank): NLTK's averaged-perceptron tagger when its model is
  installed, otherwise textblob's ``PatternTagger`` lexicon, which ships with
  textblob and needs no download.
* **Content words**: nouns (``NN*``), verbs (``VB*``) and adjectives (``JJ*``).
  Auxiliaries are dropped: a verb whose lemma is *be*, *have* or *do* carries
  tense and agreement, not meaning (modals are tagged ``MD`` and never count).
  Tokens without a letter are dropped too.
* **Lemmas**: WordNet's ``morphy`` for the word's part of speech (``drinking``
  as a verb -> ``drink``); a word morphy does not know keeps its lower-cased form.
* **Terms to score**: the lemma, plus WordNet's derivational morphology in two
  cases where the paper's table uses the related form: an adjective also
  brings the nouns its senses are derivationally linked to
  (``thirsty`` -> ``thirst``), and an ``-ing`` noun brings the verb it names
  (``drinking`` -> ``drink``).  Only related lemmas that share the word's stem
  (first four letters) count, so a derivation pointer to an unrelated-looking
  word (``hot`` -> ``heat`` would be fine, but WordNet has ``hotness``) is kept
  only when it is visibly the same word family.

Input hygiene: control characters become spaces, surrounding space is
stripped, an empty utterance and one over :data:`MAX_UTTERANCE_CHARS` are
refused with :class:`~htask.core.errors.InvalidInput` (a one-line message).
Text in another language or script is analysed like any other; its words are
simply unknown to an English semantic memory later on.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any, Callable

from htask.core.errors import InvalidInput

MAX_UTTERANCE_CHARS = 1000
"""A spoken remark, not a document: longer input is refused rather than analysed slowly."""

AUXILIARY_LEMMAS = frozenset({"be", "have", "do"})
CONTENT_TAG_PREFIXES = {"NN": "n", "VB": "v", "JJ": "a"}
STEM_LETTERS = 4
MAX_DERIVED_TERMS = 2

_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")
_HAS_LETTER = re.compile(r"[^\W\d_]")


@dataclass(frozen=True)
class Token:
    """One token of the utterance with its Penn tag."""

    text: str
    tag: str


@dataclass(frozen=True)
class ContentWord:
    """A noun, verb or adjective of the utterance, ready to be scored.

    ``terms`` are what the scorer looks up: the lemma first, then related
    forms from WordNet's derivational morphology (see the module rules).
    """

    text: str
    lemma: str
    pos: str  # "n" | "v" | "a" (WordNet's letters)
    tag: str
    terms: tuple[str, ...]

    def to_json(self) -> dict[str, Any]:
        return {"text": self.text, "lemma": self.lemma, "pos": self.pos, "tag": self.tag, "terms": list(self.terms)}


@dataclass(frozen=True)
class Analysis:
    """The whole first stage: cleaned text, tokens, and the content words."""

    utterance: str
    text: str
    tokens: tuple[Token, ...]
    words: tuple[ContentWord, ...]
    tokenizer: str
    tagger: str
    notes: tuple[str, ...] = field(default=())

    def to_json(self) -> dict[str, Any]:
        return {
            "utterance": self.utterance,
            "tokens": [{"text": t.text, "tag": t.tag} for t in self.tokens],
            "words": [w.to_json() for w in self.words],
            "tokenizer": self.tokenizer,
            "tagger": self.tagger,
            "notes": list(self.notes),
        }


def clean_utterance(utterance: str) -> str:
    """Control and format characters to spaces, whitespace runs collapsed, ends stripped.

    Raises :class:`InvalidInput` for an empty or over-long utterance, so every
    caller gets the same one-line answer.
    """
    if not isinstance(utterance, str):
        raise InvalidInput(f"an utterance must be text, got {type(utterance).__name__}")
    chars = [" " if unicodedata.category(c) in ("Cc", "Cf", "Cs", "Zl", "Zp") else c for c in utterance]
    text = " ".join("".join(chars).split())
    if not text:
        raise InvalidInput("the utterance is empty: say something, e.g. \"I am thirsty\"")
    if len(text) > MAX_UTTERANCE_CHARS:
        raise InvalidInput(
            f"the utterance is {len(text)} characters long; the limit is {MAX_UTTERANCE_CHARS} (one remark, not a document)"
        )
    return text


def _nltk_has(resource: str) -> bool:
    import nltk

    try:
        nltk.data.find(resource)
    except (LookupError, OSError, ValueError):
        return False
    return True


@lru_cache(maxsize=1)
def _tokenizer() -> tuple[str, Callable[[str], list[str]]]:
    if _nltk_has("tokenizers/punkt_tab/english/"):
        from nltk.tokenize import word_tokenize

        return "nltk.word_tokenize", word_tokenize
    from nltk.tokenize import TreebankWordTokenizer

    treebank = TreebankWordTokenizer()

    def tokenize(text: str) -> list[str]:
        return [tok for sentence in _SENTENCE_END.split(text) for tok in treebank.tokenize(sentence)]

    return "nltk.TreebankWordTokenizer", tokenize


@lru_cache(maxsize=1)
def _tagger() -> tuple[str, Callable[[list[str]], list[tuple[str, str]]]]:
    if _nltk_has("taggers/averaged_perceptron_tagger_eng/"):
        from nltk.tag import PerceptronTagger

        perceptron = PerceptronTagger()
        return "nltk.PerceptronTagger", perceptron.tag
    from textblob.en import parser

    def tag(tokens: list[str]) -> list[tuple[str, str]]:
        return [(str(t), str(p)) for t, p in parser.find_tags(tokens)] if tokens else []

    return "textblob.PatternTagger", tag


class Morphology:
    """WordNet lemmas and derivational relatives, read through the store helper's WordNet reader."""

    def __init__(self, reader: Any | None = None) -> None:
        if reader is None:
            from htask.ontology.wordnet_source import open_wordnet

            reader = open_wordnet()
        self._wn = reader

    def lemma(self, word: str, pos: str) -> str:
        """WordNet's base form of ``word`` in part of speech ``pos`` (n/v/a), or ``word`` itself."""
        forms = self._wn._morphy(word, pos)
        if forms:
            return min(forms, key=lambda f: (f != word, len(f)))
        return word

    def derived(self, lemma: str, pos: str, target_pos: str) -> list[str]:
        """Lemmas of part of speech ``target_pos`` that WordNet derives from ``lemma`` (any sense).

        All senses count, because the most frequent sense is not always the one
        with the derivation (``thirsty`` "needing moisture" comes first); the
        shortest related lemmas are kept, being the closest to the stem.
        """
        synsets = list(self._wn.synsets(lemma, pos=pos))
        related: list[str] = []
        stem = lemma[:STEM_LETTERS]
        for synset in synsets:
            for lem in synset.lemmas():
                if lem.name().lower() != lemma:
                    continue
                for other in lem.derivationally_related_forms():
                    name = other.name().lower()
                    other_pos = "a" if other.synset().pos() == "s" else other.synset().pos()
                    if other_pos == target_pos and name.startswith(stem) and name != lemma and name not in related:
                        related.append(name)
        return sorted(related, key=len)[:MAX_DERIVED_TERMS]


def _content_pos(tag: str) -> str | None:
    return CONTENT_TAG_PREFIXES.get(tag[:2])


def analyze(utterance: str, morphology: Morphology | None = None) -> Analysis:
    """Tokens, tags, content words and lemmas of ``utterance`` (see the module rules)."""
    text = clean_utterance(utterance)
    tokenizer_name, tokenize = _tokenizer()
    tagger_name, tag = _tagger()
    tokens = tuple(Token(t, p) for t, p in tag(tokenize(text)))
    morph = morphology or _default_morphology()
    words: list[ContentWord] = []
    for token in tokens:
        pos = _content_pos(token.tag)
        if pos is None or not _HAS_LETTER.search(token.text):
            continue
        lower = token.text.lower()
        lemma = morph.lemma(lower, pos)
        if pos == "v" and lemma in AUXILIARY_LEMMAS:
            continue
        terms = [lemma]
        if pos == "a":
            terms += morph.derived(lemma, "a", "n")
        elif pos == "n" and lemma.endswith("ing"):
            terms += morph.derived(lemma, "n", "v")
        words.append(ContentWord(token.text, lemma, pos, token.tag, tuple(dict.fromkeys(terms))))
    notes = () if words else ("no nouns, verbs or adjectives found",)
    return Analysis(utterance, text, tokens, tuple(words), tokenizer_name, tagger_name, notes)


@lru_cache(maxsize=1)
def _default_morphology() -> Morphology:
    return Morphology()
