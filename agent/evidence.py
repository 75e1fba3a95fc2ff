"""The evidence a decision weighs, as numbers: what the remark is about, how clearly, and how it was said.

One :class:`Evidence` per understood remark on one table:

* ``lift``: how many times more related than chance the proposed skill's
  best object is (:mod:`htask.ontology.background`), as the log of its ratio to
  the bar that unrelated random words reach one time in twenty on a table
  with this many objects (``ontology/data/policy.json``), so one number
  means the same on every table;
* ``lead``: how far the proposed skill leads the runner-up (log of best over
  second best score);
* ``known``: how many content words the semantic memory knows;
* ``names``: whether the remark names one of the proposed skill's objects or
  the skill itself (a noun whose WordNet sense is, or is a kind of, the
  object's sense: "espresso" names coffee), and whether it names another
  skill's; the robot's own objects and skills are the only project-written
  knowledge here;
* ``word_lift``: the same as ``lift`` for the content word whose own walk
  lifts the proposed skill most (``Understanding.word_lifts``): one telling
  word is not drowned by the others;
* the remark's form (:mod:`htask.agent.form`), whether it is negated, and its
  grammar: past tense, first person, conditional mood;
* ``asks_for_named``: a request or desire, a question that asks to be given
  something, or a wish in the conditional, neither denied nor past, that names
  the proposed skill ("I'd like a cheese sandwich", "Can we have tea?", "A
  sandwich would be great") - naming an object in a narration ("the bread went
  stale") or asking about it ("Is this cheese cheddar?") is no request, and a
  request for another action ("Remind me to buy lettuce") asks for that action;
* ``other_action``: a request whose verb no recipe lists, about nothing eaten or drunk
  (:func:`htask.agent.consumption.remark_kinds`): "Could you whip up a quick
  lunch?" asks for what a skill makes, in words no recipe lists, while "Please
  water the plants" asks for another action; so do neither a request that
  changes or feeds the speaker ("Warm me up", "Feed me":
  :func:`changes_the_speaker`) nor one that handles a vessel for liquids ("Put
  the kettle on": :func:`handles_a_vessel`);
* ``bodily_state``: a content word names a physiological drive or a bodily
  sensation (:mod:`htask.agent.bodily`: "famished", "chilly"), the need that
  a feeling of hunger or cold states and one of sadness does not;
* ``serves_kind``: the remark's words are about eating or drinking, and the
  proposed skill's product is eaten or drunk accordingly
  (:mod:`htask.agent.consumption`: "I need a bite" and a sandwich);
* ``consumed``: the speaker narrates having just eaten or drunk what the
  proposed skill serves ("I just had a huge lunch"), or says they are full
  ("I'm full": WordNet's *nourished* and its satellites), the opposite of a need;
* ``body_part``: a noun names a part of the body ("my throat is dry"), where
  sensations are felt;
* ``subject_other``, ``subject_thing``: the first clause's subject (from a
  contrast's point) is someone else or a thing (:mod:`htask.agent.subject`:
  "Gran is freezing", "The cold store is freezing"), where the speaker, a
  part of the speaker's body, a dummy *it* or a left-out subject is neither;
* ``span``: the remark speaks of a stretch of time reaching now ("since six",
  "all morning": :func:`htask.agent.form.speaks_of_a_span`), how a narration
  says how long the speaker has gone without or been out in the cold;
* the remark's shape (:mod:`htask.agent.shape`): its clauses, whether *and*
  joins two of them, its length in words, and whether an indefinite pronoun
  is described where no noun names the thing ("something hot to drink").
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from htask.agent.bodily import is_bodily, names_body_part, names_digestive_part, states_bodily
from htask.agent.consumption import (SOLID_FOOD, consumed, describes_a_consumable, drives_towards_another_thing,
                                     remark_kinds, skill_kind, word_kinds)
from htask.agent.contrast import contrast_start
from htask.agent.lack import fills_a_lack
from htask.agent.remedy import remedies
from htask.agent.shape import SHAPE_FEATURES, describes_a_thing, shape_values
from htask.agent.senses import first_sense_file, first_senses, hypernym_closure, is_kind_of
from htask.agent.subject import OTHER, SPEAKER_OBJECTS, THING, subject_of
from htask.agent.form import (AVAILABILITY_WORDS, FORMS, Form, appraises, desired_action, opens_with_a_fragment,
                              question_asks_for, remark_form)

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.pipeline import Understanding
    from htask.agent.policy import Thresholds
    from htask.recipes.tree import SkillTree

FEATURES = ("bias", "lift", "lead", "known", "names_proposed", "asks_for_named", "names_other", "negated",
            "other_action") + tuple(
    f"form_{f}" for f in FORMS if f != "narration") + ("past", "first_person", "conditional", "word_lift",
                                                             "bodily_state", "serves_kind", "consumed", "body_part", "future", "remedies",
                                                             "names_animal", "gone", "fills_lack",
                                                             "digestive_part", "subject_other", "subject_thing",
                                                             "span") + SHAPE_FEATURES
"""The model's inputs, in order (narration is the form the others are measured against)."""
ASKING_FORMS = frozenset({"request", "desire"})
"""Forms that ask for what they name ("Tea, please", "I'd like a sandwich"), with the conditional mood of wishing
("A sandwich would be great") and the questions that ask to be given something (:func:`question_asks_for`:
"Can we have tea?", "How about a sandwich?"); a past or denied remark asks for nothing."""
MAX_LEAD = 3.0
MAX_KNOWN = 4
MIN_LIFT_RATIO = 1e-3
SENSE_DEPTH = 2
"""A noun names an object through its first senses only: a rare sense should not make "cup" a trophy."""


