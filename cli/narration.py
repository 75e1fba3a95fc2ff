"""What the robot is doing, in words, while a run is under way: "left arm: pouring Tea into Cup".

The executor's events say that node 0.1.0 of robot ``left`` went from pending
to running; a person watching wants the action behind it.  :class:`Narration`
follows the status events of one run and keeps each robot's current action;
:func:`activity_line` and :func:`action_words` are pure functions of that
state and the task tree, so the spinner (a terminal) and the line log (a pipe)
say the same thing, and tests can pin it without a simulator.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from htask.robot.team_names import ARMS

if TYPE_CHECKING:  # pragma: no cover
    from htask.recipes.tree import SkillTree


def robot_words(robot: str) -> str:
    """A robot as a person says it: Baxter's arms as "left arm", any other robot by its name."""
    return f"{robot} arm" if robot in ARMS else robot


def _place_words(destination: str, instances: frozenset[str]) -> str:
    """An instance keeps its name (Cup); a named place reads as words ("the serving area")."""
    return destination if destination in instances else "the " + destination.replace("_", " ")


def action_words(tree: SkillTree, node_id: str) -> str | None:
    """The action of leaf ``node_id`` as a phrase ("pouring Tea into Cup"), or None for a node without one."""
    try:
        node = tree.node(node_id)
    except KeyError:
        return None
    action = getattr(node, "action", None)
    if action is None:
        return None
    instances = frozenset(name for use in tree.objects for name in use.instances)
    where = _place_words(action.destination, instances)
    if action.variant == "pour":
        return f"pouring {action.obj} into {where}"
    return f"placing {action.obj} on {where}"


def activity_line(tree: SkillTree, doing: Mapping[str, str], time_s: float) -> str:
    """One line for every robot's current action at simulated time ``time_s``, or the skill's name when idle."""
    parts = [f"{robot_words(robot)}: {action_words(tree, node) or node}" for robot, node in sorted(doing.items())]
    return f"t = {time_s:5.1f} s  " + ("; ".join(parts) if parts else f"{tree.name.lower()}")


class Narration:
    """Follows a run's events; calls ``say`` with a new activity line whenever an action starts or ends.

    ``starts_only``: only when one starts (a log then has one line per action, not one per change).
    """

    def __init__(self, tree: SkillTree, say: Callable[[str], None], *, starts_only: bool = False) -> None:
        self.tree = tree
        self.say = say
        self.starts_only = starts_only
        self.doing: dict[str, str] = {}  # robot -> the leaf it is running

    def __call__(self, event: Any) -> None:
        data = event.to_dict() if hasattr(event, "to_dict") else dict(event)
        if data.get("field") != "status" or not data.get("robot"):
            return
        robot, node = str(data["robot"]), str(data["node"])
        time_s = float(data.get("time") or 0.0)
        if data.get("new") == "running":
            self.doing[robot] = node
            if self.starts_only:
                self.say(activity_line(self.tree, {robot: node}, time_s))
                return
        elif self.doing.get(robot) == node:
            del self.doing[robot]
            if self.starts_only:
                return
        else:
            return
        self.say(activity_line(self.tree, self.doing, time_s))
