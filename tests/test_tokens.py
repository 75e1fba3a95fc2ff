"""The Treebank tokenizer written here splits as NLTK's TreebankWordTokenizer does (without importing NLTK)."""

from __future__ import annotations

import re
import subprocess
import sys

import pytest

from htask.ontology.tokens import tokenize

REMARKS = [
    "I'm exhausted.", "Can't you make me some tea, please?", "It's cold outside!", "I'd like a cup... maybe two",
    "Don't forget the stapler (it's jammed).", 'We\'re "hungry" now', "U.S. coffee costs $5.50 at 3:30pm.",
    "gonna need coffee", "the dogs' bowls", "He said--no.", "Cannot wait!", "You'll've seen it; I won't.",
    "What's for lunch? I haven't eaten since 7:00.", "Thanks!! That's 5,000 times better", "hmm... ok",
]


def _nltk(text: str) -> list[str]:
    from nltk.tokenize import TreebankWordTokenizer

    treebank = TreebankWordTokenizer()
    return [t for sentence in re.split(r"(?<=[.!?])\s+", text) for t in treebank.tokenize(sentence)]


@pytest.mark.parametrize("remark", REMARKS)
def test_remarks_split_as_the_treebank_does(remark: str) -> None:
    assert tokenize(remark) == _nltk(remark)


@pytest.mark.slow
def test_wordnet_example_sentences_split_as_the_treebank_does() -> None:
    """All 48,339 example sentences of WordNet 3.0 but one: d'ye inside a hyphenated word (how-d'ye-do)."""
    from htask.ontology.wordnet_source import open_wordnet

    sentences = [e for s in open_wordnet().all_synsets() for e in s.examples()]
    differ = [s for s in sentences if tokenize(s) != _nltk(s)]
    assert len(sentences) > 48_000
    assert differ == ["that's a fine how-d'ye-do"]


def test_tokenizing_imports_no_nltk() -> None:
    code = "import sys; from htask.ontology.tokens import tokenize; tokenize(\"I'm here.\"); print('nltk' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip() == "False"


def test_the_pattern_tagger_loads_without_nltk_and_tags_as_textblob_does() -> None:
    code = ("import sys; from htask.ontology.pattern_tagger import tag; "
            "print(tag(['I', \"'m\", 'hungry', '.']), 'nltk' in sys.modules, 'textblob' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    assert out == "[('I', 'PRP'), (\"'m\", 'VBP'), ('hungry', 'JJ'), ('.', '.')] False False"
    from textblob.en import parser  # the ordinary import path, for comparison

    from htask.ontology.pattern_tagger import tag

    tokens = tokenize("The stapler is jammed and I need some water.")
    assert tag(tokens) == [(str(t), str(p)) for t, p in parser.find_tags(tokens)]
