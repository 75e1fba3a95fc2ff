"""``htask chat``: the dialogue state machine (scripted agent) and the command with lines piped in."""

from __future__ import annotations

import io
import json
from types import SimpleNamespace

import pytest

from htask.agent import dispatch
from htask.agent.conversation import ASKING, CONFIRMING, IDLE, Conversation, match_skills, words_of
from htask.agent import policy
from htask.recipes.loader import load_builtin_recipes
from htask.recipes.scene import resolve_scene

RECIPES = load_builtin_recipes()
TABLE_1 = resolve_scene("table-1")


def decision(kind: str, skill: str | None = None, candidates: tuple[str, ...] = ("tea", "sandwich"),
             missing: tuple = ()) -> policy.Decision:
    return policy.Decision(kind, skill if kind == policy.ACT else None, skill, candidates, {}, None, missing)


class ScriptedAgent:
    """Answers each request from a table; records what it was asked to perform."""

    def __init__(self, table: dict[str, policy.Decision], feeling: str | None = None) -> None:
        self.table = table
        self.feeling = feeling
        self.performed: list[str] = []
        self.recipes = RECIPES

    def consider(self, text: str):
        choice = SimpleNamespace(chosen_object=None)
        return SimpleNamespace(decision=self.table.get(text, decision(policy.ASK_NOTHING)), feeling=self.feeling,
                               understanding=SimpleNamespace(choice=choice))

    def respond(self, decided) -> dispatch.Response:
        return dispatch.respond(decided.decision, RECIPES, TABLE_1, decided.feeling, None)

    def decide_skill(self, skill: str) -> policy.Decision:
        return policy.decide_skill(skill, TABLE_1, RECIPES)  # coffee: missing on table-1

    def lemmas(self, text: str) -> list[str]:
        return words_of(text) + [w[:-2] for w in words_of(text) if w.endswith("es")]

    def perform(self, skill: str, feeling, obj):
        self.performed.append(skill)
        return SimpleNamespace(success=True, to_json=lambda: {"skill": skill, "success": True})


def texts(replies) -> list[str]:
    return [r.text for r in replies]


def assert_names_each_once(question: str) -> None:
    """The open question names tea and the sandwich once each, in the recipes' words, the shared verb once."""
    assert question.startswith("I'm not sure what you would like. Should I make ") and question.endswith("?")
    assert question.count("tea") == 1 and question.count("a sandwich") == 1 and question.count("make") == 1
    assert "(" not in question


def test_vague_request_asks_then_an_answer_acts() -> None:
    agent = ScriptedAgent({}, feeling="peckish")
    talk = Conversation(agent)
    question = talk.hear("I fancy something")
    assert talk.state == ASKING and question[0].kind == "question"
    assert_names_each_once(question[0].text)
    answer = talk.hear("tea, please")
    assert [r.kind for r in answer] == ["accept", "done"]
    assert answer[0].text == "You sound peckish. I'll make you a cup of tea."
    assert answer[1].text == "Your tea is ready."
    assert agent.performed == ["tea"] and talk.state == IDLE


def test_answers_name_a_skill_by_name_or_object() -> None:
    for answer, skill in [("the sandwich", "sandwich"), ("Sandwiches!", "sandwich"), ("some bread", "sandwich"),
                          ("a cup of tea", "tea"), ("sugar", "tea")]:
        agent = ScriptedAgent({})
        talk = Conversation(agent)
        talk.hear("hmm")
        talk.hear(answer)
        assert agent.performed == [skill], answer


def test_no_never_mind_cancels() -> None:
    agent = ScriptedAgent({})
    talk = Conversation(agent)
    talk.hear("hmm")
    out = talk.hear("no, never mind")
    assert texts(out) == ["All right, never mind."] and talk.state == IDLE and agent.performed == []


