"""The MIP's fixed structure: footholds, which are in contact on each interval, step limits.

A plan of ``n_contacts`` contacts (the project's count, :func:`planner.plan_file.num_contacts`:
the 2 start contacts plus one per step) has N = n_contacts - 2 steps, the feet alternating from
``first_foot``. Footholds: 0 = the start contact of the first moving foot, 1 = that of the other
foot, 1 + j = step j (j = 1..N). Timing is the whole-sequence optimizer's
(:func:`planner.optimizer.schedule.build_schedule`): step j takes ``2 * steps_per_phase``
intervals of ``dt``, the first half with both feet down, the second with the moving foot in the
air; ``settle_steps`` intervals in the last stance follow, ending at rest.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from planner.errors import ConfigError
from planner.optimizer import OptimizerConfig
from planner.transitions.steps import StepSet


@dataclass(frozen=True)
class StepLimits:
    """The convex step set of the MIP, at zero relative yaw (from a :class:`StepSet`).

    Attributes:
        dx: (min, max) forward offset of the moving foot from the stance foot [m].
        dy: (min, max) lateral offset of a moving LEFT foot (mirrored for the right) [m].
        max_height: largest height difference of the feet [m].
        min_move: smallest forward advance of a foot over its previous hold [m] (consecutive
            stances must differ: the optimizer rejects a step in place).
    """

    dx: tuple[float, float]
    dy: tuple[float, float]
    max_height: float
    min_move: float

    @classmethod
    def of(cls, steps: StepSet, max_height: float, min_move: float) -> StepLimits:
        s = steps.steps_left
        if not np.any(np.abs(s[:, 2]) < 1e-9):
            raise ConfigError(
                f"step set {steps.name!r} has no zero-yaw step; the MIP keeps the feet's yaw fixed"
            )
        s = s[np.abs(s[:, 2]) < 1e-9]
        dx = (float(s[:, 0].min()), float(s[:, 0].max()))
        if dx[0] < 0:
            raise ConfigError(
                f"step set {steps.name!r}: the MIP needs forward steps (dx >= 0), got {dx[0]}"
            )
        return cls(dx, (float(s[:, 1].min()), float(s[:, 1].max())), max_height, min_move)

    def lateral(self, foot: str) -> tuple[float, float]:
        """(min, max) lateral offset [m] of ``foot`` moving, from the other foot."""
        lo, hi = self.dy
        return (lo, hi) if foot == "left_foot" else (-hi, -lo)


@dataclass
class Layout:
    """Footholds and contact timing of an N-step plan.

    Attributes:
        n_steps: N.
        feet: foot of each foothold (N + 2).
        mover: index of the foothold each step replaces, per step j = 1..N (``mover[j - 1]``).
        interval_holds: footholds in contact on each interval.
        knot_holds: footholds whose reach bounds the CoM at each knot (as the optimizer's
            ``knot_contacts``).
        box_knots: (knot, (hold_a, hold_b)) where the CoM box binds: the end of every step and
            the last knot, about the stance reached there.
        final: the two footholds of the last stance.
    """

    n_steps: int
    feet: list[str]
    mover: list[int]
    interval_holds: list[tuple[int, ...]] = field(default_factory=list)
    knot_holds: list[tuple[int, ...]] = field(default_factory=list)
    box_knots: list[tuple[int, tuple[int, int]]] = field(default_factory=list)
    final: tuple[int, int] = (0, 1)

    @property
    def n_intervals(self) -> int:
        return len(self.interval_holds)


def make_layout(n_steps: int, first_foot: str, config: OptimizerConfig) -> Layout:
    """The :class:`Layout` of ``n_steps`` alternating steps at ``config``'s timing."""
    other = "right_foot" if first_foot == "left_foot" else "left_foot"
    feet = [first_foot, other]
    current = {first_foot: 0, other: 1}
    lay = Layout(n_steps, feet, [])
    ends: list[tuple[int, tuple[int, int]]] = []
    steps = config.steps_per_phase
    for j in range(1, n_steps + 1):
        foot = first_foot if j % 2 == 1 else other
        stay = current[other if foot == first_foot else first_foot]
        lay.mover.append(current[foot])
        both = tuple(sorted((current[foot], stay)))
        lay.interval_holds += [both] * steps + [(stay,)] * steps
        feet.append(foot)
        current[foot] = 1 + j
        ends.append((len(lay.interval_holds), tuple(sorted((current[foot], stay)))))
    final = tuple(sorted(current.values()))
    lay.interval_holds += [final] * config.settle_steps
    n = lay.n_intervals
    if n == 0:
        raise ConfigError("the MIP needs at least one step or settle interval")
    lay.final = final
    lay.box_knots = [e for e in ends if config.box_every_transition or e[0] == n]
    if not lay.box_knots or lay.box_knots[-1][0] != n:
        lay.box_knots.append((n, final))
    knots: list[set[int]] = [set() for _ in range(n + 1)]
    for k in range(1, n + 1):
        knots[k].update(lay.interval_holds[k - 1])
        if k < n:
            knots[k].update(lay.interval_holds[k])
    for k, holds in ends:
        knots[k].update(holds)
    lay.knot_holds = [tuple(sorted(s)) for s in knots]
    return lay


def forward_bounds(
    lay: Layout, start_fwd: tuple[float, float], goal_fwd: tuple[float, float], lim: StepLimits
) -> np.ndarray:
    """(N + 2, 2) bounds of each foothold along the heading [m], by interval propagation.

    A foot lands between ``dx`` ahead of the other foot, so holds only move forward; the last
    stance's mean must lie in ``goal_fwd`` (min, max). Used to prune the regions each step may
    use and to size its big-M constants; an empty interval means the goal is out of reach.
    """
    n = lay.n_steps
    # step j lands from hold j (the other foot's latest) and replaces hold j - 1
    b = np.r_[[[start_fwd[0]] * 2, [start_fwd[1]] * 2], np.full((n, 2), [-np.inf, np.inf])]
    for j in range(1, n + 1):
        b[1 + j] = [b[j, 0] + lim.dx[0], b[j, 1] + lim.dx[1]]
        b[1 + j, 0] = max(b[1 + j, 0], b[j - 1, 0] + lim.min_move)
    if n >= 1:  # the last pair's mean is in the goal, its last foot leads
        a, c = lay.final
        b[c, 0] = max(b[c, 0], goal_fwd[0])
        b[a, 0] = max(b[a, 0], goal_fwd[0] - 0.5 * lim.dx[1])
        b[c, 1] = min(b[c, 1], goal_fwd[1] + 0.5 * lim.dx[1])
        for j in range(n, 0, -1):
            b[j, 0] = max(b[j, 0], b[1 + j, 0] - lim.dx[1])
            b[j, 1] = min(b[j, 1], b[1 + j, 1] - lim.dx[0])
            b[j - 1, 1] = min(b[j - 1, 1], b[1 + j, 1] - lim.min_move)
    return b
