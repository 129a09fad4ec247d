"""Gain schedules (docs/schedule.md): the schedule file of `quell schedule -o` read back, the
scheduled controller at a point of the scheduling variables (the observer of the multilinearly
interpolated plant and gains; at a grid point that point's design) and the sampled schedule
that `quell codegen --schedule` generates.

    s = quell.schedule.read_schedule("arm.schedule.json")
    s.grid.variables, s.grid.values, s.grid.point(3)
    K = quell.schedule.scheduled_controller_at(s, [0.3, 0.1])   # continuous StateSpace
    d = quell.schedule.discretize_schedule(s, 1e-3)
    Kd = quell.schedule.discrete_controller_at(d, [0.3, 0.1])
"""

from __future__ import annotations

from ._quell import (
    DiscreteSchedule,
    ScheduledController,
    ScheduleGrid,
    discrete_controller_at,
    discretize_schedule,
    read_schedule,
    scheduled_controller_at,
)

__all__ = ["DiscreteSchedule", "ScheduleGrid", "ScheduledController", "discrete_controller_at",
           "discretize_schedule", "read_schedule", "scheduled_controller_at"]
