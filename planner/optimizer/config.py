"""Configuration of the centroidal momentum optimizer (weights, bounds, timing, solver options).

Everything here is plain data so that Hydra can build it from ``conf/optimizer/*.yaml``; nested
mappings (``weights``, ``ipopt``) may arrive as plain dicts or OmegaConf containers.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass, fields, replace
from typing import Any

from planner.conf import defaults, yaml_defaults
from planner.errors import ConfigError

#: Units of the objective: the paper's (Ponton et al., momentumopt): momenta [kg m/s],
#: [kg m^2/s], momentum rates [N], [N m] and torques [N m] in SI units, forces in body weights.
#: Datasets and bundles record it; those of other units are refused where they are read.
OBJECTIVE_UNITS = "si"

#: Name of the time integration scheme; written to every result and plan file.
INTEGRATION = "semi_implicit_euler"

#: the commands' optimizer: ipopt.yaml with the fast path's keys over it
_CONF = "optimizer/fast.yaml"

#: Where the linear-momentum certificate runs (OptimizerConfig.momentum_certificate)
MOMENTUM_CERTIFICATE = ("off", "fallback", "first")


@dataclass(frozen=True)
@yaml_defaults(_CONF, key="weights")
class Weights:
    """Objective weights (defaults: conf/optimizer/ipopt.yaml's ``weights``, which fast.yaml
    keeps; see docs/optimizer.md). Momenta, rates and torques are weighed in SI units, forces
    in body weights (``OBJECTIVE_UNITS``).

    Attributes:
        lin_mom: on ||l||^2 [(kg m/s)^2].
        lin_mom_rate: on ||l'||^2 [N^2].
        ang_mom: on ||k||^2 [(kg m^2/s)^2].
        ang_mom_rate: on ||k'||^2 [(N m)^2].
        force: on ||f_e / (M |g|)||^2 per contact [-].
        torque: on tau_e^2 per contact [(N m)^2].
        lateral_force: on the contact-frame x, y force components, in body weights (paper eq. 4).
        cop: on (z_x / l_x)^2 + (z_y / l_y)^2, CoP over support length (paper eq. 5).
    """

    lin_mom: float
    lin_mom_rate: float
    ang_mom: float
    ang_mom_rate: float
    force: float
    torque: float
    lateral_force: float
    cop: float

    def __post_init__(self) -> None:
        for f in fields(self):
            v = float(getattr(self, f.name))
            if not v >= 0:
                raise ConfigError(f"optimizer.weights.{f.name} must be >= 0, got {v!r}")
            object.__setattr__(self, f.name, v)


def _triple(name: str, value: Sequence[float]) -> tuple[float, float, float]:
    vals = tuple(float(v) for v in value)
    if len(vals) != 3:
        raise ConfigError(f"optimizer.{name} needs 3 values (x, y, z) [m], got {value!r}")
    return vals  # type: ignore[return-value]


@dataclass(frozen=True)
@yaml_defaults(_CONF)
class OptimizerConfig:
    """Timing, bounds and solver settings of :class:`planner.optimizer.CentroidalOptimizer`;
    the defaults are conf/optimizer/fast.yaml's (the commands' optimizer), ipopt.yaml's keys
    with the fast path's over them; ``**defaults("optimizer/ipopt.yaml")`` asks for Ipopt
    alone.

    Attributes:
        dt: time step [s].
        steps_per_phase: intervals per transition phase; a transition has two phases.
        settle_steps: intervals appended to a whole sequence in its last stance, ending at rest.
        weights: objective weights (:class:`Weights` or a mapping of its fields).
        final_com_lo: lower corner of the final-CoM box [m] in the heading frame of the final
            feet, relative to their mean position + [0, 0, robot.com_height].
        final_com_hi: upper corner of that box [m].
        box_every_transition: in a sequence, also bound the CoM at the end of every transition
            (as when the transitions are solved one by one); else only at the last knot.
        cop_margin: fraction of the support rectangle half-sizes the CoP may use (1 = all).
        torsion_factor: |tau| <= torsion_factor * mu * min(l_x, l_y) / 2 * f_n (2/3 would be the
            exact limit for uniform pressure on the inscribed disc; smaller is conservative).
        feasibility_tol: largest recomputed constraint violation of a feasible result (scaled:
            [m], [m/s], body weights; see planner.optimizer.check).
        structure: "shared" (one NLP per horizon length; inactive contacts fixed at zero through
            bounds), "per_structure" (one NLP per contact pattern, inactive contacts omitted) or
            "auto": per structure up to ``per_structure_max_intervals`` intervals (transitions),
            shared beyond. Whole sequences beyond the per-structure horizon are composed per
            contact pattern and solved by Ipopt instead (``CentroidalOptimizer.sequences``,
            docs/optimizer.md#whole-sequence-confirmation).
        per_structure_max_intervals: horizon threshold of "auto" [intervals].
        solver: "ipopt" or "fatrop" (CasADi nlpsol plugin name).
        ipopt: Ipopt options (without the "ipopt." prefix), merged over the defaults
            (a partial mapping changes only the options it names).
        solver_options: extra options for the nlpsol plugin when ``solver`` is not "ipopt"
            (fatrop: ``structure_detection: manual`` declares the stage structure from the
            layout; ``fatrop:`` holds fatrop's own options).
        reach_certificate: before solving, look for a proof that no CoM meets the reach limits
            and the CoM box within ``feasibility_tol`` at some knot (planner.optimizer.fast);
            a transition so proved infeasible is not solved. Never rejects a transition whose
            solution the checker would accept.
        momentum_certificate: "off", "fallback" or "first": look for a proof that no force in
            the friction pyramids moves the CoM within reach into the CoM box (the LP of
            planner.optimizer.momentum, which relaxes the checker's own limits), either where a
            fast solve failed, before its Ipopt fallback ("fallback"), or before any solve
            ("first"). A transition so proved infeasible is not solved (further). Never rejects
            a transition whose solution the checker would accept.
        ipopt_from_speed: transitions whose initial CoM speed exceeds this [m/s] skip the fast
            solver and are solved by Ipopt (``ipopt`` options), after the momentum certificate
            when it is on; None: never. Only with ``fallback: ipopt``, on the builds that the
            fast solver would solve. Most of fatrop's stalls start in motion (docs/optimizer.md).
        fallback: "none" or "ipopt": re-solve with Ipopt (``ipopt`` options) every solve of
            another ``solver`` that ends infeasible, so that only Ipopt (or the reach
            certificate) declares a transition infeasible. fatrop's iterate at its cap is no
            verdict: stalled feasible transitions and infeasible ones both violate the limits
            by 1e-3 to 1e-1 there (docs/optimizer.md).
        jit: compile the per-structure NLPs' functions with the system C compiler and keep
            the compiled solvers on disk (planner.optimizer.compiled): False (off), True (the
            default cache directory, ``$DYNCONTACT_JIT_CACHE`` or
            ``~/.cache/dyncontact/casadi-jit``) or a directory; the strings true / false / on /
            off / yes / no / 1 / 0 are booleans. The same answers bit for bit; each NLP compiles
            once per machine and later processes load it. Where there is no compiler the solvers
            are built uncompiled, with a warning.
    """

    dt: float
    steps_per_phase: int
    settle_steps: int
    weights: Weights
    final_com_lo: tuple[float, float, float]
    final_com_hi: tuple[float, float, float]
    box_every_transition: bool
    cop_margin: float
    torsion_factor: float
    feasibility_tol: float
    structure: str
    per_structure_max_intervals: int
    solver: str
    ipopt: dict[str, Any]
    solver_options: dict[str, Any]
    reach_certificate: bool
    momentum_certificate: str
    ipopt_from_speed: float | None
    fallback: str
    jit: bool | str

    def __post_init__(self) -> None:
        w = self.weights
        if isinstance(w, Mapping):
            w = Weights(**{str(k): v for k, v in w.items()})
        elif not isinstance(w, Weights):
            raise ConfigError(f"optimizer.weights must be a mapping, got {type(w).__name__}")
        object.__setattr__(self, "weights", w)
        object.__setattr__(self, "final_com_lo", _triple("final_com_lo", self.final_com_lo))
        object.__setattr__(self, "final_com_hi", _triple("final_com_hi", self.final_com_hi))
        if any(lo > hi for lo, hi in zip(self.final_com_lo, self.final_com_hi, strict=True)):
            raise ConfigError(
                f"optimizer.final_com_lo {self.final_com_lo} exceeds final_com_hi "
                f"{self.final_com_hi}"
            )
        if not self.dt > 0:
            raise ConfigError(f"optimizer.dt must be > 0 [s], got {self.dt!r}")
        for key in ("steps_per_phase", "settle_steps"):
            v = int(getattr(self, key))
            if v < (1 if key == "steps_per_phase" else 0):
                raise ConfigError(f"optimizer.{key} must be a positive integer, got {v!r}")
            object.__setattr__(self, key, v)
        if not 0 < self.cop_margin <= 1:
            raise ConfigError(f"optimizer.cop_margin must be in (0, 1], got {self.cop_margin!r}")
        if not self.torsion_factor >= 0:
            raise ConfigError(f"optimizer.torsion_factor must be >= 0, got {self.torsion_factor}")
        if self.structure not in ("auto", "shared", "per_structure"):
            raise ConfigError(
                "optimizer.structure must be 'auto', 'shared' or 'per_structure', got "
                f"{self.structure!r}"
            )
        if self.solver not in ("ipopt", "fatrop"):
            raise ConfigError(f"optimizer.solver must be 'ipopt' or 'fatrop', got {self.solver!r}")
        if self.fallback not in ("none", "ipopt"):
            raise ConfigError(
                f"optimizer.fallback must be 'none' or 'ipopt', got {self.fallback!r}"
            )
        if self.momentum_certificate not in MOMENTUM_CERTIFICATE:
            raise ConfigError(
                f"optimizer.momentum_certificate must be one of {', '.join(MOMENTUM_CERTIFICATE)}"
                f", got {self.momentum_certificate!r}"
            )
        if self.ipopt_from_speed is not None:
            v = float(self.ipopt_from_speed)
            if not v >= 0:
                raise ConfigError(
                    f"optimizer.ipopt_from_speed must be >= 0 [m/s] or null, got {v!r}"
                )
            object.__setattr__(self, "ipopt_from_speed", v)
        object.__setattr__(self, "reach_certificate", bool(self.reach_certificate))
        if self.jit is None:
            object.__setattr__(self, "jit", False)
        if isinstance(self.jit, str) and self.jit.strip().lower() in _BOOLEAN_WORDS:
            # a quoted override or an interpolated environment variable, not a directory
            object.__setattr__(self, "jit", _BOOLEAN_WORDS[self.jit.strip().lower()])
        if not isinstance(self.jit, (bool, str)) or self.jit == "":
            raise ConfigError(
                f"optimizer.jit must be false, true or a cache directory, got {self.jit!r}"
            )
        ipopt = {**defaults(_CONF)["ipopt"], **_plain(dict(self.ipopt or {}))}
        object.__setattr__(self, "ipopt", ipopt)
        object.__setattr__(self, "solver_options", _plain(dict(self.solver_options or {})))

    def unit_factors(self, mass: float, gravity: float) -> tuple[float, float]:
        """(M^2, (M |g|)^2): the factors that turn the NLP's squared scaled momenta and
        momentum rates / torques into the SI squares the weights apply to.

        Args:
            mass: robot mass M [kg].
            gravity: |g| [m/s^2].
        """
        return float(mass) ** 2, (float(mass) * float(gravity)) ** 2

    @property
    def ipopt_options(self) -> dict[str, Any]:
        """Ipopt options actually used."""
        return dict(self.ipopt)

    def per_structure(self, n_intervals: int) -> bool:
        """Whether an NLP of ``n_intervals`` is built per contact structure."""
        if self.structure == "auto":
            return n_intervals <= self.per_structure_max_intervals
        return self.structure == "per_structure"

    @property
    def transition_steps(self) -> int:
        """Intervals of one contact transition (two phases)."""
        return 2 * self.steps_per_phase

    def with_overrides(self, **overrides: Any) -> OptimizerConfig:
        """Copy with fields replaced; ``ipopt`` and ``weights`` mappings are merged."""
        if "ipopt" in overrides:
            overrides["ipopt"] = {**self.ipopt, **_plain(dict(overrides["ipopt"]))}
        if "weights" in overrides and isinstance(overrides["weights"], Mapping):
            overrides["weights"] = {**asdict(self.weights), **dict(overrides["weights"])}
        unknown = set(overrides) - {f.name for f in fields(self)}
        if unknown:
            valid = ", ".join(f.name for f in fields(self))
            raise ConfigError(f"unknown optimizer option(s) {sorted(unknown)}; valid: {valid}")
        return replace(self, **overrides)

    def to_dict(self) -> dict[str, Any]:
        """Plain-data copy for plan files and logs."""
        d = asdict(self)
        d["ipopt"] = self.ipopt_options
        d["integration"] = INTEGRATION
        return d


#: strings that ``jit`` reads as booleans rather than as a cache directory
_BOOLEAN_WORDS = {
    **dict.fromkeys(("true", "yes", "on", "1"), True),
    **dict.fromkeys(("false", "no", "off", "0", "none", "null"), False),
}


def _plain(d: dict[str, Any]) -> dict[str, Any]:
    """Convert OmegaConf scalars/containers in an options dict to plain Python values."""
    out: dict[str, Any] = {}
    for k, v in d.items():
        if isinstance(v, Mapping):
            v = _plain(dict(v))
        elif isinstance(v, Sequence) and not isinstance(v, str):
            v = list(v)
        out[str(k)] = v
    return out
