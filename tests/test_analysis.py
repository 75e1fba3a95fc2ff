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


# --------------------------------------------------------------------------- issue 11: grammar rules


def pos_of(text: str) -> dict[str, str]:
    return {w.text.lower(): w.pos for w in analyze(text).words}


def test_contractions_are_expanded_and_dropped_as_auxiliaries() -> None:
    result = analyze("I'm tired and we're late")
    assert "am" in [t.text for t in result.tokens] and "are" in [t.text for t in result.tokens]
    assert all(not w.text.startswith("'") for w in result.words)
    assert [t.text for t in analyze("It's late").tokens][:2] == ["It", "is"]
    assert [t.text for t in analyze("Let's go").tokens][:2] == ["Let", "us"]
    assert "not" in [t.text for t in analyze("I can't sleep").tokens]


def test_function_words_are_never_content_words() -> None:
    lemmas_found = lemmas("Please give me something for my sister")
    assert "please" not in lemmas_found and "something" not in lemmas_found
    assert "sister" in lemmas_found


def test_the_verb_after_a_subject_pronoun_or_modal_is_a_verb() -> None:
    assert pos_of("They love old films")["love"] == "v"
    assert pos_of("We could use a hand")["use"] == "v"


def test_sentence_initial_imperative_is_a_verb() -> None:
    assert pos_of("Wash the dishes")["wash"] == "v"


def test_past_participle_after_a_linking_verb_is_the_wordnet_adjective() -> None:
    word = next(w for w in analyze("The children seem bored").words if w.text == "bored")
    assert (word.pos, word.lemma) == ("a", "bored")
    assert "seem" not in lemmas("The children seem bored")  # a linking verb carries no content
    assert pos_of("We are moving to Spain")["moving"] == "v"  # progressive, not an adjective


def test_the_head_of_a_noun_phrase_is_a_noun() -> None:
    assert pos_of("I need a break")["break"] == "n"
    assert pos_of("The polar bears were starving")["bears"] == "n"  # after adjectives, before a verb
    assert pos_of("The polar bears on the ice were starving")["bears"] == "n"  # or before a preposition
    assert pos_of("I need a proper bite before work")["bite"] == "n"  # a base-verb tag after adjectives
    assert pos_of("The old man runs fast")["runs"] == "v"  # the phrase already has its head


def test_grammar_off_is_the_old_front_end() -> None:
    assert any(w.text == "'m" for w in analyze("I'm tired", grammar=False).words)
    assert not any(w.text == "'m" for w in analyze("I'm tired").words)


def test_derived_terms_carry_their_own_part_of_speech() -> None:
    word = analyze("I am thirsty").words[0]
    assert word.pos_of("thirsty") == "a" and word.pos_of("thirst") == "n"


@pytest.mark.slow
def test_seeds_keep_the_sentences_part_of_speech(request: pytest.FixtureRequest) -> None:
    """A verb walks from verb senses only; the POS-less ConceptNet concept keeps the verb's share of uses."""
    from _store_access import store_location

    from htask.ontology import vocab
    from htask.ontology.similarity import Scorer
    from htask.ontology.store import open_memory

    scorer = Scorer(open_memory(store_location(request, "conceptnet"), build_if_missing=False), "ppr")
    every = scorer.seeds(scorer.word_term("jam"))
    verb = scorer.seeds(scorer.word_term("jam", "v"))
    synsets = [iri for iri in verb if iri.startswith(vocab.WN) and not iri.startswith(vocab.WN_SENSE)]
    assert synsets and all(vocab.synset_parts(iri)[1] == "v" for iri in synsets)
    concept = vocab.concept("jam")
    assert concept in every and verb.get(concept, 0.0) < every[concept]
    # a part of speech WordNet does not have for the word: the tagger is wrong, every sense counts
    assert scorer.seeds(scorer.word_term("jam", "a")) == every


def test_the_grammar_rules_beat_the_raw_tagger_on_the_hand_tagged_words() -> None:
    """tests/data/pos-gold.tsv (bench.tagger_eval): the rules must keep their measured gain (docs/tagger.md)."""
    from bench.tagger_eval import pipeline_accuracy, read_gold

    gold = read_gold()
    assert sum(len(words) for _, words in gold) >= 150
    before, after = pipeline_accuracy(gold, grammar=False), pipeline_accuracy(gold, grammar=True)
    assert after["accuracy"] >= 0.9 and after["accuracy"] > before["accuracy"] + 0.1
    assert after["spurious"] < before["spurious"]


