"""The store-backed lexicon answers as NLTK's WordNet reader does (it replaces the reader on the hot path)."""

from __future__ import annotations

import random
from pathlib import Path

import pytest

from htask.ontology import store
from htask.ontology.lexicon import Lexicon, WordNetView
from htask.ontology.wordnet_source import open_wordnet

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def pair(wordnet_store: Path):  # noqa: ANN201
    return Lexicon(store.open_local(wordnet_store)), open_wordnet()


def _sample(wn, size: int, seed: int) -> list[tuple[str, str]]:  # noqa: ANN001
    """Seeded (form, pos) pairs: WordNet lemmas as they are and with the endings the rules undo, and exceptions."""
    rng = random.Random(seed)
    lemmas = {pos: sorted(wn.all_lemma_names(pos)) for pos in "nvar"}
    out: list[tuple[str, str]] = []
    for pos, names in lemmas.items():
        for name in rng.sample(names, size):
            out.append((name, pos))
            out.extend((name + ending, pos) for ending in ("s", "es", "ed", "ing", "er", "est", "ies"))
        out.extend((form, pos) for form in rng.sample(sorted(wn._exception_map[pos]), min(50, len(wn._exception_map[pos]))))
    return out


def test_base_forms_equal_morphy(pair) -> None:  # noqa: ANN001
    lexicon, wn = pair
    cases = _sample(wn, 150, seed=11)
    assert len(cases) > 3000
    wrong = [(form, pos, lexicon.base_forms(form, pos), wn._morphy(form, pos)) for form, pos in cases
             if lexicon.base_forms(form, pos) != wn._morphy(form, pos)]
    assert wrong == []


def test_senses_derivations_and_hypernyms_equal_the_reader(pair) -> None:  # noqa: ANN001
    lexicon, wn = pair
    rng = random.Random(12)
    for pos in "nvar":
        for name in rng.sample(sorted(wn.all_lemma_names(pos)), 120):
            expected = list(dict.fromkeys(s.name() for s in wn.synsets(name, pos=pos)))  # NLTK repeats some
            assert lexicon.synsets(name, pos) == expected, (name, pos)
            for sense in lexicon.senses(name, pos)[:2]:
                lemma = next(l for l in wn.synset(sense.synset).lemmas() if l.name() == sense.lemma)
                assert lexicon.tag_count(sense) == lemma.count(), (sense, lemma)
                assert sorted((d.synset, d.lemma) for d in lexicon.derived(sense)) == sorted(
                    (o.synset().name(), o.name()) for o in lemma.derivationally_related_forms())
                synset = wn.synset(sense.synset)
                assert lexicon.hypernym_closure(sense.synset) == frozenset(
                    {synset.name()} | {h.name() for h in synset.closure(lambda s: s.hypernyms() + s.instance_hypernyms())})
                assert lexicon.lemma_names(sense.synset) == sorted(l.name() for l in synset.lemmas())
                view = WordNetView(lexicon).synset(sense.synset)
                assert sorted(s.name() for s in view.similar_tos()) == sorted(s.name() for s in synset.similar_tos())
                assert sorted(s.name() for s in view.also_sees()) == sorted(s.name() for s in synset.also_sees())
                assert view.definition() == synset.definition()
                assert view.lexname() == synset.lexname()
                assert sorted(s.name() for s in view.part_holonyms()) == sorted(s.name() for s in synset.part_holonyms())
                assert sorted(s.name() for s in view.hyponyms()) == sorted(s.name() for s in synset.hyponyms())
                assert sorted(lexicon.derived_synsets(sense.synset)) == sorted({
                    d.synset().name() for l in synset.lemmas() for d in l.derivationally_related_forms()})


def test_a_synsets_name_carries_the_part_of_speech_the_store_records(wordnet_store: Path) -> None:
    """The lexicon reads a sense's part of speech from its synset's name; the store's ``pos`` triples agree."""
    import pyoxigraph as ox

    from htask.ontology import vocab

    db = store.open_local(wordnet_store).db
    pairs = [(vocab.synset_name(q.subject.value), q.object.value)
             for q in db.quads_for_pattern(None, ox.NamedNode(vocab.P_POS), None, None)]
    assert len(pairs) > 100_000
    assert {pos for _, pos in pairs} == set("nvasr")
    assert [(name, pos) for name, pos in pairs if vocab.synset_pos(name) != pos] == []


def test_every_sense_iri_spells_its_synset_and_lemma(wordnet_store: Path) -> None:
    """The lexicon reads a sense's synset and lemma from its IRI; the store's ``synset`` triples agree."""
    import pyoxigraph as ox

    from htask.ontology import vocab

    db = store.open_local(wordnet_store).db
    pairs = [(q.subject.value, vocab.synset_name(q.object.value))
             for q in db.quads_for_pattern(None, ox.NamedNode(vocab.P_SYNSET), None, None)
             if q.subject.value.startswith(vocab.WN_SENSE)]
    assert len(pairs) > 200_000
    assert [(iri, name) for iri, name in pairs if (vocab.sense_parts(iri) or ("",))[0] != name] == []
    assert vocab.sense_parts(vocab.sense("st._john's_wort.n.01", "St._John's_wort")) == (
        "st._john's_wort.n.01", "St._John's_wort")
