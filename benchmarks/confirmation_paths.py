"""The whole-sequence default against the converged solve and the shared mapped build, on
learned-planner solutions.

    OMP_NUM_THREADS=1 python benchmarks/confirmation_paths.py [--seeds 15] [--latest 3]

For scene seeds 0..N-1 of rubble_field and rubble_corridor, ANA* with the learned oracle (the
bundled default model; paper60 steps, 300 expansions or 10 s, as benchmarks/soak.py) finds
contact sequences; the latest ``--latest`` solutions of each are confirmed from the scene's start
at rest by three optimizers in one process, interleaved: the default (per contact pattern, Ipopt
refining a linear solve only where its residual asks, at least ``SEQUENCE_MIN_ITER`` = 100
iterations, and the acceptable stop at the agreement gate's accuracy: ``SEQUENCE_IPOPT``), the
same run to Ipopt's tolerance (``converged``: the default of session 20, without
``SEQUENCE_STOP``) and the shared mapped build that was the default before session 20
(``sequences.patterns = False``, ipopt.yaml's Ipopt with its 50 iterations at most). Times are
wall, build included: the shared path builds once per sequence length and keeps it, the others
once per pattern sequence (the latest four kept), so none is a first call after start-up
(benchmarks/confirmation.py measures that). Prints each sequence; the default's agreement with
the converged solve (verdicts, and on sequences both confirm the share within the gate: 1e-3
relative objective, every knot's CoM within 1 mm and velocity within 1 mm/s) and with the mapped
one (verdicts, objectives); the median / p90 of the per-sequence wall ratios. Ends with one JSON
line.
"""

from __future__ import annotations

import argparse
import json
import os
import time

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np
from agreement import TOL_COM, TOL_OBJ, TOL_VEL

from models.resolve import resolve_model
from planner.bundle import load_bundle
from planner.contact_planner import ContactPlanner, PlannerParams
from planner.optimizer import CentroidalOptimizer
from planner.optimizer.buckets import SEQUENCE_REFINE
from planner.oracles import make_oracle
from planner.robot import Robot
from planner.scenes import make_scene
from planner.transitions import TransitionModel

ROBOT = Robot()
SCENES = ("rubble_field", "rubble_corridor")


def optimizers() -> dict[str, CentroidalOptimizer]:
    """{"default": the current default, "converged": without the acceptable stop, "mapped": the
    shared mapped build of before}."""
    converged = CentroidalOptimizer(ROBOT)
    converged.sequences.ipopt = dict(SEQUENCE_REFINE)
    old = CentroidalOptimizer(ROBOT)
    # the shared build with ipopt.yaml's options, its 50-iteration cap included
    old.sequences.patterns, old.sequences.ipopt = False, {"max_iter": 50}
    return {"default": CentroidalOptimizer(ROBOT), "converged": converged, "mapped": old}


def confirm_both(stances: list, com: np.ndarray, opts: dict) -> dict:
    """Each optimizer's (feasible, objective, wall [s], iterations, CoM per knot [m], CoM
    velocity per knot [m/s]) on one sequence."""
    out = {}
    for name, opt in opts.items():
        t0 = time.perf_counter()
        r = opt.solve_sequence(stances, com, np.zeros(3))
        wall = time.perf_counter() - t0
        tr = r.trajectory
        knots = (tr.com, tr.lin_mom / ROBOT.mass) if tr is not None else (None, None)
        out[name] = (bool(r.feasible), float(r.objective), wall, r.iterations, *knots)
    return out


def run(seeds: int, latest: int) -> dict:
    """Plan, confirm both ways, print per sequence; the summary."""
    bundle = load_bundle(resolve_model("default"))
    params = PlannerParams(time_limit=10.0, max_expansions=300, max_sequences=latest)
    opts = optimizers()
    rows = []
    for scene in SCENES:
        for seed in range(seeds):
            env = make_scene(scene, seed=seed)
            tm = TransitionModel.from_config(env, ROBOT, "paper60")
            oracle = make_oracle("learned", robot=ROBOT, optimizer=opts["default"], bundle=bundle)
            cp = ContactPlanner(env, ROBOT, tm, oracle, params, opts["default"], seed=seed)
            for sol in cp.search().solutions[-latest:]:
                stances = [s.stance for s in sol.state.path()]
                out = confirm_both(stances, cp.start_com, opts)
                rows.append(out)
                cells = "  ".join(
                    f"{k}: {'ok ' if v[0] else 'NO '} {v[2]:.3f} s {v[3]:3d} it {v[1]:.7g}"
                    for k, v in out.items()
                )
                print(f"{scene:16s} seed {seed:3d} stances {len(stances):3d}  {cells}", flush=True)
    return summarize(rows)