@dataclass(frozen=True)
class Evidence:
    """The numbers of one remark on one table, and the facts behind them."""

    proposed: str | None
    form: Form
    lift: float  # log(lift / bar); 0 when there is no lift (set measures) or no proposal
    word_lift: float  # the same for the content word whose own walk lifts the proposed skill most
    lead: float
    known: int
    named: tuple[str, ...]  # skills the remark names (by an object or the skill's own name), in remark order
    other_action: bool
    values: tuple[float, ...] = field(default=())

    def vector(self) -> list[float]:
        return list(self.values)

    def to_json(self) -> dict[str, Any]:
        return {"form": self.form.to_json(), "lift": round(self.lift, 4), "word_lift": round(self.word_lift, 4),
                "lead": round(self.lead, 4),
                "known": self.known, "named": list(self.named), "other_action": self.other_action,
                "features": {n: round(v, 4) for n, v in zip(FEATURES, self.values)}}


@lru_cache(maxsize=8192)
def _noun_senses_closure(lemma: str) -> frozenset[str]:
    """Every synset that the first senses of the noun ``lemma`` are, or are kinds of."""
    out: set[str] = set()
    for synset in first_senses(lemma, "n", SENSE_DEPTH):
        out |= hypernym_closure(synset)
    return frozenset(out)


def skill_names(recipes: Mapping[str, SkillTree]) -> dict[str, tuple[frozenset[str], frozenset[str]]]:
    """Skill -> (words that name it: its id and categories, the WordNet synsets of its objects and of its id)."""
    return _skill_names(tuple((skill, tuple(tree.categories)) for skill, tree in sorted(recipes.items())))


@lru_cache(maxsize=16)
def _skill_names(skills: tuple[tuple[str, tuple[str, ...]], ...]) -> dict[str, tuple[frozenset[str], frozenset[str]]]:
    from htask.ontology.objects import load_object_concepts

    concepts = load_object_concepts()
    out: dict[str, tuple[frozenset[str], frozenset[str]]] = {}
    for skill, categories in skills:
        words = {skill} | set(categories)
        synsets = {concepts[c].synset for c in categories if c in concepts and concepts[c].synset}
        own = product_synset(skill)
        if own:
            synsets.add(own)
        out[skill] = (frozenset(words), frozenset(s for s in synsets if s))
    return out


