"""Why a reported plan costs more than the regressor priced it: edge by edge.

    python -m studies.wild_plan --scene rubble_corridor --seed 7 [--model default]
        [--expansions N | --search-s S]

Runs the learned planner as fig8 does (w_s 3, w_dyn 0.1, epsilon 0.1; ``--expansions`` replays
a trial's search exactly: its record's ``expansions``), confirms every solution, and for the
reported plan prints one row per edge: the category, the regressor's objective, the
single-transition optimizer's objective for the same query (the planner's CoM state), and how
far the planner's chained CoM state has drifted from the confirmed sequence's at that contact
change [mm, mm/s]. The sums say whether the plan is mispriced (an edge the optimizer finds far
dearer than predicted) or costly as a whole sequence (edges priced right, the sum not).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from hydra import compose, initialize_config_dir

from models.resolve import resolve_model
from planner.contact_planner import ContactPlanner
from planner.oracles import make_oracle
from planner.oracles.base import TransitionBatch
from planner.transitions.categories import classify

FIG8 = ["planner.w_s=3.0", "planner.w_dyn=0.1", "planner.epsilon=0.1", "transitions=paper60"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", default="rubble_corridor")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--model", default="default")
    ap.add_argument("--expansions", type=int, default=None)
    ap.add_argument("--search-s", type=float, default=30.0)
    ap.add_argument("--set", action="append", default=[], help="a plan config override")
    a = ap.parse_args()
    conf = str(Path(__file__).resolve().parents[1] / "conf")
    over = [f"env={a.scene}", f"seed={a.seed}", "planner=learned", "optimizer=fast", *FIG8, *a.set]
    if a.expansions is not None:
        over += [f"planner.max_expansions={a.expansions}", "time_limit=600"]
    else:
        over += [f"time_limit={a.search_s}"]
    with initialize_config_dir(config_dir=conf, version_base="1.3"):
        cfg = compose("plan", overrides=over)
    planner = ContactPlanner.from_config(cfg, resolve_model(a.model, None))
    search = planner.search()
    print(f"{a.scene} seed {a.seed}: {search.expansions} expansions, {len(search.solutions)} sols")
    confirmed = [planner.confirm(s)[0] for s in search.solutions]
    for i, (s, r) in enumerate(zip(search.solutions, confirmed, strict=True)):
        pred = sum(st.d_dyn for st in s.state.path())
        print(
            f"  solution {i}: found {s.found_at_s:.2f} s, {len(s.state.path())} stances, "
            f"predicted sum {pred:.0f}, confirmed {r.feasible} objective {r.objective:.0f}"
        )
    feas = [i for i, r in enumerate(confirmed) if r.feasible]
    if not feas:
        return
    chosen = feas[-1]
    path = search.solutions[chosen].state.path()
    seq = confirmed[chosen]
    oracle = make_oracle("optimizer", optimizer=planner.optimizer)
    com_seq, vel_seq = _contact_change_states(seq, len(path), planner.robot.mass)
    print(f"reported (latest feasible) solution {chosen}: objective {seq.objective:.0f}")
    print(
        "edge cat move              predicted  optimizer  feasible  CoM drift mm  vel drift mm/s"
        "  contact x y z [m]  tilt [deg]"
    )
    tot_p = tot_o = 0.0
    for j in range(1, len(path)):
        parent, child = path[j - 1], path[j]
        res = oracle.evaluate(
            TransitionBatch(parent.stance, [child.move], [child.stance], parent.com, parent.com_vel)
        )
        cat, _ = classify(parent.stance, child.move)
        o = float(res.d_dyn[0])
        tot_p, tot_o = tot_p + child.d_dyn, tot_o + o
        dc = 1e3 * np.linalg.norm(child.com - com_seq[j]) if com_seq is not None else np.nan
        dv = 1e3 * np.linalg.norm(child.com_vel - vel_seq[j]) if vel_seq is not None else np.nan
        name = f"{child.move[0]}{'+' if child.move[1] is not None else '-'}"
        c = child.move[1]
        where = "" if c is None else " ".join(f"{v:6.2f}" for v in c.position)
        tilt = "" if c is None else f"{np.degrees(np.hypot(c.rpy[0], c.rpy[1])):5.1f}"
        print(
            f"{j:4d} {cat:3d} {name:16s} {child.d_dyn:10.1f} {o:10.1f}  "
            f"{bool(res.feasible[0])!s:8s} {dc:12.0f} {dv:14.0f}  {where}  {tilt}"
        )
    print(
        f"sums: predicted {tot_p:.0f}, single-transition optimizer {tot_o:.0f}, "
        f"whole sequence {seq.objective:.0f}"
    )


def _contact_change_states(seq, n: int, mass: float):
    """The confirmed CoM position [m] and velocity [m/s] after each of the ``n - 1`` transitions
    (row j: at the knot where transition j + 1, or the final settle, starts; row 0 unused)."""
    traj, starts = seq.trajectory, list(seq.transition_starts)
    if traj is None or len(starts) < n:
        return None, None
    knots = [0, *starts[1:n]]
    return traj.com[knots], traj.lin_mom[knots] / mass


if __name__ == "__main__":
    main()