def test_contractions_typed_without_apostrophes_are_expanded() -> None:
    tokens = [t.text for t in analyze("we dont have time, im late").tokens]
    assert tokens[:4] == ["we", "do", "not", "have"] and "am" in tokens
    assert [t.text for t in analyze("She feels ill").tokens] == ["She", "feels", "ill"]  # an everyday word stays


def test_stretched_words_are_read_as_the_word_meant() -> None:
    assert [w.lemma for w in analyze("sooo sleeepy").words] == ["sleepy"]  # "so" is a function word
    assert [w.lemma for w in analyze("that was goood").words] == ["good"]  # two letters before one
    assert analyze("zzzzt").tokens[0].text == "zzzzt"  # no reading WordNet knows: kept as typed


def test_an_ing_word_after_be_is_the_progressive_verb() -> None:
    word = next(w for w in analyze("I am craving a sandwich").words if w.text == "craving")
    assert (word.pos, word.lemma) == ("v", "crave")
    assert pos_of("They are painting the house")["painting"] == "v"
    # WordNet's compound noun "baking soda" keeps its noun, and is read as the one noun it is
    assert [(w.lemma, w.pos) for w in analyze("It is baking soda").words] == [("baking_soda", "n")]


def test_a_word_known_only_as_an_adjective_is_not_a_noun() -> None:
    assert pos_of("my voice is all croaky")["croaky"] == "a"
    assert pos_of("the croissant is fresh")["croissant"] == "n"


def test_all_before_an_adjective_is_a_degree_adverb() -> None:
    assert pos_of("the paint has gone all dry")["dry"] == "a"  # a tagger reads a determiner and a noun head
    assert pos_of("my hands are all sore")["sore"] == "a"
    assert pos_of("we walked all day")["day"] == "n"  # a noun: *all* determines it
    assert pos_of("all dry towels")["towels"] == "n" and "dry" in pos_of("all dry towels")


def test_a_sentence_opening_participle_with_no_object_is_a_state() -> None:
    assert pos_of("Soaked to the skin.")["soaked"] == "a"  # "(I am) soaked": the subject and *be* left out
    assert pos_of("Exhausted, as usual.")["exhausted"] == "a"
    assert pos_of("Finished the report.")["finished"] == "v"  # an object after it: an action
    assert pos_of("Not hungry at all, just parched.")["parched"] == "a"  # a clause after a comma opens the same way
    assert pos_of("She made the tea, poured it out and left.")["poured"] == "v"


def test_chat_shorthand_is_read_as_the_words_meant() -> None:
    assert [t.text for t in analyze("wud luv a nap rn").tokens] == ["would", "love", "a", "nap", "right", "now"]
    assert [t.text for t in analyze("R u ok").tokens][:2] == ["Are", "you"]  # a capital kept
    assert analyze("i cud sleep for a week").tokens[1].text == "could"  # after a subject pronoun ...
    assert analyze("The cow chewed the cud").tokens[-1].text == "cud"  # ... else the word WordNet knows
    assert not any(t.text.lower() == "not" for t in analyze("ngl the film was long").tokens)  # a hedge denies nothing


def test_a_dropped_final_g_is_restored_when_only_that_spelling_is_a_word() -> None:
    assert [w.lemma for w in analyze("starvin over here").words][0] == "starve"
    assert analyze("my cousin Robin").tokens[1].text == "cousin"  # words as typed stay


def test_a_capitalised_sentence_start_is_tagged_as_the_word_not_a_name() -> None:
    assert pos_of("Cold soup gives me a headache")["cold"] == "a"  # the lexicon tagger said NNP for "Cold"
    assert analyze("Cold soup gives me a headache").tokens[0].text == "Cold"  # tokens keep the words as typed


def test_an_inflected_verb_after_have_is_the_perfects_participle() -> None:
    assert pos_of("We have just drunk a whole jug")["drunk"] == "v"  # the lexicon tagger said JJ
    assert pos_of("We have cold hands")["cold"] == "a"  # a base form after have stays what it is


