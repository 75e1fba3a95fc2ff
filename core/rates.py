"""The one control rate: how often the simulated world steps and the arms take a new sample.

Physics steps at this rate, and the arm trajectories are sampled at it (one
sample per step, the arms driven kinematically along them), so step budgets,
settling times and finite-difference velocities all convert with this one
number instead of a bare 240 in each module.
"""

from __future__ import annotations

CONTROL_RATE_HZ = 240.0
"""Physics steps, and arm trajectory samples, per simulated second."""

STEPS_PER_SECOND = int(CONTROL_RATE_HZ)
"""The same rate as a whole number of steps, for step counts."""

TIME_STEP_S = 1.0 / CONTROL_RATE_HZ
"""One physics step in simulated seconds."""