def gate(rows: list[dict], ref: str = "converged") -> dict:
    """The default against ``ref`` on the sequences both confirm: the share within the agreement
    gate (benchmarks/agreement.py's tolerances: objective 1e-3 relative, CoM at every knot 1 mm,
    velocity 1 mm/s) and the largest differences."""
    both = [r for r in rows if r["default"][0] and r[ref][0]]
    rel = np.array([abs(r["default"][1] - r[ref][1]) / abs(r[ref][1]) for r in both])
    com = np.array([np.abs(r["default"][4] - r[ref][4]).max() for r in both])
    vel = np.array([np.abs(r["default"][5] - r[ref][5]).max() for r in both])
    ok = (rel <= TOL_OBJ) & (com <= TOL_COM) & (vel <= TOL_VEL)
    return {
        f"same_verdict_{ref}": sum(r["default"][0] == r[ref][0] for r in rows),
        f"feasible_{ref}": sum(r[ref][0] for r in rows),
        f"gate_share_{ref}": round(float(ok.mean()), 4) if both else None,
        f"max_rel_objective_diff_{ref}": float(rel.max(initial=0.0)),
        f"max_com_diff_{ref}_m": float(com.max(initial=0.0)),
        f"max_vel_diff_{ref}_m_s": float(vel.max(initial=0.0)),
        f"iterations_{ref}": sum(r[ref][3] for r in rows),
        f"wall_default_over_{ref}_median": _ratio(rows, ref, 50),
    }


def _ratio(rows: list[dict], ref: str, q: float) -> float:
    """Percentile ``q`` of the per-sequence wall-time ratio default / ``ref``."""
    ratio = [r["default"][2] / r[ref][2] for r in rows] or [1.0]
    return round(float(np.percentile(ratio, q)), 3)


def summarize(rows: list[dict]) -> dict:
    """Agreement and the wall-time ratios: default / mapped (verdicts, objectives) and default /
    converged (:func:`gate`) over the sequences."""
    both = [r for r in rows if r["default"][0] and r["mapped"][0]]
    rel = [abs(r["default"][1] - r["mapped"][1]) / abs(r["mapped"][1]) for r in both]
    return {
        "sequences": len(rows),
        "same_verdict": sum(r["default"][0] == r["mapped"][0] for r in rows),
        "feasible_default": sum(r["default"][0] for r in rows),
        "feasible_mapped": sum(r["mapped"][0] for r in rows),
        "max_rel_objective_diff": max(rel, default=0.0),
        "within_1e-6": sum(x <= 1e-6 for x in rel),
        "wall_default_over_mapped_median": _ratio(rows, "mapped", 50),
        "wall_default_over_mapped_p90": _ratio(rows, "mapped", 90),
        "wall_default_s": round(sum(r["default"][2] for r in rows), 2),
        "wall_mapped_s": round(sum(r["mapped"][2] for r in rows), 2),
        "wall_converged_s": round(sum(r["converged"][2] for r in rows), 2),
        "iterations_default": sum(r["default"][3] for r in rows),
        "iterations_mapped": sum(r["mapped"][3] for r in rows),
        **gate(rows),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=15, help="scene seeds per scene")
    ap.add_argument("--latest", type=int, default=3, help="latest solutions confirmed per seed")
    args = ap.parse_args()
    out = run(args.seeds, args.latest)
    print(
        f"against the converged solve: same verdict on {out['same_verdict_converged']}, "
        f"within the gate on {out['gate_share_converged']:.1%} of those both confirm (objective "
        f"<= {out['max_rel_objective_diff_converged']:.1e} relative, CoM <= "
        f"{1e3 * out['max_com_diff_converged_m']:.2f} mm, velocity <= "
        f"{1e3 * out['max_vel_diff_converged_m_s']:.2f} mm/s); iterations "
        f"{out['iterations_default']} against {out['iterations_converged']}; wall median "
        f"x{out['wall_default_over_converged_median']}"
    )
    print(
        f"{out['sequences']} sequences: same verdict on {out['same_verdict']}, feasible "
        f"{out['feasible_default']} (default) / {out['feasible_mapped']} (mapped); objectives "
        f"within 1e-6 on {out['within_1e-6']}, at most {out['max_rel_objective_diff']:.1e} "
        f"apart; wall default / mapped median x{out['wall_default_over_mapped_median']}, p90 "
        f"x{out['wall_default_over_mapped_p90']}"
    )
    print(json.dumps(out))


if __name__ == "__main__":
    main()