def test_clitic_s_after_a_noun_is_is_when_nothing_possessed_follows() -> None:
    """"The soup's boiling" and "my coat's soaked" say *is*; "my brother's car" keeps its possessive."""
    soup = analyze("The soup's boiling over.")
    assert [t.text for t in soup.tokens][:3] == ["The", "soup", "is"] and "boil" in lemmas("The soup's boiling over.")
    coat = analyze("My coat's soaked through.")
    assert ("soaked", "a") in [(w.lemma, w.pos) for w in coat.words]  # a state after *is*, not the verb soak
    brother = analyze("My brother's car is red.")
    assert [(t.text, t.tag) for t in brother.tokens][2] == ("'s", "POS")
    assert [w.lemma for w in brother.words] == ["brother", "car", "red"]
    # Before *been*, *got* or *had* the clitic is *has*: there is no "is been"
    assert [t.text for t in analyze("He's been grumpy all day.").tokens][:3] == ["He", "has", "been"]
    assert [t.text for t in analyze("My aunt's just got back.").tokens][:3] == ["My", "aunt", "has"]
    assert [t.text for t in analyze("The cat's had her supper.").tokens][:4] == ["The", "cat", "has", "had"]
    assert [t.text for t in analyze("It's cold.").tokens][:2] == ["It", "is"]
    # A possessed noun phrase has no determiner of its own: before one the clitic is *is*
    assert [t.text for t in analyze("My uncle's a baker.").tokens][:4] == ["My", "uncle", "is", "a"]
    assert [t.text for t in analyze("Dad's my hero.").tokens][:3] == ["Dad", "is", "my"]


def test_a_linking_participle_links_and_an_adjective_follows_an_indefinite_pronoun() -> None:
    """"My tea is gone cold" is cold (not *gone*, dead); "something soothing" qualifies the pronoun."""
    cold = [(w.lemma, w.pos) for w in analyze("My tea is gone cold.").words]
    assert cold == [("tea", "n"), ("cold", "a")]
    assert ("soothing", "a") in [(w.lemma, w.pos) for w in analyze("Something soothing, please.").words]
    assert [(w.lemma, w.pos) for w in analyze("It is jammed").words] == [("jammed", "a")]


def test_two_nouns_that_wordnet_knows_as_one_are_one_content_word() -> None:
    """"hay fever" is an allergy (not fodder), and the word sits at its head noun; "cup of tea" stays apart."""
    fever = analyze("The hay fever is awful this year.")
    assert [(w.lemma, w.pos) for w in fever.words][0] == ("hay_fever", "n")
    assert fever.tokens[fever.word_positions()[0]].text == "fever"
    assert [w.lemma for w in analyze("a cup of tea").words] == ["cup", "tea"]
    assert "hot" in [w.lemma for w in analyze("some hot water").words]  # an adjective is no part of a compound


def test_a_plural_is_read_as_the_plural_of_its_singular() -> None:
    """WordNet's noun "eyes" is an opinion; "my eyes are sore" speaks of eyes."""
    assert [w.lemma for w in analyze("My eyes are sore").words] == ["eye", "sore"]
    assert [w.lemma for w in analyze("the kids want biscuits").words] == ["kid", "want", "biscuit"]


def test_right_before_a_deictic_adverb_is_a_degree_adverb() -> None:
    """"a jug of milk right here" has no noun *right* (nor WordNet's compound "milk right"-style joins)."""
    assert [w.lemma for w in analyze("I have a jug of milk right here.").words] == ["jug", "milk"]
    assert "right" in [w.lemma for w in analyze("Turn right").words]


def test_a_closed_compound_typed_as_two_words_is_one_word() -> None:
    """"the tea pot" is WordNet's *teapot*; "a cup of tea" stays two words."""
    assert [w.lemma for w in analyze("Where is the tea pot?").words] == ["teapot"]
    assert [w.lemma for w in analyze("a cup of tea").words] == ["cup", "tea"]


def test_a_do_after_an_inverted_auxiliary_and_its_subject_is_the_main_verb() -> None:
    """"Do you do sandwiches?" asks for sandwiches: the second *do* is no support, so its object stays a noun."""
    assert pos_of("Do you do sandwiches?")["sandwiches"] == "n"  # the rule for do-support had made it a verb
    assert pos_of("Can you do me a sandwich?")["sandwich"] == "n"
    assert pos_of("I do like tea")["like"] == "v"  # emphatic support, as before


def test_clitic_d_before_a_participle_is_had() -> None:
    words = lambda text: [t.text for t in analyze(text).tokens]  # noqa: E731
    assert words("I'd already had lunch")[:2] == ["I", "had"]  # the past perfect: "would already had" is no English
    assert words("we'd eaten")[:2] == ["we", "had"]
    assert words("I'd love a tea")[:2] == ["I", "would"]  # a base verb after it: the conditional
    assert words("I'd put the kettle on")[:2] == ["I", "would"]  # put is base and participle alike: would


def test_a_sentence_initial_verb_before_a_gerund_is_an_imperative_but_a_noun_is_its_subject() -> None:
    """"Fancy making me a brew?" opens with the verb of wanting; in "stomach growling like mad" the noun is the
    participle's subject, as in a clause with *is* left out."""
    assert pos_of("Fancy making me a brew?")["fancy"] == "v"
    assert pos_of("stomach growling like mad")["stomach"] == "n"