@lru_cache(maxsize=64)
def product_synset(skill: str) -> str | None:
    """The first noun sense of the skill's id, what the skill makes (tea.n.01, sandwich.n.01); None when WordNet
    lacks the id."""
    senses = first_senses(skill, "n", 1)
    return senses[0] if senses else None


def named_skills(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> tuple[str, ...]:
    """The skills whose objects (or own names) the remark's nouns name, in the order they are named.

    In "a cup of coffee" the measure noun before *of* gives way to the noun after it
    (a partitive construction names its contents), whether or not that noun names a skill: "a
    cup of joe" asks for no tea because a cup is one of tea's objects.
    """
    return tuple(dict.fromkeys(skill for _, skill in _namings(understanding, recipes)))


def product_skills(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> frozenset[str]:
    """The named skills that a noun names by their product - the skill's id or a kind of its first noun sense
    ("coffee", "an espresso", "a sandwich") - rather than by one of their objects (a cup, sugar, bread).

    "Black coffee, two sugars" names coffee by its product and tea only by sugar, one of tea's objects: what is
    wanted is coffee, with sugar in it."""
    nouns = {w.text.lower(): w.lemma for w in understanding.analysis.words if w.pos == "n"}
    out: set[str] = set()
    for text, skill in _namings(understanding, recipes):
        lemma = nouns.get(text, text)
        own = product_synset(skill)
        if lemma == skill or own is not None and own in _noun_senses_closure(lemma):
            out.add(skill)
    return frozenset(out)


def refused_skills(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> frozenset[str]:
    """The named skills whose every naming noun stands after a negator in its clause: "proper coffee, not tea"
    refuses tea (:func:`htask.agent.denial.in_negation_scope`).  Alone, a negated name is as often a lack ("I've
    had no tea all day"); the decision reads it only beside a skill the table cannot serve."""
    from htask.agent.denial import clauses, in_negation_scope

    tokens = understanding.analysis.tokens
    clause_of = clauses(tokens)

    def refused(text: str, _lemma: str) -> bool:
        at = [i for i, t in enumerate(tokens) if t.text.lower() == text]
        return bool(at) and all(in_negation_scope(tokens, i, clause_of) for i in at)

    return _named_only_where(understanding, recipes, refused)


def _named_only_where(understanding: Understanding, recipes: Mapping[str, SkillTree],
                      holds: Callable[[str, str], bool]) -> frozenset[str]:
    """The named skills for every one of whose naming nouns ``holds(text, lemma)`` is true."""
    nouns = {w.text.lower(): w.lemma for w in understanding.analysis.words if w.pos == "n"}
    every: dict[str, bool] = {}
    for text, skill in _namings(understanding, recipes):
        every[skill] = every.get(skill, True) and holds(text, nouns.get(text, text))
    return frozenset(skill for skill, held in every.items() if held)


QUANTITY_ROOTS = ("container.n.01", "containerful.n.01", "measure.n.02", "portion.n.01")
"""What a noun before *of* must be for the noun after it to be what is meant: a cup, a cupful, a slice."""
QUANTITY_SENSES = 100
"""Any sense of the noun before *of* may be the quantity: "a spot of tea" uses *spot*'s tenth."""


def vessel_named_skills(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> frozenset[str]:
    """The named skills that only a container or a measure names: a noun whose first sense is a kind of one of
    :data:`QUANTITY_ROOTS` (a mug, a cup, a plate).

    A vessel holds whatever is poured into it, so naming one says what the drink is served in, not which
    drink: "Honestly, I just want to wrap my hands round a mug." names coffee's mug at a table with no coffee
    but a cup, and asks for no coffee.  The decision does not answer "missing" for such a skill.
    """
    return _named_only_where(understanding, recipes,
                             lambda _, lemma: any(is_kind_of(lemma, "n", 1, root) for root in QUANTITY_ROOTS))


def asked_skills(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> tuple[str, ...]:
    """:func:`named_skills` without the nouns that only say what another thing is of.

    In "the smell of bread" or "the price of tea" the head before *of* is no
    container, measure or portion, so what is wanted is the smell or the
    price, not the bread or the tea.
    """
    modifiers = _of_modifiers(understanding)
    return tuple(dict.fromkeys(skill for text, skill in _namings(understanding, recipes) if text not in modifiers))


FEELING = "feeling.n.01"
"""A noun of feeling before *for* wants what follows: "in the mood for", "a craving for" (WordNet: both feelings)."""
PURPOSE_SPAN = 6
"""How many tokens after *for* its noun phrase may reach ("for a nice hot cup of tea")."""


def purposed_skills(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> tuple[str, ...]:
    """The skills named in a *for*-phrase that hangs on a verb, an adjective or a pronoun, not on a noun.

    "Could I trouble you for a cup of tea?", "Is it too late for a cup of
    tea?", "I've a real craving for a sandwich": *for* names what the speaker is
    after.  A *for* after a noun says what that thing is for ("a recipe for
    scones"), so it asks for nothing, unless the noun is a feeling (WordNet's
    first sense: a mood, a craving, a longing), which wants it.  A past or
    denied remark asks for nothing either (the caller checks).  The phrase runs
    to the next verb, preposition (but *of*: "a cup of tea") or punctuation.
    """
    tokens = understanding.analysis.tokens
    namings = _namings(understanding, recipes)
    lemmas = {w.text.lower(): w.lemma for w in understanding.analysis.words if w.pos == "n"}
    out: list[str] = []
    for i, token in enumerate(tokens):
        if token.text.lower() != "for" or i == 0:
            continue
        before = tokens[i - 1]
        if before.tag.startswith("NN") and not is_kind_of(lemmas.get(before.text.lower(), ""), "n", 1, FEELING):
            continue
        for j in range(i + 1, min(len(tokens), i + 1 + PURPOSE_SPAN)):
            nxt = tokens[j]
            if nxt.tag.startswith(("VB", "MD", ".", ",", ":")) or nxt.tag == "IN" and nxt.text.lower() != "of":
                break
            out += [skill for text, skill in namings if text == nxt.text.lower()]
    return tuple(dict.fromkeys(out))


def _of_modifiers(understanding: Understanding) -> set[str]:
    tokens = understanding.analysis.tokens
    lemmas = {w.text.lower(): w.lemma for w in understanding.analysis.words if w.pos == "n"}
    out: set[str] = set()
    for i in range(1, len(tokens) - 1):
        if tokens[i].text.lower() != "of":
            continue
        head = tokens[i - 1].text.lower()
        if head not in lemmas or head in AVAILABILITY_WORDS or any(
                is_kind_of(lemmas[head], "n", QUANTITY_SENSES, r) for r in QUANTITY_ROOTS):
            continue  # a function word ("a lot of"), "any chance of", or a quantity ("a cup of", "a spot of")
        j = i + 1
        while j < len(tokens) and tokens[j].tag.startswith(("DT", "JJ", "PRP$", "CD")):
            j += 1
        if j < len(tokens) and tokens[j].tag.startswith("NN"):
            out.add(tokens[j].text.lower())
    return out


def _namings(understanding: Understanding, recipes: Mapping[str, SkillTree]) -> list[tuple[str, str]]:
    """(noun text, skill) for each noun that names a skill, the partitive's measure noun left out."""
    names = skill_names(recipes)
    tokens = [t.text.lower() for t in understanding.analysis.tokens]
    nouns = [w for w in understanding.analysis.words if w.pos == "n"]
    found: list[tuple[str, str]] = []  # (noun text, skill)
    for word in nouns:
        closure = _noun_senses_closure(word.lemma)
        for skill in sorted(names):
            words, synsets = names[skill]
            if word.lemma in words or closure & synsets:
                found.append((word.text.lower(), skill))
    texts = [t for t, _ in found]
    noun_texts = {w.text.lower() for w in nouns}
    partitive = set()
    for i, tok in enumerate(tokens[:-2]):
        if tok in texts and tokens[i + 1] == "of" and any(t in noun_texts for t in tokens[i + 2:i + 4]):
            partitive.add(tok)  # "a cup of joe": the cup holds what is meant, named or not
    return [(t, s) for t, s in found if t not in partitive]


def listed_verbs(recipes: Mapping[str, SkillTree]) -> set[str]:
    return {v for tree in recipes.values() for v in tree.verbs}


def shared_verbs(recipes: Mapping[str, SkillTree]) -> set[str]:
    """The verbs every skill lists (*make*, *get*, *fix* ...): they say to act, not which skill; a verb that
    only some skills list (*brew*, *assemble*) already points at those."""
    verb_sets = [set(tree.verbs) for tree in recipes.values()]
    return set.intersection(*verb_sets) if verb_sets else set()


ANIMAL = "animal.n.01"
"""WordNet's "a living organism characterized by voluntary movement": dogs, cats, sheep (people are organisms
but no animals in WordNet's hierarchy)."""


ANIMAL_FOOD_DEPTH = 2


def names_an_animal(analysis: Analysis) -> bool:
    """Whether one of the remark's nouns names an animal by its first sense, and is not itself eaten (*fish*,
    *lamb* are food in their second senses): "My dog is always hungry" states an animal's hunger, which no
    skill here serves.  How much that counts is the model's to weigh (sheep in the snow may chill a farmer)."""
    return any(w.pos == "n" and is_kind_of(w.lemma, "n", 1, ANIMAL) and not word_kinds(w.lemma, "n")
               and not is_kind_of(w.lemma, "n", ANIMAL_FOOD_DEPTH, SOLID_FOOD) for w in analysis.words)


OWN_CHANGE_FILES = frozenset({"verb.body", "verb.change"})
"""WordNet's verbs of the body (relax, wake) and of change (warm, thaw, cool)."""

OWN_STATE_FILES = OWN_CHANGE_FILES | {"verb.consumption"}
"""What a request may do to the speaker and still ask for the need itself: change their body or state, or feed
them (WordNet's verbs of consumption: *feed*, *nourish*)."""


VESSEL = "vessel.n.03"
"""WordNet's "an object used as a container (especially for liquids)": kettles, pots, jugs, flasks."""


def handles_a_vessel(analysis: Analysis) -> bool:
    """Whether one of the remark's nouns is, by its first sense, a vessel for liquids (:data:`VESSEL`).

    "Put the kettle on", "Pop the kettle on": no recipe lists *put*, and the kettle is no object of a skill,
    but a request to handle a vessel may be the first step of a drink, which the model weighs; "Can you
    hold the ladder steady?" stays another action.
    """
    return any(w.pos == "n" and is_kind_of(w.lemma, "n", 1, VESSEL) for w in analysis.words)


def changes_the_speaker(analysis: Analysis, verb: str | None) -> bool:
    """Whether a request's verb acts on the speaker's own body or state: "Warm me up, please", "Feed me".

    The verb's first sense is in :data:`OWN_STATE_FILES` and its object, right after it, is the speaker.  No
    recipe lists *warm* or *feed*, but what such a request asks for is the remedy of a need, which the model
    weighs, not an action that no skill does; "Feed the cat" and "Wash me a shirt" (*wash* is a verb of
    contact first) stay other actions.
    """
    from htask.ontology.analysis import Morphology

    if verb is None or first_sense_file(verb, "v") not in OWN_STATE_FILES:
        return False
    tokens = analysis.tokens
    morph = Morphology()
    return any(t.tag.startswith("VB") and morph.lemma(t.text.lower(), "v") == verb
               and tokens[i + 1].text.lower() in SPEAKER_OBJECTS for i, t in enumerate(tokens[:-1]))


def wants_another_action(analysis: Analysis, listed: set[str]) -> bool:
    """Whether a desire wants an action that no skill does: "We need to buy bread", "I'd like to learn French".

    The wanted verb (:func:`htask.agent.form.desired_action`) is another action when no recipe lists it and it
    is no verb of eating or drinking, no linking verb ("I want to be warm", "I need to get warm"), no verb of a
    bodily state, and its first sense is no change of the body or of a state (WordNet's lexicographer files
    :data:`OWN_CHANGE_FILES`: "I need to warm up", "I'd love to thaw out" may state the need itself).
    """
    from htask.agent.consumption import is_consuming_verb
    from htask.ontology.analysis import LINKING_VERBS

    verb = desired_action(analysis)
    if verb is None or verb in listed or verb in LINKING_VERBS or is_consuming_verb(verb) or word_kinds(verb, "v") \
            or is_bodily(verb, "v"):
        return False
    file = first_sense_file(verb, "v")
    return file is not None and file not in OWN_CHANGE_FILES


TRADE_FILE = "verb.possession"
"""WordNet's verbs of buying, selling, owning and giving: "We need to buy bread" wants a shop, not a skill."""


def wants_to_trade(analysis: Analysis) -> bool:
    """Whether a desire wants an action of buying or owning (the wanted verb's first sense is in WordNet's
    :data:`TRADE_FILE`): what is bought may be food, but the action is no skill's.  A verb that a recipe
    lists (*get*, *give*) is no other action (:func:`wants_another_action`)."""
    verb = desired_action(analysis)
    return verb is not None and first_sense_file(verb, "v") == TRADE_FILE


def asks_for_another_thing(understanding: Understanding) -> bool:
    """Whether the remark's nouns are all things no skill makes: "Fetch my slippers", "Can you fix my bike?".

    True when it has a noun, every noun is one WordNet knows, and none is about eating or drinking, a
    container, a measure or a portion in any sense (a cup, a pot, a plate), or a drive or sensation
    ("something for the chills").  A noun WordNet does not know ("Can you make me a sarnie?") may be
    anything, so it is no evidence that the thing is none a skill makes; a name ("Gromit") is no thing, and a
    remark whose only nouns are names ("Could I have an Americano?") names no thing at all.
    Nor is a request for a thing that no noun names but what describes it (:func:`describes_a_thing`:
    "Give us something to chew on, I've got a long drive home."): the nouns around it say who and where,
    not what.  The caller has already found that no noun names a skill or one of its objects.
    """
    nouns = [w for w in understanding.analysis.words if w.pos == "n"]
    words = [w for w in nouns if first_senses(w.lemma, "n", 1) or not w.tag.startswith("NNP")]  # names aside
    if not words or remark_kinds(understanding.analysis) or describes_a_thing(understanding.analysis) or not all(
            first_senses(w.lemma, "n", 1) for w in words):
        return False
    return not any(is_kind_of(w.lemma, "n", QUANTITY_SENSES, root) for w in words for root in QUANTITY_ROOTS) and \
        not any(is_bodily(w.lemma, "n") for w in words)


def skill_scores(understanding: Understanding, uses: Mapping[str, Sequence[str]]) -> dict[str, float]:
    """Each skill's best score over the pairs Algorithm 1 chose from."""
    from htask.ontology.pipeline import CONTEXT_WORD
    from htask.agent.policy import skill_bests

    pairs = [p for p in understanding.pairs if p.word == CONTEXT_WORD] or list(understanding.pairs)
    row: dict[str, float | None] = {}
    for pair in pairs:
        if pair.score is not None and (row.get(pair.item) is None or pair.score > row[pair.item]):  # type: ignore[operator]
            row[pair.item] = pair.score
    return skill_bests(row, uses)


def gather(understanding: Understanding, recipes: Mapping[str, SkillTree], thresholds: Thresholds,
           proposed: str | None = None) -> Evidence:
    """The evidence of the module docstring for one understood remark.

    ``proposed`` overrides Algorithm 1's skill (the decision does so when the
    remark names one skill that the table can serve).
    """
    from htask.agent.policy import skill_bests

    uses = {skill: tuple(dict.fromkeys(t.categories)) for skill, t in recipes.items()}
    proposed = proposed or understanding.choice.skill
    bests = skill_scores(understanding, uses)
    lift = word_lift = 0.0
    candidates = [i for i, v in understanding.lifts.items() if v is not None and any(i in c for c in uses.values())]
    if proposed is not None and candidates:
        value = skill_bests(understanding.lifts, uses).get(proposed)
        bar = thresholds.min_lift_for(len(candidates))
        if value is not None and bar:
            lift = math.log(max(value, MIN_LIFT_RATIO) / bar)
        own = [skill_bests(row, uses).get(proposed) for row in understanding.word_lifts.values()]
        best_own = max((v for v in own if v is not None), default=None)
        if best_own is not None and bar:
            word_lift = math.log(max(best_own, MIN_LIFT_RATIO) / bar)
    lead = 0.0
    if proposed is not None and bests.get(proposed, 0.0) > 0:
        others = [v for k, v in bests.items() if k != proposed]
        second = max(others, default=0.0)
        lead = MAX_LEAD if second <= 0 else min(MAX_LEAD, math.log(bests[proposed] / second))
    known = len([w for w in understanding.analysis.words if w.lemma not in understanding.unknown_words])
    form = remark_form(understanding.analysis)
    named = named_skills(understanding, recipes)
    listed = listed_verbs(recipes)
    other_action = form.kind == "request" and form.verb is not None and (
        form.verb not in listed and not remark_kinds(understanding.analysis)
        and not changes_the_speaker(understanding.analysis, form.verb)
        and not handles_a_vessel(understanding.analysis)
        or form.verb in shared_verbs(recipes) and not form.denied and asks_for_another_thing(understanding)
    ) or form.kind == "desire" and (not remark_kinds(understanding.analysis) or wants_to_trade(understanding.analysis)) \
        and wants_another_action(understanding.analysis, listed)
    names_proposed = proposed is not None and proposed in named
    asks = proposed in asked_skills(understanding, recipes) and not (other_action or form.denied or form.past) and (
        form.kind in ASKING_FORMS or form.conditional or appraises(understanding.analysis)
        or opens_with_a_fragment(understanding.analysis)
        or form.kind == "question" and question_asks_for(understanding.analysis, listed)
        or form.kind != "greeting" and proposed in purposed_skills(understanding, recipes))
    point = contrast_start(understanding.analysis)  # "freezing outside but I'm warm": the point is after *but*
    values = [1.0, lift, lead, min(known, MAX_KNOWN) / MAX_KNOWN, float(names_proposed), float(asks),
              float(any(s != proposed for s in named)), float(form.negated), float(other_action)]
    values += [float(form.kind == f) for f in FORMS if f != "narration"]
    values += [float(form.past), float(form.first_person), float(form.conditional), word_lift,
               float(states_bodily(understanding.analysis, point,
                                   lambda pos, at: describes_a_consumable(understanding.analysis, pos, at)
                                   or drives_towards_another_thing(understanding.analysis, pos, at))),
               float(proposed is not None and skill_kind(proposed) in remark_kinds(understanding.analysis)),
               float(proposed is not None and skill_kind(proposed) in consumed(understanding.analysis)),
               float(names_body_part(understanding.analysis)), float(form.future),
               float(remedies(understanding, proposed, point)),
               float(names_an_animal(understanding.analysis)), float(form.gone),
               float(fills_a_lack(understanding.analysis, proposed)),
               float(names_digestive_part(understanding.analysis))]
    subject = subject_of(understanding.analysis, point)
    values += [float(subject == OTHER), float(subject == THING), float(form.span),
               *shape_values(understanding.analysis)]
    return Evidence(proposed, form, lift, word_lift, lead, known, named, other_action, tuple(values))
