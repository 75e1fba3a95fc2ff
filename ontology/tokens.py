"""Words of a remark, split the Penn Treebank way, without loading NLTK.

The tagger (the Pattern tagger) was trained on Penn Treebank tokens, so a
remark is split as the Treebank splits text: punctuation apart from words
(but not inside numbers such as 5,000 or 3:30), clitics apart from their host
("I'm" -> "I" "'m", "can't" -> "ca" "n't"), a few fused forms apart ("gonna"
-> "gon" "na", "cannot" -> "can" "not"), double quotes as opening ``\\`\\``` and
closing ``''``, and a period apart only at the end of a sentence, so that
"U.S." keeps its own.  These are the conventions of the Treebank's tokenizer;
this module is written for remarks of a sentence or two and checked against
NLTK's ``TreebankWordTokenizer`` on thousands of sentences
(``tests/test_tokens.py``).  Importing NLTK costs half a second to three
seconds per process, more than all the rest of a remark's analysis.
"""

from __future__ import annotations

import re

CLITICS = ("n't", "'ll", "'re", "'ve", "'s", "'m", "'d")
"""Endings the Treebank writes as tokens of their own, longest first where they overlap."""

FUSED = {"cannot": ("can", "not"), "gonna": ("gon", "na"), "gotta": ("got", "ta"), "wanna": ("wan", "na"),
         "gimme": ("gim", "me"), "lemme": ("lem", "me"), "d'ye": ("d", "'ye"), "'tis": ("'t", "is"),
         "'twas": ("'t", "was"), "more'n": ("more", "'n")}
"""Fused forms the Treebank splits, lower case (the split keeps the original letters)."""

_OPENING = "([{<"
_CLOSING = ")]}>"
_ALWAYS_APART = ";@#$%&?!"
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+")


def tokenize(text: str) -> list[str]:
    """Treebank tokens of ``text``; sentences are split at ``. ! ?`` followed by space first."""
    out: list[str] = []
    for sentence in _SENTENCE_END.split(text):
        out.extend(_sentence_tokens(sentence))
    return out


def _sentence_tokens(sentence: str) -> list[str]:
    chunks = sentence.split()
    tokens: list[str] = []
    for index, chunk in enumerate(chunks):
        tokens.extend(_chunk_tokens(chunk, last=index == len(chunks) - 1, first=index == 0))
    return tokens


def _chunk_tokens(chunk: str, *, last: bool, first: bool) -> list[str]:
    """One whitespace-separated piece: leading marks, the word (clitics split), trailing marks."""
    head: list[str] = []
    tail: list[str] = []
    word = chunk
    while word:  # leading marks
        if word[0] == '"':
            head.append("``")
            word = word[1:]
        elif word.startswith("``"):
            head.append("``")
            word = word[2:]
        elif word[0] in _OPENING or word[0] in _ALWAYS_APART:
            head.append(word[0])
            word = word[1:]
        elif word.startswith("--"):
            head.append("--")
            word = word[2:]
        elif word.startswith("..."):
            head.append("...")
            word = word[3:]
        else:
            break
    period_allowed = last
    while word:  # trailing marks, innermost last
        if word.endswith('"'):
            tail.insert(0, "''")
            word = word[:-1]
        elif word.endswith("''") and len(word) > 2:
            tail.insert(0, "''")
            word = word[:-2]
        elif word.endswith("'") and len(word) > 1:
            tail.insert(0, "'")  # a closing single quote, or the apostrophe of a plural possessive (dogs')
            word = word[:-1]
        elif word[-1] in _CLOSING or word[-1] in _ALWAYS_APART or word[-1] in ",:":
            tail.insert(0, word[-1])
            word = word[:-1]
        elif word.endswith("--"):
            tail.insert(0, "--")
            word = word[:-2]
        elif word.endswith("..."):
            tail.insert(0, "...")
            word = word[:-3]
        elif period_allowed and word.endswith(".") and not word.endswith(".."):
            tail.insert(0, ".")
            word = word[:-1]
            period_allowed = False
        else:
            break
    return head + _inner(word) + tail


def _inner(word: str) -> list[str]:
    """A word without its outer marks: inner marks split where the Treebank splits them, then clitics."""
    if not word:
        return []
    parts: list[str] = []
    for piece in _split_inner_marks(word):
        parts.extend(_clitics(piece))
    return parts


_INNER = re.compile(r"(--|\.\.\.|[;@#$%&?!()\[\]{}<>\"]|[,:](?!\d))")


def _split_inner_marks(word: str) -> list[str]:
    out = []
    for piece in _INNER.split(word):
        if not piece:
            continue
        out.append({'"': "''"}.get(piece, piece))
    return out


def _clitics(word: str) -> list[str]:
    lower = word.lower()
    if lower in FUSED:
        first, second = FUSED[lower]
        return [word[: len(first)], word[len(first):]] if len(first) + len(second) == len(word) else [word]
    for clitic in CLITICS:
        if lower.endswith(clitic) and len(word) > len(clitic) and word[-len(clitic) - 1] != "'":
            return [word[: -len(clitic)], word[-len(clitic):]]
    return [word]
