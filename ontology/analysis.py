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
  A plural is the plural of its singular when WordNet has one (``eyes`` ->
  ``eye``, not WordNet's noun "eyes", an opinion), and two adjacent nouns that
  WordNet knows as one noun are that one content word (``hay fever`` ->
  ``hay_fever``, at the head noun's position; :func:`noun_compounds`).
* **Terms to score**: the lemma, plus WordNet's derivational morphology in two
  cases where the paper's table uses the related form: an adjective also
  brings the nouns its senses are derivationally linked to
  (``thirsty`` -> ``thirst``), and an ``-ing`` noun brings the verb it names
  (``drinking`` -> ``drink``).  Only related lemmas that share the word's stem
  (first four letters) count, so a derivation pointer to an unrelated-looking
  word (``hot`` -> ``heat`` would be fine, but WordNet has ``hotness``) is kept
  only when it is visibly the same word family.

Typed speech: contractions without their apostrophe ("I cant", "im") are
expanded, and a word stretched for emphasis ("hungryyyy") is read as the word
meant (``docs/tagger.md``, rule 1).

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
from typing import Any, Callable, Sequence

from htask.core.errors import InvalidInput

MAX_UTTERANCE_CHARS = 1000
"""A spoken remark, not a document: longer input is refused rather than analysed slowly."""

CONTENT_TAG_PREFIXES = {"NN": "n", "VB": "v", "JJ": "a"}
STEM_LETTERS = 4
MAX_DERIVED_TERMS = 2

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
    term_pos: tuple[str, ...] = ()  # each term's part of speech (derived nouns are "n"); empty: all ``pos``

    def pos_of(self, term: str) -> str:
        """The part of speech ``term`` is looked up under (the sentence's, or the derivation's)."""
        if term in self.terms and len(self.term_pos) == len(self.terms):
            return self.term_pos[self.terms.index(term)]
        return self.pos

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

    def word_positions(self) -> list[int | None]:
        """Each content word's token index: the words are a subsequence of the tokens, in order."""
        out: list[int | None] = []
        start = 0
        for word in self.words:
            found = next((i for i in range(start, len(self.tokens)) if self.tokens[i].text == word.text), None)
            out.append(found)
            if found is not None:
                start = found + 1
        return out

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


@lru_cache(maxsize=1)
def _tokenizer() -> tuple[str, Callable[[str], list[str]]]:
    from htask.ontology.tokens import tokenize

    return "treebank (htask.ontology.tokens)", tokenize


@lru_cache(maxsize=1)
def _tagger() -> tuple[str, Callable[[list[str]], list[tuple[str, str]]]]:
    from htask.ontology.pattern_tagger import tag

    return "textblob.PatternTagger", tag


class Morphology:
    """WordNet lemmas and derivational relatives: from the open store's lexicon, else NLTK's reader.

    :func:`htask.ontology.lexicon.wordnet` gives a view over the store a command
    opened (microseconds a word) or, with none open, NLTK's reader (seconds to open).
    """

    def __init__(self, reader: Any | None = None) -> None:
        if reader is None:
            from htask.ontology.lexicon import wordnet

            reader = wordnet()
        self._wn = reader

    def lemma(self, word: str, pos: str) -> str:
        """WordNet's base form of ``word`` in part of speech ``pos`` (n/v/a), or ``word`` itself."""
        forms = self._wn._morphy(word, pos)
        if forms:
            return min(forms, key=lambda f: (f != word, len(f)))
        return word

    def is_participle(self, word: str) -> bool:
        """Whether ``word`` may be a verb's past participle: an inflected verb form that is no present participle
        or third person ("had", "eaten", "gone"; WordNet's morphology does not tell a participle from a past)."""
        return word.isalpha() and not word.endswith(("ing", "s")) and self.lemma(word, "v") != word

    def singular(self, word: str) -> str:
        """The noun a plural ``word`` is the plural of, when WordNet has one; else its noun lemma.

        WordNet lists some plurals as nouns of their own ("eyes": an opinion, "hands": guardianship),
        which :meth:`lemma` prefers; a word the sentence uses as a plural is first the plural of its
        singular ("my eyes are itchy" speaks of eyes)."""
        forms = self._wn._morphy(word, "n")
        base = [f for f in forms if f != word]
        if base:
            return min(base, key=len)
        return forms[0] if forms else word

    def has(self, word: str, pos: str) -> bool:
        """Whether WordNet knows ``word`` (any inflection) in part of speech ``pos``."""
        return bool(self._wn._morphy(word, pos))

    def knows(self, word: str) -> bool:
        """Whether ``word`` is a closed-class word, or a word of three letters or more that WordNet knows in some
        part of speech (its two-letter entries are mostly symbols: "br" is bromine)."""
        return word in FUNCTION_WORDS or word in MODALS or len(word) > 2 and any(self._wn._morphy(word, pos) for pos in "nvar")

    def is_adjective(self, word: str) -> bool:
        """Whether WordNet lists ``word`` itself, uninflected, as an adjective ("exhausted", "jammed")."""
        return any(lem.name().lower() == word for s in self._wn.synsets(word, pos="a") for lem in s.lemmas())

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


# --------------------------------------------------------------------------- grammar (closed classes)
#
# Everything below is English grammar, written by hand because it is linguistics,
# not knowledge of any domain: contractions, the closed word classes, and which
# verbs link a subject to a state.  No list here names a thing or a need.

CONTRACTIONS = {
    "'m": "am", "'re": "are", "'ve": "have", "'ll": "will", "'d": "would", "n't": "not",
    "ca": "can", "wo": "will", "sha": "shall",  # what Treebank rules leave of can't, won't, shan't
}
"""Clitics as the Treebank tokenizer splits them, and their full forms.  ``'s`` is handled apart (is / us / possessive)."""

SPLIT_CONTRACTIONS = {("gim", "me"): ("give", "me"), ("lem", "me"): ("let", "me"), ("gon", "na"): ("going", "to"),
                      ("wan", "na"): ("want", "to"), ("got", "ta"): ("have", "to")}
"""Informal contractions as the Treebank tokenizer splits them (gimme, lemme, gonna, wanna, gotta), and their full forms."""

UNMARKED_CONTRACTIONS = {
    "cant": ("can", "not"), "dont": ("do", "not"), "doesnt": ("does", "not"), "didnt": ("did", "not"),
    "isnt": ("is", "not"), "arent": ("are", "not"), "wasnt": ("was", "not"), "werent": ("were", "not"),
    "havent": ("have", "not"), "hasnt": ("has", "not"), "hadnt": ("had", "not"), "couldnt": ("could", "not"),
    "wouldnt": ("would", "not"), "shouldnt": ("should", "not"), "wont": ("will", "not"), "aint": ("is", "not"),
    "im": ("i", "am"), "ive": ("i", "have"), "youre": ("you", "are"), "theyre": ("they", "are"),
    "thats": ("that", "is"), "whats": ("what", "is"),
}
"""Contractions typed without their apostrophe ("I cant feel my fingers", "im so cold"), and their full forms.
Only spellings that are not also everyday words: *ill*, *id*, *its*, *lets*, *were*, *well* and *shes* are left."""
SHORTHANDS = {
    "u": ("you",), "ur": ("your",), "r": ("are",), "rn": ("right", "now"), "cn": ("can",), "wud": ("would",),
    "shud": ("should",), "luv": ("love",), "smth": ("something",), "sth": ("something",), "thx": ("thanks",),
    "b4": ("before",), "pls": ("please",), "plz": ("please",), "tbh": ("honestly",), "ngl": ("honestly",),
}
"""Closed-class words and everyday verbs as chat shorthand types them ("wud luv a tea rn", "r u ok"), and the
words meant.  *tbh* and *ngl* ("to be honest", "not gonna lie") only hedge, so they become the one adverb
that does; *ngl* denies nothing.  None of these spellings is a word WordNet knows."""
SUBJECT_SHORTHANDS = {"cud": "could"}
"""Shorthands that are also words ("chew the cud"): read as the shorthand only right after a subject pronoun
("i cud eat a horse")."""
MIN_ELONGATION = 3
"""A letter written this many times or more in a row is stretched for emphasis ("hungryyyy", "Pleeeease")."""
_STRETCHED = re.compile(r"([A-Za-z])\1{%d,}" % (MIN_ELONGATION - 1))

S_AS_IS = frozenset({"it", "he", "she", "that", "what", "where", "who", "there", "here", "how", "this", "everything",
                     "nothing", "something", "when", "why"})
"""Words after which a clitic ``'s`` is *is* ("it's", "that's"); after *let* it is *us*; otherwise a possessive."""
S_AS_HAS = frozenset({"been", "got", "had"})
"""Participles before which that *'s* is *has*: "he's been grumpy for an hour" (no "is been"), "she's got a cold",
"He's had nothing all day." (no "is had")."""

AUXILIARY_LEMMAS = frozenset({"be", "have", "do"})
MODALS = frozenset({"can", "could", "may", "might", "must", "shall", "should", "will", "would", "ought"})
LINKING_VERBS = frozenset({"be", "feel", "seem", "get", "look", "become", "appear", "sound", "grow", "stay",
                           "remain", "turn", "go", "keep"})
"""Verbs that link a subject to a state: the word after them ("I feel tired") is the content."""
BE_FORMS = frozenset({"be", "am", "is", "are", "was", "were", "been", "being"})
HAVE_FORMS = frozenset({"have", "has", "had"})
SUBJECT_PRONOUNS = frozenset({"i", "you", "we", "they", "he", "she"})
DEGREE_WORDS = frozenset({"right", "straight"})
DEICTIC_ADVERBS = frozenset({"now", "here", "there", "away", "then", "back"})
"""*right* / *straight* before these modifies the adverb ("right now", "straight away"): no noun, no adjective."""
PLURAL_TAGS = frozenset({"NNS"})
INDEFINITE_PRONOUNS = frozenset({"something", "anything", "nothing", "everything"})
"""Pronouns that an adjective follows instead of preceding ("something warm", "anything hot")."""
OBJECT_PRONOUNS = frozenset({"me", "you", "us", "him", "her", "them"})
DO_SUPPORT = frozenset({"do", "does", "did"})
"""Do-support: the word after *do* (adverbs and *not* between: "I don't like ...") is the clause's verb."""
FUNCTION_WORDS = frozenset("""
i me my mine myself you your yours yourself we us our ours ourselves they them their theirs he him his she her hers
it its itself this that these those there here who whom whose which what where when why how
a an the some any no every each all both either neither much many more most few little lot several
something anything nothing everything someone anyone everyone somebody anybody everybody nobody
and or but nor so yet if because as than then though although while
of to in on at by for from with without about into onto over under up down out off through after before
not please let just also too very really quite rather only even still again ever never always
yes yeah no ok okay oh ah hey well
""".split())
"""Pronouns, determiners, quantifiers, conjunctions, prepositions, particles, intensifiers and interjections:
closed classes that a tagger may mis-tag as nouns, verbs or adjectives ("something/NN", "please/VB")."""


D_ADVERBS = frozenset({"already", "just", "never", "ever", "only", "not", "n't", "all", "both", "also", "barely",
                       "hardly", "nearly", "almost", "really", "since"})
"""Adverbs that may stand between a clitic *'d* and its verb ("I'd already had lunch")."""


def expand_contractions(words: list[str], is_participle: Callable[[str], bool] | None = None) -> list[str]:
    """Clitics to full words, by the word before them (``'s`` after *it* is *is*, after *let* it is *us*), and
    the informal contractions of :data:`SPLIT_CONTRACTIONS` ("gimme" is *give me*).

    ``'d`` is *would*, unless the verb after it (:data:`D_ADVERBS` between) is a participle by
    ``is_participle``: "I'd already had lunch", "we'd eaten" are the past perfect, *had*."""
    out: list[str] = []
    for i, word in enumerate(words):
        lower = word.lower()
        pair = (words[i - 1].lower(), lower) if i > 0 else None
        if pair in SPLIT_CONTRACTIONS and out and out[-1] == words[i - 1]:
            first, second = SPLIT_CONTRACTIONS[pair]
            out[-1] = first.capitalize() if words[i - 1][:1].isupper() else first
            out.append(second)
            continue
        if (lower, words[i + 1].lower() if i + 1 < len(words) else None) in SPLIT_CONTRACTIONS:
            out.append(word)  # the next word completes it
            continue
        if lower in ("'s", "’s") and i > 0:
            before = words[i - 1].lower()
            out.append("us" if before == "let" else _s_verb(words, i) if before in S_AS_IS else word)
        elif lower.replace("’", "'") in CONTRACTIONS and (lower not in ("ca", "wo", "sha") or
                                                                (i + 1 < len(words) and words[i + 1].lower() == "n't")):
            full = CONTRACTIONS[lower.replace("’", "'")]
            if full == "would" and is_participle is not None:
                j = i + 1
                while j < len(words) and words[j].lower() in D_ADVERBS:
                    j += 1
                if j < len(words) and is_participle(words[j].lower()):
                    full = "had"
            out.append(full)
        else:
            out.append(word)
    return out


def _s_verb(words: Sequence[str], i: int) -> str:
    """*is*, or *has* when the participle after the clitic at ``i`` (:data:`D_ADVERBS` between) is one of
    :data:`S_AS_HAS`."""
    j = i + 1
    while j < len(words) and words[j].lower() in D_ADVERBS:
        j += 1
    return "has" if j < len(words) and words[j].lower() in S_AS_HAS else "is"


def expand_unmarked_contractions(words: list[str]) -> list[str]:
    """:data:`UNMARKED_CONTRACTIONS` to their full words, keeping a capital ("Dont" -> "Do not")."""
    out: list[str] = []
    for word in words:
        full = UNMARKED_CONTRACTIONS.get(word.lower())
        if full is None:
            out.append(word)
            continue
        first, second = full
        out += [first.capitalize() if word[:1].isupper() or first == "i" else first, second]
    return out


def expand_shorthands(words: list[str]) -> list[str]:
    """:data:`SHORTHANDS` to the words meant, and :data:`SUBJECT_SHORTHANDS` after a subject pronoun, keeping
    a capital ("U ok?" -> "You ok?")."""
    out: list[str] = []
    for i, word in enumerate(words):
        lower = word.lower()
        full = SHORTHANDS.get(lower)
        if full is None and lower in SUBJECT_SHORTHANDS and i > 0 and words[i - 1].lower() in SUBJECT_PRONOUNS | {"u"}:
            full = (SUBJECT_SHORTHANDS[lower],)
        if full is None:
            out.append(word)
            continue
        out += [full[0].capitalize() if word[:1].isupper() else full[0], *full[1:]]
    return out


def unstretch(words: list[str], knows: Callable[[str], bool]) -> list[str]:
    """Words stretched for emphasis back to the word meant: each run of :data:`MIN_ELONGATION` or more of one
    letter as two letters, else as one, whichever ``knows`` first ("goood" -> good, "sooo" -> so,
    "hungryyyy" -> hungry); a word with no known reading ("brrr") stays as typed."""
    out: list[str] = []
    for word in words:
        runs = [m for m in _STRETCHED.finditer(word)]
        if not runs:
            out.append(word)
            continue
        for keep in (2, 1):
            candidate = _STRETCHED.sub(lambda m: m.group(1) * keep, word)
            if knows(candidate.lower()):
                out.append(candidate)
                break
        else:
            out.append(word)
    return out


def restore_dropped_g(words: list[str], knows: Callable[[str], bool]) -> list[str]:
    """Words typed without their final *g* back to the word meant, when only the restored spelling is one
    ``knows`` ("starvin" -> starving, "freezin'" -> freezing); "cousin" and "Berlin" are words as typed."""
    out: list[str] = []
    for word in words:
        stem = word[:-1] if word.endswith("'") else word
        if len(stem) > 4 and stem.lower().endswith("in") and not knows(stem.lower()) and knows(stem.lower() + "g"):
            out.append(stem + "g")
        else:
            out.append(word)
    return out


SENTENCE_ENDS = frozenset({".", "!", "?"})


def retag_sentence_starts(tokens: list[Token], tag: Callable[[list[str]], list[tuple[str, str]]],
                          knows: Callable[[str], bool]) -> list[Token]:
    """A capitalised first word of a sentence that the tagger took for a proper noun, tagged as it would be in
    lower case, when ``knows`` has it so: a lexicon tagger reads the capital alone ("Cold drinks ...": NNP).
    The tokens keep the words as typed; other tags stay the tagger's."""
    starts = [i for i, t in enumerate(tokens)
              if (i == 0 or tokens[i - 1].text in SENTENCE_ENDS) and t.tag == "NNP" and t.text[:1].isupper()
              and t.text[1:].islower() and knows(t.text.lower())]
    if not starts:
        return tokens
    lowered = [t.text.lower() if i in starts else t.text for i, t in enumerate(tokens)]
    tags = [p for _, p in tag(lowered)]
    return [Token(t.text, tags[i]) if i in starts else t for i, t in enumerate(tokens)]


CLITIC_S = frozenset({"'s", "’s"})
NOT_POSSESSED_TAGS = frozenset({"VBN", "VBD", "VBG", "RB", "RBR", "RBS", "IN", "RP", "DT", "PRP$"})
"""Tags of a word that no possessive governs: after "throat's" a participle, an adverb, a preposition, a
determiner or a possessive pronoun says that the clitic is *is* (or *has*): "my throat's parched", "the
kettle's on", "my mum's making tea", "My mate's a tea taster for a living." (a possessed noun phrase opens
with no determiner of its own)."""


def resolve_clitic_s(tokens: list[Token], tag: Callable[[list[str]], list[tuple[str, str]]]) -> list[Token]:
    """A clitic *'s* after a noun, tagged possessive, read as *is* when the word after it cannot be what is
    possessed: a participle, an adverb, a preposition, a determiner, or an adjective that no noun follows ("my
    throat's parched" / "my mum's old car").  :func:`expand_contractions` decides by the word before only
    (*it's*, *that's*); after a noun only the tags after it tell.  The sentence is tagged again with *is*, so
    that the participle after it is read as a state (:func:`repair_tags`)."""
    def as_is(i: int) -> bool:
        if tokens[i].text.lower() not in CLITIC_S or tokens[i].tag != "POS" or i + 1 >= len(tokens):
            return False
        nxt = tokens[i + 1]
        after = tokens[i + 2] if i + 2 < len(tokens) else None
        return nxt.tag in NOT_POSSESSED_TAGS or nxt.tag.startswith("JJ") and (
            after is None or not after.tag.startswith(("NN", "JJ")))

    found = [i for i in range(len(tokens)) if as_is(i)]
    if not found:
        return tokens
    words = [t.text for t in tokens]
    return [Token(t, p) for t, p in tag([_s_verb(words, i) if i in found else t.text for i, t in enumerate(tokens)])]


def _skip_modifiers(tokens: list[Token], j: int, step: int) -> int:
    """The first index from ``j`` (moving by ``step``) that is not an adverb or *not*."""
    while 0 <= j < len(tokens) and (tokens[j].tag.startswith("RB") or tokens[j].text.lower() in ("not", "so", "very",
                                                                                                   "really", "just", "a", "bit")):
        if tokens[j].text.lower() == "a" and not (j + step < len(tokens) and tokens[j + step].text.lower() == "bit"):
            break
        j += step
    return j


def _is_main_do(tokens: list[Token], j: int) -> bool:
    """Whether the *do* at ``j`` is the clause's own verb: a subject pronoun after an inverted auxiliary or modal
    stands before it ("Do you do sandwiches?", "Can you do me a sandwich?"), so the support came first and
    what follows is its object."""
    return j >= 2 and tokens[j - 1].text.lower() in SUBJECT_PRONOUNS and \
        (tokens[j - 2].text.lower() in DO_SUPPORT or tokens[j - 2].tag == "MD")


def _opens_with_adjectives(tokens: list[Token], i: int) -> bool:
    """Whether adjectives right before ``tokens[i]`` follow a determiner or a possessive ("the polar ...")."""
    j = i - 1
    while j >= 0 and tokens[j].tag.startswith("JJ"):
        j -= 1
    return j < i - 1 and j >= 0 and tokens[j].tag in ("DT", "PRP$")


def repair_tags(tokens: list[Token], morph: Morphology) -> list[Token]:
    """Fix the tags that English clause structure decides, where a lexicon tagger guesses from the word alone.

    * after a subject pronoun, a modal or do-support (adverbs and *not*
      between), a word WordNet knows as a verb is the clause's verb ("I like
      cats", "I need ...", "I could use ...", "I don't like ..."; a *do* after
      an inverted auxiliary and its subject is the main verb, not support:
      "Do you do sandwiches?" keeps its noun); right after a
      subject pronoun, a participle (or an *-ed* form tagged otherwise) is the
      simple past, since no auxiliary came before it ("they used ...", "we
      baked ...");
    * a sentence-initial word (after *please*), or a clause's first after a
      comma (adverbs between: "Honey's all jarred, now feed me."), followed
      by a determiner, a pronoun or - unless tagged as a noun, which a
      participle may follow as its subject ("stomach growling") - a gerund is
      an imperative verb when WordNet knows it as one ("Water the plants",
      "Brew me a cup", "Fancy making me a brew?");
    * after an object pronoun and *to*, a word WordNet knows as a verb (or
      after *to*, one it knows only as a verb), followed by a determiner, a
      pronoun or the end of the clause, is an infinitive ("I want you to wash
      the car"; "I went to school the other day" keeps its noun);
    * a past participle after a linking verb (*be*, *feel*, *seem*, *get* ...)
      is the adjective WordNet has, when it has it ("I am exhausted", "it is
      jammed"): the person names a state, not an action (a present participle
      after *be* stays the progressive verb: "we are moving"), unless it is a
      linking verb's own participle with an adjective after it ("is gone
      dry");
    * a past participle that opens a sentence, or a clause after a comma
      (adverbs between), with no object after it (the end, punctuation, a
      preposition, *to*, an adverb or a conjunction), is the adjective
      WordNet has, when it has it ("Parched.", "Soaked to the skin", "Not
      peckish at all, just parched."): the subject and *be* are left out
      ("Spent all day ..." keeps its verb, and an object);
    * a participle or noun right after *something*, *anything* ... is the
      adjective WordNet has, when it has it ("something warming");
    * after a form of *have* (adverbs between), an inflected verb form that
      the tagger took for an adjective or a noun, with no noun or adjective
      after it, is the perfect's participle ("I have just drunk a litre");
    * an *-ing* word after a form of *be* that the tagger took for a noun is
      the progressive verb, when WordNet knows the verb and no compound noun
      joins it to the next word ("I am craving tea", "they are painting the
      house"; "it is baking soda" keeps its noun);
    * (before these, :func:`retag_sentence_starts`: a capitalised sentence
      start that the tagger called a proper noun is tagged as in lower case);
    * a word tagged as a noun that WordNet knows as an adjective and not as
      a noun is that adjective ("my voice is all croaky", "a bit nippy"):
      a lexicon tagger calls the words it has never seen nouns;
    * a word after *and* / *or* that follows a base verb is a verb of the same
      form when WordNet knows it as one ("not to eat or drink anything");
    * *right* or *straight* before *now*, *here*, *away* ... is a degree
      adverb ("right here": a tagger says the noun);
    * a word right after a determiner or possessive that is tagged as a verb,
      or as an adjective with no noun after it, is the noun phrase's head
      noun when WordNet knows it as a noun ("a break", "the remote"); so is a
      word tagged as a base verb after a determiner and adjectives ("a proper
      bite"), or as a present verb there with a verb or a preposition after it
      ("the polar bears were starving", "the polar bears on that documentary").
    """
    out = _degree_all(list(tokens), morph)
    for i, token in enumerate(out):
        lower = token.text.lower()
        if lower in DEGREE_WORDS and i + 1 < len(out) and out[i + 1].text.lower() in DEICTIC_ADVERBS:
            out[i] = Token(token.text, "RB")  # "right here", "right now": a degree adverb, not a noun
            continue
        if lower in FUNCTION_WORDS or not _HAS_LETTER.search(lower):
            continue
        if i > 1 and out[i - 1].text.lower() in ("and", "or") and out[i - 2].tag in ("VB", "VBP") and \
                token.tag.startswith("NN") and morph.has(lower, "v"):
            out[i] = Token(token.text, out[i - 2].tag)  # "not to eat or drink anything": verbs coordinated
            continue
        j = _skip_modifiers(out, i - 1, -1)
        before = out[j].text.lower() if j >= 0 else None
        if before in SUBJECT_PRONOUNS and morph.has(lower, "v") and (
                token.tag == "VBN" or (not token.tag.startswith(("VB", "MD")) and lower.endswith("ed")
                                       and morph.lemma(lower, "v") != lower)):
            out[i] = Token(token.text, "VBD")  # "they used ...", "we baked ...": no auxiliary, so the simple past
            continue
        supported = before in SUBJECT_PRONOUNS or before in MODALS or (j >= 0 and out[j].tag == "MD") \
            or before in DO_SUPPORT and not _is_main_do(out, j)
        if supported and not token.tag.startswith(("VB", "MD")) and morph.has(lower, "v"):
            out[i] = Token(token.text, "VBP" if before not in MODALS else "VB")
            continue
        sentence_start = j < 0 or out[j].tag in (".", ":") or before == "please"
        nxt = out[i + 1] if i + 1 < len(out) else None
        if (sentence_start or out[j].tag == ",") and nxt is not None and not token.tag.startswith(("VB", "MD")) and \
                (nxt.tag in ("DT", "PRP", "PRP$") or nxt.text.lower() in ("me", "us", "some", "the", "my", "a")
                 or nxt.tag == "VBG" and not token.tag.startswith("NN")) and morph.has(lower, "v"):
            out[i] = Token(token.text, "VB")
            continue
        if (sentence_start or out[j].tag == ",") and token.tag == "VBN" and morph.is_adjective(lower) and \
                (nxt is None or nxt.tag in STATE_FOLLOWERS):
            out[i] = Token(token.text, "JJ")  # "Parched.", "..., just parched.": "I am" left out, a state
            continue
        if i > 1 and out[i - 1].tag == "TO" and not token.tag.startswith(("VB", "MD")) and morph.has(lower, "v") and \
                (nxt is None or nxt.tag in ("DT", "PRP", "PRP$", ".", ",")) and \
                (out[i - 2].text.lower() in OBJECT_PRONOUNS or not morph.has(lower, "n")):
            out[i] = Token(token.text, "VB")  # "to wash the car": an infinitive, where a lexicon tagger says NN
            continue
        if token.tag in ("VBN", "VBD") and before is not None and \
                morph.lemma(before, "v") in LINKING_VERBS and morph.is_adjective(lower) and \
                not (morph.lemma(lower, "v") in LINKING_VERBS and _is_linking(out, i, morph)):
            # A linking verb's own participle with an adjective after it links in turn: "my mouth is gone
            # completely dry" is dry, not *gone* (dead); "I am exhausted" is the state exhausted.
            out[i] = Token(token.text, "JJ")
            continue
        if i > 0 and out[i - 1].text.lower() in INDEFINITE_PRONOUNS and token.tag in ("VBG", "VBN", "NN") and \
                morph.is_adjective(lower):
            out[i] = Token(token.text, "JJ")  # "something warming": an adjective after the pronoun it qualifies
            continue
        if before in HAVE_FORMS and not token.tag.startswith(("VB", "MD")) and morph.lemma(lower, "v") != lower and \
                (nxt is None or not nxt.tag.startswith(("NN", "JJ"))):
            out[i] = Token(token.text, "VBN")  # "I have just drunk a litre": the perfect's participle, not "drunk"
            continue
        if token.tag.startswith("NN") and lower.endswith("ing") and before in BE_FORMS and \
                morph.lemma(lower, "v") != lower and not (nxt is not None and morph.has(f"{lower}_{nxt.text.lower()}", "n")):
            out[i] = Token(token.text, "VBG")  # "I am craving tea": the progressive, where a lexicon tagger says NN
            continue
        if token.tag in ("NN", "NNS") and not morph.has(lower, "n") and morph.has(lower, "a"):
            out[i] = Token(token.text, "JJ")  # "all croaky": known only as an adjective
            continue
        if i > 0 and out[i - 1].tag in ("DT", "PRP$") and token.tag.startswith("VB") and morph.has(lower, "n"):
            out[i] = Token(token.text, "NN")  # "a break", "the call": a determiner opens a noun phrase
            continue
        if token.tag in ("VB", "VBP") and _opens_with_adjectives(out, i) and morph.has(lower, "n"):
            out[i] = Token(token.text, "NN")  # "a proper bite", "a nice brew": the phrase's head, not a verb
            continue
        if token.tag in ("VBZ", "VBP") and _opens_with_adjectives(out, i) and nxt is not None and \
                nxt.tag.startswith(("VB", "MD", "IN")) and morph.has(lower, "n"):
            out[i] = Token(token.text, "NNS" if lower.endswith("s") else "NN")  # "the polar bears were": the head
            continue
        if i > 0 and out[i - 1].tag in ("DT", "PRP$") and token.tag.startswith("JJ") and morph.has(lower, "n") and \
                (nxt is None or not nxt.tag.startswith(("NN", "JJ"))):
            out[i] = Token(token.text, "NN")  # "the dark", "the remote": the phrase needs its head noun
    return out


def _degree_all(out: list[Token], morph: Morphology) -> list[Token]:
    """*all* before a word WordNet knows as an adjective, with no noun after that word, is a degree adverb and
    the word its adjective ("My mouth's gone all dry", "my lips are all cracked"): a tagger reads a determiner,
    and then the adjective as the noun it would head.  Done before the other repairs, which read the adverb."""
    for i in range(len(out) - 1):
        nxt = out[i + 1]
        if out[i].text.lower() == "all" and out[i].tag == "DT" and nxt.tag in ALL_DEGREE_TAGS and \
                morph.is_adjective(nxt.text.lower()) and not (i + 2 < len(out) and out[i + 2].tag.startswith("NN")):
            out[i] = Token(out[i].text, "RB")
            out[i + 1] = Token(nxt.text, "JJ")
    return out


ALL_DEGREE_TAGS = frozenset({"JJ", "NN", "NNS", "VBD", "VBN", "RB"})
"""What a tagger may call the adjective after a degree *all* ("all dry", "all cracked", "all tickly"): an
adjective, a noun, a participle or an adverb - never a preposition ("all over") or a gerund ("all going")."""

STATE_FOLLOWERS = frozenset({".", ",", ":", "!", "?", "IN", "TO", "RB", "CC"})
"""The tags after a sentence-initial participle that leave it no object: the end of the clause, a preposition,
*to*, an adverb or a conjunction."""

MIN_CLOSED_PART = 3
"""Each part of a closed compound typed as two words is at least this long ("tea pot": teapot; "a b" is no "ab")."""


def noun_compounds(tokens: list[Token], morph: Morphology) -> dict[int, str]:
    """Head token index -> WordNet's lemma, for each noun + noun pair that WordNet knows as one noun.

    "hay fever" is an allergy, not hay and a fever; "blood sugar" is glucose,
    not the sugar on the table; "tea bags" are bags.  Read apart, each word
    walks to what it names alone (hay is fodder, so a sandwich).  Only two
    adjacent nouns are joined, as WordNet spells the compound (``hay_fever``)
    or closed up when each part has :data:`MIN_CLOSED_PART` letters or more
    ("tea pot" is *teapot*); an adjective before a noun is as often a
    description as part of a name ("hot water" is WordNet's "distressing
    situation" only), and a phrase with a preposition ("cup of tea") is left
    to its words.  The compound is one content word at its head's position.
    """
    out: dict[int, str] = {}
    for i in range(1, len(tokens)):
        first, head = tokens[i - 1], tokens[i]
        if i - 1 in out or not (first.tag in ("NN", "NNS") and head.tag in ("NN", "NNS")):
            continue
        a, b = first.text.lower(), head.text.lower()
        if not (a.isalpha() and b.isalpha()) or a in FUNCTION_WORDS or b in FUNCTION_WORDS:
            continue
        for joined in (f"{a}_{b}", f"{a}{b}" if min(len(a), len(b)) >= MIN_CLOSED_PART else ""):
            if joined and morph.has(joined, "n"):
                out[i] = morph.lemma(joined, "n")  # WordNet's compound, spaced or closed ("tea time": teatime)
                break
    return out


def _is_linking(tokens: list[Token], i: int, morph: Morphology) -> bool:
    """A linking verb whose complement (adverbs between) is an adjective: it carries no content of its own."""
    j = _skip_modifiers(tokens, i + 1, 1)
    return j < len(tokens) and tokens[j].tag.startswith("JJ")


def analyze(utterance: str, morphology: Morphology | None = None, *, grammar: bool = True) -> Analysis:
    """Tokens, tags, content words and lemmas of ``utterance`` (see the module rules).

    ``grammar=False`` skips the closed-class and clause rules (contractions,
    function words, tag repairs, linking verbs): the front end as it was
    before issue 11, kept so ``bench.tagger_eval`` can measure what they add.
    """
    text = clean_utterance(utterance)
    tokenizer_name, tokenize = _tokenizer()
    tagger_name, tag = _tagger()
    morph = morphology or _default_morphology()
    words_in = tokenize(text)
    if grammar:
        words_in = expand_contractions(expand_unmarked_contractions(expand_shorthands(
            restore_dropped_g(unstretch(words_in, morph.knows), morph.knows))), morph.is_participle)
    tokens_list = [Token(t, p) for t, p in tag(words_in)]
    if grammar:
        tokens_list = repair_tags(retag_sentence_starts(resolve_clitic_s(tokens_list, tag), tag, morph.knows), morph)
    tokens = tuple(tokens_list)
    compounds = noun_compounds(tokens_list, morph) if grammar else {}
    words: list[ContentWord] = []
    for i, token in enumerate(tokens):
        pos = _content_pos(token.tag)
        if pos is None or not _HAS_LETTER.search(token.text) or i + 1 in compounds:
            continue
        if i in compounds:
            words.append(ContentWord(token.text, compounds[i], "n", token.tag, (compounds[i],), ("n",)))
            continue
        lower = token.text.lower()
        if grammar and (lower in FUNCTION_WORDS or lower in MODALS or lower in CONTRACTIONS):
            continue
        if grammar and lower == "bit" and i > 0 and tokens[i - 1].text.lower() == "a" and \
                i + 1 < len(tokens) and tokens[i + 1].tag.startswith("JJ"):
            continue  # "a bit cold": a degree modifier, not a piece
        if grammar and pos == "a" and morph.is_adjective(lower):
            lemma = lower
        elif grammar and token.tag in PLURAL_TAGS:
            lemma = morph.singular(lower)
        else:
            lemma = morph.lemma(lower, pos)
        if pos == "v" and lemma in AUXILIARY_LEMMAS:
            continue
        if grammar and pos == "v" and lemma in LINKING_VERBS and _is_linking(tokens_list, i, morph):
            continue
        terms = [lemma]
        term_pos = [pos]
        if pos == "a":
            derived = morph.derived(lemma, "a", "n")
            terms += derived
            term_pos += ["n"] * len(derived)
        elif pos == "n" and lemma.endswith("ing"):
            derived = morph.derived(lemma, "n", "v")
            terms += derived
            term_pos += ["v"] * len(derived)
        seen: dict[str, str] = {}
        for t, p in zip(terms, term_pos):
            seen.setdefault(t, p)
        words.append(ContentWord(token.text, lemma, pos, token.tag, tuple(seen), tuple(seen.values())))
    notes = () if words else ("no nouns, verbs or adjectives found",)
    return Analysis(utterance, text, tokens, tuple(words), tokenizer_name, tagger_name, notes)


def _default_morphology() -> Morphology:
    return Morphology()  # per call: the store a command opens may come after the first analysis
