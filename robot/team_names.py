"""What the robots of a team are called: one table for the scripted fake team and the simulated Baxter.

Why one: the executor's events, the stage display and ``--json`` name robots,
and a run on the fake team should read like the same run in the physics.
Two robots are Baxter's arms, ``left`` and ``right``; a one-robot team is the
whole Baxter, :data:`ONE_ROBOT`, which may use either arm for each action
(the sim reports which as ``arm``).
"""

from __future__ import annotations

ONE_ROBOT = "baxter"
ARMS = ("left", "right")


def robot_names(count: int) -> tuple[str, ...]:
    """``("baxter",)`` for one robot, ``("left", "right")`` for two (Baxter's arms), then ``robot3``..."""
    if count < 1:
        raise ValueError("a team needs at least one robot")
    if count == 1:
        return (ONE_ROBOT,)
    return ARMS + tuple(f"robot{i}" for i in range(3, count + 1))
