"""Faults injected into a simulated run at set times: someone moves an object, or takes it away.

Why: the dynamic environment the task tree must cope with (an object pushed
during the approach, an ingredient taken mid-skill) has to be reproducible
from the command line, for tests and for people::

    htask run tea --scene table-1 --perturb "Cup:+0.05,0@1.3s"   # Cup 5 cm along +x at t = 1.3 s
    htask run sandwich --seed 3 --remove "Meat@5s"               # Meat gone at t = 5 s

A fault fires at the first physics step at or after its time (simulated
seconds from the start of the run).  Moving teleports the object by (dx, dy)
on the table, keeping its height and yaw; removing takes its body out of the
world (a held object is let go first).  Neither raises into the run: an arm
that then cannot see or hold the object fails typed (``not_found``,
``slipped``), and the task tree reacts.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

from htask.core.errors import UsageError

if TYPE_CHECKING:
    from htask.robot.world import World

_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)"
_PERTURB = re.compile(rf"^\s*([^:@\s]+)\s*:\s*({_NUMBER})\s*,\s*({_NUMBER})\s*@\s*({_NUMBER})\s*s?\s*$")
_REMOVE = re.compile(rf"^\s*([^:@\s]+)\s*@\s*({_NUMBER})\s*s?\s*$")


@dataclass(frozen=True)
class Fault:
    """One scheduled change of the world: ``kind`` "move" (by ``dx``, ``dy`` m) or "remove"."""

    kind: str
    instance: str
    at_s: float
    dx: float = 0.0
    dy: float = 0.0

    def describe(self) -> str:
        if self.kind == "move":
            return f"{self.instance} moved by ({self.dx:+.3f}, {self.dy:+.3f}) m at {self.at_s:g} s"
        return f"{self.instance} removed at {self.at_s:g} s"


def parse_perturb(text: str) -> Fault:
    """``NAME:DX,DY@Ts`` -> a move fault (UsageError with the expected form otherwise)."""
    match = _PERTURB.match(text)
    if match is None:
        raise UsageError(f"--perturb {text!r}: expected NAME:DX,DY@TIMEs, e.g. \"Cup:+0.05,0@1.3s\"")
    name, dx, dy, at = match.groups()
    return Fault("move", name, _time(at, "--perturb", text), float(dx), float(dy))


def parse_remove(text: str) -> Fault:
    """``NAME@Ts`` -> a remove fault."""
    match = _REMOVE.match(text)
    if match is None:
        raise UsageError(f"--remove {text!r}: expected NAME@TIMEs, e.g. \"Meat@5s\"")
    name, at = match.groups()
    return Fault("remove", name, _time(at, "--remove", text))


def _time(value: str, option: str, text: str) -> float:
    at = float(value)
    if at < 0:
        raise UsageError(f"{option} {text!r}: the time must not be negative")
    return at


def check_instances(faults: Sequence[Fault], instances: Sequence[str]) -> None:
    """Every fault names an object of the scene (one line naming the unknown one otherwise)."""
    from htask.core.sourcefile import did_you_mean

    for fault in faults:
        if fault.instance not in instances:
            raise UsageError(f"no object '{fault.instance}' in the scene{did_you_mean(fault.instance, instances)}")


class FaultSchedule:
    """The faults of one run, fired in time order by :meth:`fire` (called before every physics step)."""

    def __init__(self, faults: Sequence[Fault]) -> None:
        self.pending = sorted(faults, key=lambda f: f.at_s)
        self.fired: list[tuple[Fault, float]] = []

    def fire(self, world: "World", release_held=None) -> list[Fault]:
        """Apply every fault whose time has come; ``release_held(instance)`` lets go of a held object first."""
        now = world.sim_time_s
        done = []
        while self.pending and self.pending[0].at_s <= now + 1e-9:
            fault = self.pending.pop(0)
            if fault.instance in world.instances:
                if fault.kind == "move":
                    position, quat = world.oracle.object_pose(fault.instance)
                    yaw = world.client.getEulerFromQuaternion(quat.tolist())[2]
                    world.move_object(fault.instance, [position[0] + fault.dx, position[1] + fault.dy, position[2]],
                                      yaw)
                else:
                    if release_held is not None:
                        release_held(fault.instance)
                    world.remove_object(fault.instance)
            self.fired.append((fault, now))
            done.append(fault)
        return done