def test_yes_answers_a_single_candidate_question() -> None:
    agent = ScriptedAgent({"odd": decision(policy.ASK_LOW, "tea", ("tea",))})
    talk = Conversation(agent)
    assert talk.hear("odd")[0].text == "I'm not sure I understood. Would you like me to make tea?"
    talk.hear("yes")
    assert agent.performed == ["tea"]


def test_an_unrelated_answer_is_a_new_request() -> None:
    agent = ScriptedAgent({"I want a sandwich": decision(policy.ACT, "sandwich", ("sandwich",))})
    talk = Conversation(agent)
    talk.hear("hmm")
    talk.hear("I want a sandwich")
    assert agent.performed == ["sandwich"]


def test_confirm_asks_before_acting() -> None:
    agent = ScriptedAgent({"I am thirsty": decision(policy.ACT, "tea", ("tea",))}, feeling="thirsty")
    talk = Conversation(agent, confirm=True)
    offer = talk.hear("I am thirsty")
    assert talk.state == CONFIRMING and agent.performed == []
    assert offer[0].text == "You sound thirsty. I'll make you a cup of tea. Shall I go ahead? (yes/no)"
    talk.hear("yes please")
    assert agent.performed == ["tea"]
    talk.hear("I am thirsty")
    assert texts(talk.hear("no"))[0] == "All right, I won't make tea."
    assert agent.performed == ["tea"] and talk.state == IDLE


def test_missing_objects_are_reported_not_started() -> None:
    agent = ScriptedAgent({"coffee please": decision(policy.MISSING, "coffee", (), (("Mug", "mug"),))})
    out = Conversation(agent).hear("coffee please")
    assert out[0].kind == "missing" and "any mug, coffee and milk" in out[0].text and agent.performed == []


def test_several_requests_and_goodbye() -> None:
    agent = ScriptedAgent({"a": decision(policy.ACT, "tea", ("tea",)), "b": decision(policy.ACT, "sandwich", ("sandwich",))})
    talk = Conversation(agent)
    for line in ["a", "", "b", "bye", "a"]:
        if not talk.finished:
            talk.hear(line)
    assert agent.performed == ["tea", "sandwich"] and talk.finished


def test_match_skills_uses_ids_names_and_categories() -> None:
    assert match_skills(["tea"], ("tea", "sandwich"), RECIPES) == ["tea"]
    assert match_skills(["lettuce"], ("tea", "sandwich"), RECIPES) == ["sandwich"]
    assert match_skills(["bicycle"], ("tea", "sandwich"), RECIPES) == []
    assert match_skills(["coffee"], ("tea",), RECIPES) == []  # not a candidate


# --------------------------------------------------------------------------- the command


@pytest.fixture
def chat(cli, request, monkeypatch):
    from _store_access import store_location

    location = store_location(request, "wordnet")

    def run(lines: list[str], *options: str):
        monkeypatch.setattr("sys.stdin", io.StringIO("".join(line + "\n" for line in lines)))
        return cli("chat", "--robot", "none", "--store", location, *options)

    return run


def robot_lines(stdout: str) -> list[str]:
    return [line[len("robot> "):] for line in stdout.splitlines() if line.startswith("robot> ")]


@pytest.mark.slow
def test_chat_asks_then_acts_on_the_answer(chat) -> None:
    result = chat(["Oh.", "tea, please"])  # "Oh." has no noun, verb or adjective to go on
    assert result.code == 0, result.stderr
    said = robot_lines(result.stdout)
    assert len(said) == 2
    assert_names_each_once(said[0])
    assert said[1] == "I'll make you a cup of tea."
    assert "you> " not in result.stderr + result.stdout  # piped in: no prompts (they are for a terminal)


@pytest.mark.slow
def test_chat_never_mind_then_two_requests(chat) -> None:
    result = chat(["Oh.", "no, never mind", "Oh.", "the sandwich", "Oh.", "tea, please"])
    assert result.code == 0, result.stderr
    said = robot_lines(result.stdout)
    assert said[1] == "All right, never mind."
    assert said[3] == "I'll make you a sandwich." and said[5] == "I'll make you a cup of tea."


