"""Options of the mixed-integer contact planner (defaults: conf/mip/default.yaml)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, fields, replace
from typing import Any

from planner.conf import yaml_defaults
from planner.errors import ConfigError, UnknownChoiceError
from planner.robot import FEET

_FILE = "conf/mip/default.yaml"
COSTS = ("quadratic", "l1")
REACHES = ("quadratic", "box")
EMPHASES = (
    "default",
    "counter",
    "cpsolver",
    "easycip",
    "feasibility",
    "hardlp",
    "optimality",
    "numerics",
)


@dataclass(frozen=True)
@yaml_defaults("mip/default.yaml")
class MipOptions:
    """Model and solver settings of :func:`planner.mip.plan_mip` (see conf/mip/default.yaml).

    Attributes:
        first_foot: the foot that makes the first step.
        transitions: conf/transitions/ name whose step set and kinematics bound the steps.
        footprint: keep the whole foot rectangle inside its polygon (else its centre only).
        force_max: bound of each force component of one contact [body weights].
        goal_sides: sides of the polygon inscribed in the goal disc.
        cost: ``quadratic`` (squared terms, a convex MIQP) or ``l1`` (absolute values, a MILP).
        step_weight: weight of the foot displacements [1/m^2] (``l1``: [1/m]).
        rate_weight: weight of the linear momentum rates [1/(body weight^2 s)].
        reach: ``quadratic`` (exact ball) or ``box`` (inscribed box) CoM-to-foot reach.
        gap: SCIP's relative gap limit (0: optimal).
        solutions: stop after this many improving solutions (0: no limit).
        emphasis: SCIP parameter emphasis.
        threads: SCIP/LP threads.
        verbose: print SCIP's log.
    """

    first_foot: str
    transitions: str
    footprint: bool
    force_max: float
    goal_sides: int
    cost: str
    step_weight: float
    rate_weight: float
    reach: str
    gap: float
    solutions: int
    emphasis: str
    threads: int
    verbose: bool

    def __post_init__(self) -> None:
        for name, value, choices in (
            ("first_foot", self.first_foot, FEET),
            ("cost", self.cost, COSTS),
            ("reach", self.reach, REACHES),
            ("emphasis", self.emphasis, EMPHASES),
        ):
            if value not in choices:
                raise UnknownChoiceError(f"{_FILE} field {name!r}", value, choices)
        for name, lo in (("force_max", 0.0), ("step_weight", -1e-12), ("rate_weight", -1e-12)):
            if not float(getattr(self, name)) > lo:
                raise ConfigError(
                    f"{_FILE}: {name} must be > {max(lo, 0)}, got {getattr(self, name)!r}"
                )
        if int(self.goal_sides) < 4:
            raise ConfigError(f"{_FILE}: goal_sides must be >= 4, got {self.goal_sides!r}")
        if not 0 <= float(self.gap) < 1:
            raise ConfigError(f"{_FILE}: gap must be in [0, 1), got {self.gap!r}")
        if int(self.solutions) < 0 or int(self.threads) < 1:
            raise ConfigError(
                f"{_FILE}: solutions must be >= 0 and threads >= 1, "
                f"got {self.solutions!r}, {self.threads!r}"
            )

    @classmethod
    def of(cls, options: MipOptions | Mapping[str, Any] | None) -> MipOptions:
        """Defaults, a MipOptions, or the defaults with a mapping's fields replaced."""
        if options is None:
            return cls()
        if isinstance(options, MipOptions):
            return options
        names = {f.name for f in fields(cls)}
        # a composed Hydra node (conf/mip/default.yaml) may come as is
        options = {str(k): v for k, v in options.items() if k not in ("_target_", "_convert_")}
        unknown = sorted(set(options) - names)
        if unknown:
            raise ConfigError(
                f"unknown mip option(s) {unknown}; valid (see {_FILE}): {', '.join(sorted(names))}"
            )
        return replace(cls(), **options)
