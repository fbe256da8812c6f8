"""The action set of a stance: move a foot, add or move a palm, break a palm (section V)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from planner.conf import defaults
from planner.contact import Stance
from planner.robot import FEET, PALMS, Robot
from planner.terrain import Environment
from planner.transitions.categories import Move
from planner.transitions.foot import FootTransitions, KinematicLimits
from planner.transitions.palm import PalmDirections, PalmTransitions
from planner.transitions.steps import StepSet, load_step_set


@dataclass
class Candidates:
    """The actions of one stance and the stances they lead to (same order)."""

    moves: list[Move]
    stances: list[Stance]

    def __len__(self) -> int:
        return len(self.moves)


class TransitionModel:
    """Foot and palm transitions of a scene (conf/transitions/*.yaml); palm actions only with
    ``use_palms`` and where the scene has walls."""

    def __init__(
        self,
        env: Environment,
        robot: Robot,
        steps: StepSet,
        palm: PalmDirections | None = None,
        limits: KinematicLimits | None = None,
        use_palms: bool = True,
    ):
        self.env, self.robot, self.steps = env, robot, steps
        self.limits = limits or KinematicLimits.from_config()
        self.foot = FootTransitions(env, robot, steps, self.limits)
        self.palm = PalmTransitions(env, robot, palm or PalmDirections.from_config(), self.limits)
        self.use_palms = use_palms and self.palm.has_walls

    @classmethod
    def from_config(cls, env: Environment, robot: Robot, cfg: Mapping | str) -> TransitionModel:
        """Build from a conf/transitions mapping (or its name)."""
        if isinstance(cfg, str):
            cfg = defaults(f"transitions/{cfg}.yaml")
        return cls(
            env,
            robot,
            load_step_set(cfg),
            PalmDirections.from_config(cfg.get("palm")),
            KinematicLimits.from_config(cfg.get("kinematics")),
            bool(cfg.get("use_palms", True)),
        )

    def candidates(self, stance: Stance) -> Candidates:
        """Every valid action of ``stance``: feet first, then palms, then palm breaks."""
        moves: list[Move] = []
        stances: list[Stance] = []
        for foot in FEET:
            for c in self.foot.candidates(stance, foot):
                moves.append((foot, c))
                stances.append(stance.with_contact(c))
        if self.use_palms:
            for palm in PALMS:
                for c in self.palm.candidates(stance, palm):
                    moves.append((palm, c))
                    stances.append(stance.with_contact(c))
            for palm in stance.palms:
                moves.append((palm, None))
                stances.append(stance.without(palm))
        return Candidates(moves, stances)

    @property
    def max_travel(self) -> float:
        """Overestimate of how far the feet mean moves in one transition [m] (eq. 7's
        Delta d_max): a foot travels at most twice the step set's reach, the mean half of it."""
        return self.steps.max_reach
