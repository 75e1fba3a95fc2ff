"""The executor's port: the contract between the task tree and whatever moves objects.

It lives in ``recipes/`` because the executor owns it; ``robot/`` implements it
(the scripted fake team and the PyBullet Baxter), so dependencies run one way:
``recipes`` never imports ``robot``.

The activation-spreading executor never knows whether a scripted fake robot or
the PyBullet Baxter does the work.  It sees a :class:`RobotTeam`: a set of named
robots (Baxter's two arms are two robots) sharing one clock.  The executor asks
each robot what an action would cost, starts actions on free robots, and calls
:meth:`RobotTeam.advance` until running actions finish.  Time is the team's
simulated clock, never wall time.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

INFEASIBLE = float("inf")
"""Cost meaning "this robot cannot do this action at all" (OR skips it)."""


@dataclass(frozen=True)
class PickAndPlace:
    """One leaf of a task tree: move ``obj`` to ``destination``.

    ``obj`` is an instance name from the recipe (``Cup``, ``Bread1``); the robot
    finds it in the world by its tag, never by this name alone.  ``destination``
    is a named place in the scene (``serving_area``) or another instance name
    (place on top of it, or pour into it).  ``variant`` is ``place`` or ``pour``.
    """

    node_id: str
    obj: str
    category: str
    destination: str
    variant: str = "place"


@dataclass
class ActionOutcome:
    """How an action ended.  ``failure`` is a typed kind (``unreachable``, ...) or None."""

    success: bool
    duration_s: float
    failure: str | None = None
    message: str = ""
    details: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Finished:
    """An action that ended during :meth:`RobotTeam.advance`."""

    robot: str
    action: PickAndPlace
    start_s: float
    end_s: float
    outcome: ActionOutcome


@runtime_checkable
class RobotTeam(Protocol):
    """Robots sharing one world and one clock."""

    @property
    def robots(self) -> tuple[str, ...]:
        """Names of the robots, e.g. ``("left", "right")``."""
        ...

    @property
    def now_s(self) -> float:
        """The team's clock in simulated seconds."""
        ...

    def estimate_cost(self, robot: str, action: PickAndPlace) -> float:
        """Expected duration in seconds, or :data:`INFEASIBLE`.  Must not move anything."""
        ...

    def begin(self, robot: str, action: PickAndPlace) -> None:
        """Start ``action`` on the free robot ``robot``."""
        ...

    def busy(self, robot: str) -> bool:
        """Whether ``robot`` is running an action."""
        ...

    def advance(self) -> list[Finished]:
        """Run the world until at least one running action ends; return those that ended."""
        ...
