"""Contact schedules: which contacts are active on each interval and constrained at each knot.

A schedule turns (stance, move) or a list of stances into per-interval / per-knot contact sets,
independently of the NLP, so the same data feed the solver, the result and the checker.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from planner.contact import Contact, Stance
from planner.errors import DyncontactError
from planner.robot import EFFECTORS, PALMS, Robot, check_effector

from .config import OptimizerConfig

#: A move: (end-effector, new contact) or (palm, None) to break that palm contact.
Move = tuple[str, Contact | None]


class OptimizerError(DyncontactError):
    """Invalid optimizer input (move, stance list) or solver setup."""


@dataclass
class Schedule:
    """Contacts over a horizon of N intervals (knots 0..N).

    Attributes:
        interval_contacts: N dicts effector -> Contact in contact during interval n.
        knot_contacts: N+1 dicts effector -> Contact whose reach bounds the CoM at knot n
            (contacts of the adjacent intervals and, at a transition end, the new stance).
        heading: (N+1,) mean-feet yaw [rad] at each knot (orients shoulders and the CoM box).
        box_center: (N+1, 3) centre of the CoM box [m] at each knot, NaN where unbounded.
        transition_starts: first knot of every transition (and of the settle phase, if any).
        final_rest: the CoM velocity is zero at the last knot.
    """

    interval_contacts: list[dict[str, Contact]]
    knot_contacts: list[dict[str, Contact]]
    heading: np.ndarray
    box_center: np.ndarray
    transition_starts: list[int]
    final_rest: bool

    @property
    def n_intervals(self) -> int:
        return len(self.interval_contacts)

    def masks(self) -> tuple[tuple[bool, ...], ...]:
        """Active-effector pattern per interval, in ``EFFECTORS`` order (the NLP structure)."""
        return tuple(tuple(e in c for e in EFFECTORS) for c in self.interval_contacts)


def apply_move(stance: Stance, move: Move) -> Stance:
    """Stance after ``move``; raises OptimizerError for an invalid move."""
    try:
        effector, contact = move
    except (TypeError, ValueError) as exc:
        raise OptimizerError(f"a move is (effector, Contact | None), got {move!r}") from exc
    check_effector(effector)
    if contact is None:
        if effector not in PALMS or effector not in stance:
            raise OptimizerError(f"cannot break {effector}: only palms in the stance can break")
        return stance.without(effector)
    if not isinstance(contact, Contact) or contact.effector != effector:
        raise OptimizerError(
            f"move of {effector} needs a Contact of that effector, got {contact!r}"
        )
    return stance.with_contact(contact)


def move_between(before: Stance, after: Stance) -> Move:
    """The single move turning ``before`` into ``after``; raises OptimizerError otherwise."""
    changed = []
    for e in EFFECTORS:
        a, b = before.get(e), after.get(e)
        if a is None and b is None:
            continue
        if a is None or b is None or not _same_pose(a, b):
            changed.append(e)
    if len(changed) != 1:
        raise OptimizerError(f"consecutive stances must differ by one move, got changes {changed}")
    e = changed[0]
    return e, after.get(e)


def _same_pose(a: Contact, b: Contact) -> bool:
    return bool(np.allclose(a.position, b.position) and np.allclose(a.rpy, b.rpy))


def _box_center(stance: Stance, robot: Robot) -> np.ndarray:
    return stance.feet_mean() + np.array([0.0, 0.0, robot.com_height])


def _transition_intervals(stance: Stance, move: Move, steps: int) -> list[dict[str, Contact]]:
    """Phase 1: the original stance; phase 2: the moving effector (if in contact) in the air."""
    effector = move[0]
    first = dict(stance.items())
    second = {e: c for e, c in stance.items() if e != effector}
    return [first] * steps + [second] * steps


def build_schedule(
    stances: Sequence[Stance], robot: Robot, config: OptimizerConfig, *, settle: bool
) -> Schedule:
    """Schedule of consecutive stances (one move apart), optionally with a final settle phase.

    Args:
        stances: S >= 1 stances; S - 1 transitions of ``config.transition_steps`` intervals.
        robot: robot model (CoM height for the box centre).
        config: optimizer configuration.
        settle: append ``config.settle_steps`` intervals in the last stance and end at rest.
    """
    if len(stances) < 1 or any(not isinstance(s, Stance) for s in stances):
        raise OptimizerError("stances must be a non-empty list of Stance objects")
    moves = [move_between(a, b) for a, b in itertools.pairwise(stances)]
    return _schedule(list(stances), moves, robot, config, settle)


def transition_schedule(
    stance: Stance, move: Move, robot: Robot, config: OptimizerConfig
) -> Schedule:
    """Schedule of one contact transition (no final rest constraint)."""
    if not isinstance(stance, Stance):
        raise OptimizerError(f"stance must be a Stance, got {type(stance).__name__}")
    return _schedule([stance, apply_move(stance, move)], [move], robot, config, False)


def _schedule(
    stances: list[Stance], moves: list[Move], robot: Robot, config: OptimizerConfig, settle: bool
) -> Schedule:
    """The schedule of ``stances`` joined by ``moves`` (one fewer), settled if ``settle``."""
    steps = config.steps_per_phase
    intervals: list[dict[str, Contact]] = []
    ends: list[Stance] = []  # stance reached at the end of each block
    starts: list[int] = []
    begins: list[Stance] = []
    for a, b, move in zip(stances[:-1], stances[1:], moves, strict=True):
        starts.append(len(intervals))
        begins.append(a)
        intervals += _transition_intervals(a, move, steps)
        ends.append(b)
    if settle and config.settle_steps > 0:
        starts.append(len(intervals))
        begins.append(stances[-1])
        intervals += [dict(stances[-1].items())] * config.settle_steps
        ends.append(stances[-1])
    n = len(intervals)
    if n == 0:
        raise OptimizerError("empty horizon: give two stances or enable the settle phase")
    knots: list[dict[str, Contact]] = [{} for _ in range(n + 1)]
    heading = np.zeros(n + 1)
    box = np.full((n + 1, 3), np.nan)
    bounds = [*starts[1:], n]
    for start, end, a, b in zip(starts, bounds, begins, ends, strict=True):
        heading[start:end] = a.feet_yaw()
        heading[end] = b.feet_yaw()
        if config.box_every_transition or end == n:
            box[end] = _box_center(b, robot)
    for k in range(1, n + 1):
        knots[k].update(intervals[k - 1])
        if k < n:
            knots[k].update(intervals[k])
    for end, b in zip(bounds, ends, strict=True):
        knots[end].update(dict(b.items()))
    return Schedule(intervals, knots, heading, box, starts, final_rest=settle)


def shoulder_offset_world(robot: Robot, effector: str, heading: float) -> np.ndarray:
    """Shoulder minus CoM [m] in the world: Rz(heading) (shoulder_offset - [0, 0, com_height]).

    The shoulder is approximated as rigidly attached to the CoM with the mean-feet heading;
    feet have no offset (their reach is measured from the CoM).
    """
    if effector not in PALMS:
        return np.zeros(3)
    o = robot.shoulder_in_feet_frame(effector) - np.array([0.0, 0.0, robot.com_height])
    c, s = np.cos(heading), np.sin(heading)
    return np.array([c * o[0] - s * o[1], s * o[0] + c * o[1], o[2]])


def reach_ball(
    robot: Robot, effector: str, contact: Contact, heading: float
) -> tuple[np.ndarray, float]:
    """The ball the CoM must stay in while ``effector`` holds ``contact``: its centre [m], the
    contact minus the shoulder offset at ``heading`` [rad] (none for feet), and its radius [m],
    the effector's upper reach. The reach and momentum certificates bound the CoM by it."""
    centre = contact.position - shoulder_offset_world(robot, effector, heading)
    return centre, robot.reach(effector)[1]
