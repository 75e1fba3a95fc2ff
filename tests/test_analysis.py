"""Utterance analysis: tokens, tags, content words, lemmas, derivations, and bad input."""

from __future__ import annotations

import pytest

from htask.core.errors import InvalidInput
from htask.ontology.analysis import MAX_UTTERANCE_CHARS, analyze, clean_utterance


def lemmas(text: str) -> list[str]:
    return [w.lemma for w in analyze(text).words]


def test_auxiliaries_are_not_content_words() -> None:
    result = analyze("I am thirsty")
    assert [t.text for t in result.tokens] == ["I", "am", "thirsty"]
    assert lemmas("I am thirsty") == ["thirsty"]
    assert "be" not in lemmas("It is cold outside")


def test_adjective_brings_its_derived_noun() -> None:
    word = analyze("I am thirsty").words[0]
    assert word.pos == "a"
    assert word.terms[0] == "thirsty"
    assert "thirst" in word.terms
    hungry = analyze("I am hungry").words[0]
    assert "hunger" in hungry.terms


def test_gerund_brings_its_verb() -> None:
    word = next(w for w in analyze("I like drinking").words if w.text == "drinking")
    assert "drink" in word.terms


def test_nouns_and_verbs_are_lemmatised() -> None:
    assert "sandwich" in lemmas("I want to make two sandwiches")
    assert "make" in lemmas("She was making tea")


def test_json_shape() -> None:
    doc = analyze("I need some food").to_json()
    assert set(doc) >= {"utterance", "tokens", "words", "tokenizer", "tagger"}
    assert {"text", "lemma", "pos"} <= set(doc["words"][0])


@pytest.mark.parametrize("text", ["", "   ", "\x00\x07\n\t", "\u200b"])
def test_empty_utterance_is_one_clear_error(text: str) -> None:
    with pytest.raises(InvalidInput, match="empty"):
        clean_utterance(text)


def test_long_utterance_is_refused_with_its_length() -> None:
    with pytest.raises(InvalidInput, match=str(MAX_UTTERANCE_CHARS)):
        analyze("tea " * 2500)


def test_control_characters_become_spaces() -> None:
    assert clean_utterance("I am\x00thirsty\x1b") == "I am thirsty"
    assert "thirsty" in lemmas("I am\x07thirsty")


@pytest.mark.parametrize("text", ["Ich habe Durst", "我渴了", "J'ai très soif !", "١٢٣ ٤٥٦"])
def test_other_languages_are_analysed_without_crashing(text: str) -> None:
    result = analyze(text)
    assert result.tokens  # tokenised, tagged; their words are unknown to the store later
