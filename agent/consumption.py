"""Whether a remark is about eating or drinking, and which skills serve which, by WordNet's hierarchy.

Algorithm 1 picks the skill of the object that the remark's walk reaches
best, and a walk from "I missed lunch" or "I'm ravenous after swimming" can
reach the cup before the bread.  Yet WordNet says plainly what such words are
about: *lunch* is a kind of meal, a kind of food; *ravenous* is "extremely
hungry", and hunger is "a physiological need for food"; *sip* is a way "to
drink".  And it says what each skill makes: tea is a beverage, a sandwich is
food that is no beverage.  When the two disagree the remark's own words are
the better witness, so the decision takes the skill that serves what they
ask for (:func:`htask.agent.decision.prepare`).

A remark's *kinds* of consumption are read from its content words:

* a noun whose first senses are, or are kinds of, a beverage (``drink``) or
  other food (``eat``): *lunch*, *snack*, *cuppa*; or the act of drinking or
  of eating (*nibble*); or a quantity of the one kind its gloss names
  (*drink* is first "a single serving of a beverage");
* a verb whose first senses are, or are kinds of, ``eat.v.01`` ("take in
  solid food") or ``drink.v.01`` ("take in liquids"): *eat*, *nibble*, *sip*;
* a word that names a drive (:mod:`htask.agent.bodily`: *hungry*,
  *starving*, *thirsty*): the kinds the drive's own gloss names ("a
  physiological need for *food*", "... to *drink*");

leaving out the words a negation covers ("I'm not thirsty, just hungry").
A skill's kind is the kind of its id's first noun sense (the sense
:func:`htask.agent.evidence.skill_names` already reads); a skill whose id
WordNet does not know has none, and is never swapped in or out.

The same words also tell when the speaker has just eaten or drunk
(:func:`consumed`): "I just had a huge lunch" narrates the opposite of a
need, and the decision model weighs that, as it weighs whether the remark is
about what the proposed skill serves (:mod:`htask.agent.evidence`).

Nothing here names a need or a dish: the roots and the two verbs are
WordNet's own division of what people consume.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from functools import lru_cache
from typing import TYPE_CHECKING

from htask.agent.bodily import bodily_synsets, is_drive, state_synsets
from htask.agent.contrast import contrast_start
from htask.agent.denial import NEGATORS, before_adverbs, clauses, in_negation_scope
from htask.agent.senses import TIME_ROOTS, first_senses, gloss_words, hypernym_closure, is_kind_of, usual_senses
from htask.agent.subject import SPEAKER_SUBJECTS

if TYPE_CHECKING:  # pragma: no cover
    from htask.ontology.analysis import Analysis, Token

DRINK = "drink"
EAT = "eat"
KIND_NOUNS = ((DRINK, "beverage.n.01"), (EAT, "food.n.01"), (DRINK, "drinking.n.01"), (EAT, "eating.n.01"))
"""A noun's kind by the first root in its hypernyms, in this order: a beverage is also food, food is eaten; the
acts of consuming liquids and food are drinking and eating (*nibble*)."""
GLOSSED = ("measure.n.02", "consumption.n.01", "clock_time.n.01")
"""WordNet's quantities ("how much there is of something": a serving, a morsel), its acts of consuming (a
sip) and its hours of the day (lunchtime): such a noun is about what its gloss says it is of ("a single
serving of a beverage", "a small drink", "the customary or habitual hour for eating lunch").  A measure of time
(:data:`htask.agent.senses.TIME_ROOTS`: *Thursday*, a week) is not read so: it dates the remark, and its gloss
counts ("the fifth day of the week", where *fifth* is first a quantity of liquor)."""
GLOSS_DEPTH = 2
"""How many glosses deep a quantity is read: a sip is "a small drink", a drink "a single serving of a beverage"."""
KIND_VERBS = ((DRINK, "drink.v.01"), (EAT, "eat.v.01"))
NOUN_DEPTH = 2
"""A noun's first senses, as :mod:`htask.agent.evidence` reads names: "bite" is a wound before it is a morsel."""
VERB_DEPTH = 3
"""A verb's first senses, as :mod:`htask.agent.bodily` reads states: *nibble* eats in its third."""


def synset_kind(name: str) -> str | None:
    """The kind of consumption a noun or verb synset is (``drink``, ``eat``), or None.

    A quantity or an act of consuming (:data:`GLOSSED`) is of the one kind its
    gloss's nouns name: *drink* is first "a single serving of a beverage",
    *bite* "a small amount of solid food", *sip* "a small drink"; "a quantity
    of food or drink" is of neither alone.
    """
    return _kind(name, GLOSS_DEPTH)


@lru_cache(maxsize=8192)
def _kind(name: str, depth: int) -> str | None:
    closure = hypernym_closure(name)
    roots = KIND_NOUNS if ".n." in name else KIND_VERBS
    kind = next((kind for kind, root in roots if root in closure), None)
    if kind is None and depth > 0 and any(root in closure for root in GLOSSED) and not any(
            root in closure for root in TIME_ROOTS):
        # The gloss's own words first ("a single serving of a beverage"), their glosses only when those name no kind.
        for level in range(depth):
            kinds = _gloss_noun_kinds(name, level)
            if kinds:
                return next(iter(kinds)) if len(kinds) == 1 else None
    return kind


def _gloss_noun_kinds(name: str, depth: int) -> set[str]:
    """The kinds of the first noun sense of each word of the synset's gloss, reading ``depth`` glosses further."""
    kinds: set[str] = set()
    for word in gloss_words(name):
        senses = first_senses(word, "n", 1)
        kind = _kind(senses[0], depth) if senses else None
        if kind is not None:
            kinds.add(kind)
    return kinds


def _first_kinds(word: str, pos: str, depth: int) -> set[str]:
    # A noun is read by its usual senses ("hand me that screwdriver" is no cocktail); a verb by its first ones:
    # a verb's senses are finer and its counts sparser ("devour", tagged once as "destroy completely", eats only
    # in its untagged third and fourth).
    senses = usual_senses(word, pos, depth) if pos == "n" else first_senses(word, pos, depth)
    kinds = (synset_kind(s) for s in senses)
    return {k for k in kinds if k}


@lru_cache(maxsize=1024)
def _gloss_kinds(name: str) -> frozenset[str]:
    """The kinds a drive's gloss names: each gloss word read by its first noun and first verb sense."""
    return frozenset(k for w in gloss_words(name) for k in _first_kinds(w, "n", 1) | _first_kinds(w, "v", 1))


@lru_cache(maxsize=8192)
def word_kinds(lemma: str, pos: str) -> frozenset[str]:
    """The kinds of consumption the word ``lemma`` in part of speech ``pos`` is about (see the module docstring)."""
    kinds: set[str] = set()
    if pos == "n":
        kinds |= _first_kinds(lemma, "n", NOUN_DEPTH)
    elif pos == "v":
        kinds |= _first_kinds(lemma, "v", VERB_DEPTH)
    for drive in state_synsets(lemma, pos) & bodily_synsets():
        kinds |= _gloss_kinds(drive)
    return frozenset(kinds)


@lru_cache(maxsize=64)  # the evidence and the proposal's swap both ask, once each per remark
def remark_kinds(analysis: Analysis) -> frozenset[str]:
    """The kinds of consumption the remark's content words are about, as something wanted.

    In a contrast only the words of its point are read (:func:`contrast_start`): "I'm not peckish at all,
    just chilled to the bone" sets the eating aside, and is not about it as a lack either.  The words no
    negation covers say it ("I'm not thirsty, just really
    hungry"); when all are covered, the covered ones do, for a lack is about
    what is lacking ("I never got lunch"), unless a present *do* negates a verb, a habit ("I don't drink");
    what a negated *to* forbids ("I'm not
    to eat anything") is neither.  A meal after a temporal
    preposition names a time, not a want ("nothing to drink since
    breakfast"); a drive towards a thing that is not eaten or drunk is no
    hunger (:func:`drives_towards_another_thing`).  What the speaker narrates having just consumed
    (:func:`consumed`) is no longer wanted: "I had lunch already, but I'm
    dying for a cuppa" is about drinking.
    """
    clause_of = clauses(analysis.tokens)
    forbidden = _forbidden(analysis.tokens, clause_of)
    free: set[str] = set()
    covered: set[str] = set()
    start = contrast_start(analysis)
    for word, index in zip(analysis.words, analysis.word_positions()):
        if index is not None and index < start:
            continue
        if index is not None and (_names_a_time(analysis.tokens, index) or index in forbidden
                                  or drives_towards_another_thing(analysis, word.pos, index)):
            continue
        negated = index is not None and in_negation_scope(analysis.tokens, index, clause_of)
        if negated and word.pos == "v" and _refused_by_habit(analysis.tokens, index):
            continue
        (covered if negated else free).update(word_kinds(word.lemma, word.pos))
    return frozenset((free or covered) - consumed(analysis))


PRESENT_DO = frozenset({"do", "does"})


def _refused_by_habit(tokens: Sequence[Token], index: int) -> bool:
    """Whether the verb at ``index`` is negated by a present *do* ("I don't drink", "she doesn't eat meat"): a
    habit, which lacks nothing, where "I didn't get lunch" and "I haven't eaten" state a lack."""
    j = before_adverbs(tokens, index, NEGATORS)
    return j > 0 and tokens[j].text.lower() in NEGATORS and tokens[j - 1].text.lower() in PRESENT_DO


FORBIDDING = frozenset({"not", "never"})
"""Negators that, before *to*, forbid what follows ("not to eat"); "nothing to eat" is a lack."""


def _forbidden(tokens: Sequence[Token], clause_of: Sequence[int]) -> set[int]:
    """Token indices after *not to* / *never to* in its clause: "I'm not to eat or drink anything" and "trying
    not to snack" forbid the eating, which is neither wanted nor lacked ("nothing to eat" lacks it)."""
    out: set[int] = set()
    for i in range(len(tokens) - 1):
        if tokens[i].text.lower() in FORBIDDING and tokens[i + 1].text.lower() == "to":
            out |= {j for j in range(i + 2, len(tokens)) if clause_of[j] == clause_of[i]}
    return out


TEMPORAL_PREPOSITIONS = frozenset({"since", "before", "after", "until", "till"})
"""Prepositions after which a meal names a time ("nothing to drink since breakfast"), not something wanted."""


def _names_a_time(tokens: Sequence[Token], index: int) -> bool:
    """Whether the noun at ``index`` follows a temporal preposition (a determiner or adjective between)."""
    j = index - 1
    while j >= 0 and tokens[j].tag.startswith(("DT", "JJ", "PRP$")):
        j -= 1
    return j >= 0 and tokens[index].tag.startswith("NN") and tokens[j].text.lower() in TEMPORAL_PREPOSITIONS


@lru_cache(maxsize=64)
def skill_kind(skill: str) -> str | None:
    """The kind of the skill id's first noun sense: tea is drunk, a sandwich eaten; None when WordNet lacks the id."""
    senses = first_senses(skill, "n", 1)
    return synset_kind(senses[0]) if senses else None


def serving_skill(kinds: frozenset[str], proposed: str | None, skills: Iterable[str],
                  scores: Mapping[str, float]) -> str | None:
    """The skill to propose instead of ``proposed`` when the remark is about one kind that it does not serve.

    None when the remark is about no kind or both, when ``proposed`` serves
    the kind or has no kind itself, or when no skill in ``skills`` serves it;
    otherwise the best-scoring skill that does (ties by id).
    """
    if len(kinds) != 1 or proposed is None:
        return None
    own = skill_kind(proposed)
    (kind,) = kinds
    if own is None or own == kind:
        return None
    serving = [s for s in skills if skill_kind(s) == kind]
    if not serving:
        return None
    return min(serving, key=lambda s: (-scores.get(s, 0.0), s))


PAST_TAGS = frozenset({"VBD", "VBN"})
CONSUMING = "consume.v.02"
"""WordNet's "serve oneself to, or consume regularly": its lemmas (have, take ...) consume what follows them."""
NEGATIVE_OBJECTS = frozenset({"nothing", "none", "no"})


@lru_cache(maxsize=1)
def _consuming_verbs() -> frozenset[str]:
    from htask.ontology.lexicon import wordnet

    return frozenset(lemma.name() for lemma in wordnet().synset(CONSUMING).lemmas())


def _verb_lemma(text: str) -> str:
    from htask.ontology.analysis import Morphology

    return Morphology().lemma(text, "v")


@lru_cache(maxsize=64)  # remark_kinds and the evidence both ask
def consumed(analysis: Analysis) -> frozenset[str]:
    """The kinds the speaker narrates having eaten or drunk - the opposite of a need for them.

    A past or perfect verb of eating or drinking ("I already ate"), or a verb
    of consuming (``consume.v.02``'s lemmas: *have*, *take* ...) with a food or
    drink after it in its clause ("I just had a huge lunch"), that no negation
    covers: "I haven't eaten" and "I've eaten nothing" state the lack, and so does a consumption that
    *only* or *all* restricts ("all I've had is a packet of crisps").  "I had
    lunch already, but I'm dying for a cuppa" has eaten, and is about drinking.
    Being back from a meal ("back from lunch") has eaten it too.
    """
    tokens = analysis.tokens
    clause_of = clauses(tokens)
    kinds: set[str] = set()
    for i, token in enumerate(tokens):
        if token.tag not in PAST_TAGS or in_negation_scope(tokens, i, clause_of):
            continue
        following = [j for j in range(i + 1, len(tokens)) if clause_of[j] == clause_of[i]]
        if following and tokens[following[0]].text.lower() in NEGATIVE_OBJECTS or _restricted(tokens, i, clause_of):
            continue
        lemma = _verb_lemma(token.text.lower())
        kinds |= _first_kinds(lemma, "v", VERB_DEPTH)
        if lemma in _consuming_verbs():
            for j in following:
                if tokens[j].tag.startswith("NN"):
                    kinds |= _had_kinds(tokens[j].text.lower())
    if _states_satiety(tokens, clause_of):
        kinds |= {EAT, DRINK}  # full.s.03: "filled to satisfaction with food or drink"
    return frozenset(kinds | _back_from_a_meal(tokens, clause_of))


NOURISHED = "nourished.a.01"
"""WordNet's "being provided with adequate nourishment", the opposite of *starved*; *full* and *replete* in their
sense "filled to satisfaction with food or drink" are its satellites."""
FULL = "full.a.01"
"""WordNet's "containing as much or as many as is possible or normal", whose satellite *stuffed* is "crammed with
food"."""


@lru_cache(maxsize=1024)
def is_satiety_adjective(word: str) -> bool:
    """Whether one of the adjective's senses is :data:`NOURISHED` or a satellite of it (*full*, *replete*,
    *well-fed*), or a satellite of :data:`FULL` whose gloss names something eaten or drunk by its first sense
    (*stuffed*: "crammed with food", and *egg-filled*; the others are full of gas, money, water ...)."""
    from htask.ontology.lexicon import wordnet

    for sense in wordnet().synsets(word, pos="a"):
        heads = {h.name() for h in sense.similar_tos()}
        if sense.name() == NOURISHED or NOURISHED in heads:
            return True
        if FULL in heads and any(_first_kinds(w, "n", 1) for w in gloss_words(sense.name())):
            return True
    return False


def _states_satiety(tokens: Sequence[Token], clause_of: Sequence[int]) -> bool:
    """Whether the speaker says they are full: "I'm full", "We're full up, thanks" - as much a meal just had
    as "I just ate".  The adjective (:func:`is_satiety_adjective`) has *I* or *we* before it in its clause, no
    negation over it, and no *of* after it ("I'm full of energy", "my throat is full of dust" are full of
    other things)."""
    for i, token in enumerate(tokens):
        if not token.tag.startswith("JJ") or not is_satiety_adjective(token.text.lower()):
            continue
        if i + 1 < len(tokens) and tokens[i + 1].text.lower() == "of" or in_negation_scope(tokens, i, clause_of):
            continue
        if any(tokens[j].text.lower() in SPEAKER_SUBJECTS and clause_of[j] == clause_of[i] for j in range(i)):
            return True
    return False


SOLID_FOOD = "food.n.02"
"""WordNet's "any solid substance (as opposed to liquid) that is used as a source of nourishment", where the meat
of fish and lamb is filed: the only food root of a pie, an apple, a roast or a granola bar, which are no kind of
food.n.01 (a nutrient)."""


def _had_kinds(noun: str) -> set[str]:
    """The kinds of what a verb of consuming took: a food or drink by :func:`word_kinds`, or a solid food.

    Solid food counts only here, once a verb of consuming has said the thing was had ("I had a pie"): as a
    remark's subject it is as often grown, sold or cooked ("water the tomatoes", "a recipe for apple pie"),
    which no skill serves, so :func:`remark_kinds` does not read it."""
    kinds = _first_kinds(noun, "n", NOUN_DEPTH)
    if not kinds and is_kind_of(noun, "n", NOUN_DEPTH, SOLID_FOOD):
        kinds = {EAT}
    return kinds


RESTRICTING = frozenset({"only", "all"})
"""Focus words that make what was consumed all there was: "all I've had is a packet of crisps", "the only thing
I've eaten is a mint", "I've only had a coffee" state too little, not a meal."""
RESTRICTING_SPAN = 4


def _restricted(tokens: Sequence[Token], index: int, clause_of: Sequence[int]) -> bool:
    """Whether a :data:`RESTRICTING` word stands in the few tokens before the verb at ``index``, in its clause."""
    return any(tokens[j].text.lower() in RESTRICTING and clause_of[j] == clause_of[index]
               for j in range(max(0, index - RESTRICTING_SPAN), index))


def _back_from_a_meal(tokens: Sequence[Token], clause_of: Sequence[int]) -> set[str]:
    """The kinds of a meal the speaker is *back from* ("We just got back from a huge dinner out", "I'm back
    from lunch"): coming back from it, they have had it.  Determiners and adjectives may stand between."""
    kinds: set[str] = set()
    for i in range(len(tokens) - 2):
        if tokens[i].text.lower() != "back" or tokens[i + 1].text.lower() != "from" or \
                in_negation_scope(tokens, i, clause_of):
            continue
        j = i + 2
        while j < len(tokens) and tokens[j].tag.startswith(("DT", "JJ", "PRP$")):
            j += 1
        while j + 1 < len(tokens) and tokens[j].tag.startswith("NN") and tokens[j + 1].tag.startswith("NN"):
            j += 1  # the noun phrase's head is its last noun: "a birthday lunch"
        if j < len(tokens) and tokens[j].tag.startswith("NN"):
            kinds |= _first_kinds(tokens[j].text.lower(), "n", NOUN_DEPTH)
    return kinds


def is_consuming_verb(lemma: str) -> bool:
    """Whether the verb eats, drinks or consumes: a kind of ``eat.v.01`` or ``drink.v.01``, or a lemma of ``consume.v.02``."""
    return bool(_first_kinds(lemma, "v", VERB_DEPTH)) or lemma in _consuming_verbs()


def declines_to_consume(analysis: Analysis) -> bool:
    """Whether the speaker says they will not or could not eat or drink: "I couldn't eat another bite", "I won't
    have anything".

    A modal, then a negation, then a verb of eating, drinking or consuming
    (``consume.v.02``'s lemmas) in the same clause: a refusal, as "No,
    thanks" is.  Without the modal it is a lack ("I haven't eaten") or a
    habit ("I don't drink coffee"), which other features weigh.
    """
    tokens = analysis.tokens
    clause_of = clauses(tokens)
    for i, token in enumerate(tokens):
        if token.text.lower() not in NEGATORS or i == 0 or tokens[i - 1].tag != "MD":
            continue
        for j in range(i + 1, len(tokens)):
            if clause_of[j] != clause_of[i]:
                break
            if tokens[j].tag.startswith("VB"):
                if is_consuming_verb(_verb_lemma(tokens[j].text.lower())):
                    return True
                break
    return False


def describes_a_consumable(analysis: Analysis, pos: str, at: int | None) -> bool:
    """Whether the adjective at token ``at`` stands right before a food or a drink: "cold drinks" says what the
    drinks are like, not what the speaker needs or feels."""
    from htask.ontology.analysis import Morphology

    tokens = analysis.tokens
    if pos != "a" or at is None or at + 1 >= len(tokens) or not tokens[at + 1].tag.startswith("NN"):
        return False
    noun = tokens[at + 1].text.lower()
    return bool(word_kinds(Morphology().lemma(noun, "n"), "n"))


OBJECT_SKIPPED_TAGS = ("DT", "PRP$", "JJ", "CD", "RB")
"""Tags between a preposition and the head noun of its object: determiners, possessives, adjectives, numbers."""


def drives_towards_another_thing(analysis: Analysis, pos: str, at: int | None) -> bool:
    """Whether the word at token ``at`` names a drive (:func:`htask.agent.bodily.is_drive`) whose *for* object
    is nothing eaten or drunk: "hungry for success", "starving for attention" speak of ambition, not of a
    body that needs food.  A drive with no *for* object, or one towards a food ("hungry for a sandwich"), is
    left alone.  The object is every noun up to the end of its phrase, *of* included ("a bowl of soup")."""
    tokens = analysis.tokens
    if at is None or pos not in ("a", "v") or at + 1 >= len(tokens) or tokens[at + 1].text.lower() != "for":
        return False
    from htask.ontology.analysis import Morphology

    morph = Morphology()
    if not is_drive(morph.lemma(tokens[at].text.lower(), pos), pos):
        return False
    nouns = []
    for token in tokens[at + 2:]:
        if token.tag.startswith("NN"):
            nouns.append(morph.singular(token.text.lower()))
        elif not (token.tag.startswith(OBJECT_SKIPPED_TAGS) or token.text.lower() == "of"):
            break
    return bool(nouns) and not any(word_kinds(noun, "n") for noun in nouns)
