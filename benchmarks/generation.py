"""Data generation throughput: labelled rows per second per core, local and on Ray.

    python benchmarks/generation.py [--rows 600] [--categories 0,4,7] [--no-ray] [--one-worker]
        [--baseline ipopt] [--set optimizer.ipopt_from_speed=0.2] [--warmup 50] [--build-rows N]

Runs the real generator (datagen.generate, conf/generate.yaml's defaults) into a temporary
folder for each category with (a) the local executor and one worker, (b) the local executor
with all cores and (c) Ray on a local cluster with all cores; the JSON line gives (b) and (c)
per core as a fraction of (a) (the parallel efficiency). (a) is repeated, interleaved category
by category in the same process, with ``optimizer=<--baseline>`` (default ipopt, the previous
default; ``none`` skips it; ``v3``: dataset v3's generator, ``env=tilted_random`` with walks
at rest, with the default optimizer, which measures what v4's wider scenes and palm
walks cost against v3's; ``no_momentum``: the fast path without its momentum certificate), and
``--set`` overrides apply to the generator under test only. One-worker runs also report CPU
time (time.process_time: the worker is this process), which a machine shared with other work
inflates less than wall time.
``--warmup N`` first runs N rows of each category with each one-worker generator in this
process, untimed, so that (a) and its baseline are timed after their NLP builds, solver
set-ups and first scenes: the steady state of a long build, which pays those once per worker
process (benchmarks/README.md gives both).
``--one-worker`` runs (a) and its baseline only. Prints per-category rates, time per optimizer
solve, the share of solves kept as rows and the feasible share, and ends with one JSON line.
`rows_per_s_per_core` counts every labelled row a run writes (with keep_steering, its
steering solves are rows of their own categories); `rows_per_s_per_core_requested_category` only
the rows of the category asked for, which is what sets the time of a 10 x 100k dataset (the
extrapolations assume the measured categories' mix and linear scaling).
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time

import numpy as np
from hydra import compose, initialize_config_dir

from datagen.generate import generate
from datagen.run import generator_config
from planner.conf import CONF_DIR

#: baselines that are a generator, not an optimizer: their overrides of conf/generate.yaml
GENERATOR_BASELINES = {
    "v3": [
        "env=tilted_random",
        "datagen.start_com_speed=[0.0,0.0]",
        "datagen.walk_with_palms=0",
        "datagen.target_motion=0.0",
    ],
    # the fast path without its linear-momentum certificate (the one dataset v4 was built with)
    "no_momentum": ["optimizer.momentum_certificate=off"],
}


def run_once(
    category: int,
    rows: int,
    executor: str,
    workers: int,
    out: str,
    optimizer: str | None = None,
    sets: tuple[str, ...] = (),
) -> dict:
    """One generator run; ``optimizer`` is an optimizer config or a GENERATOR_BASELINES key
    (the baseline), None the generator as configured, with the ``sets`` overrides."""
    extra = GENERATOR_BASELINES.get(optimizer) or ([f"optimizer={optimizer}"] if optimizer else [])
    overrides = [f"category={category}", *(extra if optimizer else sets)]
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        cfg = compose("generate", overrides=overrides)
    t0, c0 = time.perf_counter(), time.process_time()
    s = generate(
        category=category,
        n=rows,
        seed=0,
        version="bench",
        out_dir=out,
        shard_size=rows,
        generator=generator_config(cfg),
        executor=executor,
        workers=workers,
        progress=False,
    )
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    return {
        "category": category,
        "optimizer": optimizer or "default",
        "executor": executor,
        "workers": workers,
        # every labelled row the run wrote: its category's and, with keep_steering, the
        # steering solves kept as rows of their own categories
        "rows": s.rows_all,
        "rows_category": s.rows_new,
        "wall_s": wall,
        "rows_per_s": s.rows_all / wall,
        "rows_per_s_per_core": s.rows_all / wall / workers,
        "category_rows_per_s_per_core": s.rows_new / wall / workers,
        # with one local worker the generator runs in this process: its CPU time is the run's
        "cpu_s": cpu if workers == 1 and executor == "local" else None,
        "category_rows_per_cpu_s": s.rows_new / cpu
        if workers == 1 and executor == "local"
        else None,
        "solves": s.solves,
        "ms_per_solve": 1e3 * s.solve_s / max(1, s.solves),
        "kept": s.kept_fraction,
        "feasible": s.feasible_new / max(1, s.rows_new),
    }


def time_build(rows: int) -> dict:
    """A category=all build of ``rows`` per category against ten separate category runs."""
    from datagen.generate import generate_all

    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        gen = generator_config(compose("generate"))
    kw = dict(seed=0, shard_size=rows, generator=gen, executor="local", workers=1, progress=False)
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        b = generate_all(n=rows, version="bench", out_dir=out, **kw)
        build_s = time.perf_counter() - t0
    sep_s = 0.0
    for k in range(10):
        with tempfile.TemporaryDirectory() as out:
            t0 = time.perf_counter()
            generate(category=k, n=rows, version="bench", out_dir=out, **kw)
            sep_s += time.perf_counter() - t0
    res = {
        "rows_per_category": rows,
        "build_s": build_s,
        "separate_runs_s": sep_s,
        "speedup": sep_s / build_s,
        "dataset_rows_per_s_per_core": 10 * rows / build_s,
        "dataset_rows_per_s_per_core_separate": 10 * rows / sep_s,
        "own_targets": b.targets,
    }
    print(
        f"whole-version build, {rows} rows per category, one worker: {build_s:.1f} s "
        f"({res['dataset_rows_per_s_per_core']:.1f} dataset rows/s/core) against {sep_s:.1f} s "
        f"for ten separate runs ({res['dataset_rows_per_s_per_core_separate']:.1f}): "
        f"x{res['speedup']:.2f}",
        flush=True,
    )
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rows", type=int, default=600)
    ap.add_argument("--categories", default="0,4,7")
    ap.add_argument("--no-ray", action="store_true")
    ap.add_argument("--one-worker", action="store_true", help="only the one-worker runs")
    ap.add_argument(
        "--baseline",
        default="ipopt",
        help="optimizer config of the one-worker baseline, run interleaved in this process, "
        f"or a generator ({', '.join(GENERATOR_BASELINES)}: that dataset's scenes and sampler) "
        "(none: no baseline)",
    )
    ap.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override of conf/generate.yaml for the generator under test (not the baseline), "
        "e.g. optimizer.ipopt_from_speed=0.2; repeatable",
    )
    ap.add_argument(
        "--warmup",
        type=int,
        default=0,
        help="untimed rows of each category per one-worker generator first (0: none; the "
        "timed runs then include the process's NLP builds)",
    )
    ap.add_argument(
        "--build-rows",
        type=int,
        default=0,
        help="also time a whole-version build (category=all) of this many rows per category "
        "against ten separate single-category runs, one worker",
    )
    args = ap.parse_args()
    if args.warmup < 0:
        ap.error(f"--warmup: untimed rows per category must be >= 0, got {args.warmup}")
    os.environ["OMP_NUM_THREADS"] = "1"
    cores = os.cpu_count() or 1
    cats = [int(c) for c in args.categories.split(",")]
    base = None if args.baseline == "none" else args.baseline
    runs = [("local", 1, None)] + ([("local", 1, base)] if base else [])
    modes = [runs] + [[("local", cores, None)]] + ([] if args.no_ray else [[("ray", cores, None)]])
    modes = modes[:1] if args.one_worker else modes
    results = []
    for mode in modes:
        for k in cats:  # the baseline interleaved: both see the same load on a shared machine
            for executor, workers, opt in mode:
                if args.warmup and executor == "local" and workers == 1:  # in this process
                    with tempfile.TemporaryDirectory() as out:
                        run_once(k, args.warmup, executor, workers, out, opt, tuple(args.set))
                with tempfile.TemporaryDirectory() as out:
                    r = run_once(k, args.rows, executor, workers, out, opt, tuple(args.set))
                results.append(r)
                print(line(r), flush=True)
    build = time_build(args.build_rows) if args.build_rows else None
    print(json.dumps({**summarize(results, cats, args.rows, cores, build), "warmup": args.warmup}))


def line(r: dict) -> str:
    cpu = (
        f"; CPU {r['cpu_s']:.1f} s = {r['category_rows_per_cpu_s']:.1f} category rows/CPU-s"
        if r["cpu_s"] is not None
        else ""
    )
    return (
        f"{r['executor']:6s} x{r['workers']} {r['optimizer']:8s} cat {r['category']}: "
        f"{r['rows']} rows ({r['rows_category']} of category {r['category']}) in "
        f"{r['wall_s']:.1f} s = {r['rows_per_s_per_core']:.1f} rows/s/core, "
        f"{r['category_rows_per_s_per_core']:.1f} of the category{cpu}; "
        f"{r['ms_per_solve']:.1f} ms/solve, {r['kept']:.0%} of solves kept, "
        f"{r['feasible']:.0%} feasible"
    )


def summarize(results: list[dict], cats: list[int], rows: int, cores: int, build) -> dict:
    """The JSON line: rates per core of each executor, the one-worker rate per category and the
    time a 10 x 100k dataset would take."""

    def rate(ex, w):
        rs = [r for r in ours if r["executor"] == ex and r["workers"] == w]
        return sum(r["rows"] for r in rs) / sum(r["wall_s"] * w for r in rs) if rs else None

    ours = [r for r in results if r["optimizer"] == "default"]
    one, local_all, ray = rate("local", 1), rate("local", cores), rate("ray", cores)
    own = [r for r in ours if r["executor"] == "local" and r["workers"] == 1]
    own_rate = sum(r["rows_category"] for r in own) / sum(r["wall_s"] for r in own)
    base = [r for r in results if r["optimizer"] != "default"]
    return {
        "rows_per_s_per_core": one,
        "rows_per_s_per_core_requested_category": own_rate,
        "rows_per_s_per_core_local_all": local_all,
        "rows_per_s_per_core_ray": ray,
        "parallel_efficiency_local_all": local_all / one if local_all else None,
        "parallel_efficiency_ray": ray / one if ray else None,
        "cores": cores,
        "ms_per_solve_median": float(np.median([r["ms_per_solve"] for r in results])),
        "kept_fraction_median": float(np.median([r["kept"] for r in results])),
        "rows_per_s_per_core_by_category": {r["category"]: r["rows_per_s_per_core"] for r in own},
        "requested_category_rows_per_s_per_core_by_category": by_category(own),
        "baseline": {"optimizer": base[0]["optimizer"], **by_category(base)} if base else None,
        "categories": cats,
        "rows_per_category": rows,
        # 10 x 100k rows of the requested categories: steering rows of other categories do not
        # count toward a category's n, so the requested category's rate sets the time
        "build": build,
        "hours_10x100k_one_core": 1e6 / own_rate / 3600 if own_rate else None,
        "hours_10x100k_64_cores": 1e6 / (own_rate * 64) / 3600 if own_rate else None,
        # the same with category=all, whose steering rows count toward later categories
        "hours_10x100k_one_core_build": (
            1e6 / build["dataset_rows_per_s_per_core"] / 3600 if build else None
        ),
    }


def by_category(runs: list[dict]) -> dict:
    """One-worker rates of the requested category's rows, per wall second and per CPU second."""
    return {
        "wall": {r["category"]: r["category_rows_per_s_per_core"] for r in runs},
        "cpu": {r["category"]: r["category_rows_per_cpu_s"] for r in runs},
    }


if __name__ == "__main__":
    main()