@pytest.mark.slow
def test_chat_confirm_and_json(chat) -> None:
    result = chat(["Oh.", "the sandwich", "yes", "Oh.", "tea", "no"], "--confirm", "--json")
    assert result.code == 0, result.stderr
    lines = [json.loads(line) for line in result.stdout.splitlines()]  # JSON Lines: one per turn
    session, turns = lines[0], lines[1:]
    kinds = [[r["kind"] for r in turn["replies"]] for turn in turns]
    assert kinds == [["question"], ["confirm"], ["accept"], ["question"], ["confirm"], ["cancel"]]
    assert turns[2]["replies"][0]["skill"] == "sandwich"
    assert session["kind"] == "session" and session["confirm"] is True


@pytest.mark.slow
def test_chat_acts_on_a_clear_request(chat) -> None:
    result = chat(["I want to make a sandwich"])
    assert result.code == 0, result.stderr
    # WordNet alone: the calibrated model acts or, less sure, offers the sandwich - never another skill, never asks
    assert robot_lines(result.stdout) in (["I'll make you a sandwich."], ["Shall I make you a sandwich?"])


# --------------------------------------------------------------------------- issue 11: offers and declines


def test_an_offer_waits_for_yes() -> None:
    agent = ScriptedAgent({"It is chilly": decision(policy.OFFER, "tea", ("tea",))}, feeling="chilly")
    talk = Conversation(agent)
    offer = talk.hear("It is chilly")
    assert talk.state == CONFIRMING and [r.kind for r in offer] == ["offer"]
    assert offer[0].text == "You sound chilly. Shall I make you a cup of tea?"
    assert agent.performed == []
    assert [r.kind for r in talk.hear("yes please")] == ["accept", "done"]
    assert agent.performed == ["tea"] and talk.state == IDLE


def test_an_offer_declined_starts_nothing() -> None:
    agent = ScriptedAgent({"It is chilly": decision(policy.OFFER, "tea", ("tea",))})
    talk = Conversation(agent)
    talk.hear("It is chilly")
    assert [r.kind for r in talk.hear("no thanks")] == ["cancel"]
    assert agent.performed == [] and talk.state == IDLE


def test_something_else_asks_about_the_other_skills() -> None:
    agent = ScriptedAgent({"It is chilly": decision(policy.OFFER, "tea", ("tea",))})
    talk = Conversation(agent)
    talk.hear("It is chilly")
    other = talk.hear("something else")
    assert talk.state == ASKING and other[0].kind == "question"
    assert "sandwich" in other[0].text and "tea" not in other[0].text.replace("a cup of tea", "")
    assert [r.kind for r in talk.hear("yes")] == ["accept", "done"]
    assert agent.performed == ["sandwich"]


def test_a_request_no_skill_does_is_declined_with_what_the_robot_can_do() -> None:
    agent = ScriptedAgent({"Mow the lawn": decision(policy.DECLINE)})
    talk = Conversation(agent)
    said = talk.hear("Mow the lawn")
    assert [r.kind for r in said] == ["decline"] and talk.state == IDLE
    assert "make tea" in said[0].text and "make a sandwich" in said[0].text


def test_the_open_question_names_each_candidate_once_in_the_recipes_words() -> None:
    from types import SimpleNamespace

    from htask.agent.replies import question
    from htask.recipes.loader import load_builtin_recipes

    recipes = load_builtin_recipes()
    text = question([recipes["sandwich"], recipes["tea"]])
    assert text == "I'm not sure what you would like. Should I make a sandwich or tea?"
    salad = SimpleNamespace(name="Assemble a salad", skill="salad", replies={})
    assert question([recipes["tea"], salad]).endswith("Should I make tea or assemble a salad?")
    assert question([recipes["coffee"], recipes["sandwich"], recipes["tea"]]).endswith(
        "Should I make coffee, a sandwich or tea?")
