"""The model zoo command.

    python models/zoo.py list
    python models/zoo.py rank
    python models/zoo.py download NAME [--base-url URL] [--tracking-uri URI]
    python models/zoo.py publish BUNDLE_DIR NAME --version N [--description TEXT] [--data DIR]
        [--dtype float16|float32] [--write]

``list`` prints the leaderboard (held-out scores per model, inference time per sample, the
default marked ``*``) and each entry. ``rank`` orders the entries by their *validation* scores
with the rule of :mod:`models.leaderboard` and names the one that should be the default.
``download`` fetches a published bundle (a bundled one is its repository folder), verifies every
sha256 and registers it in the MLflow registry under NAME (alias champion). Planning with a zoo
model needs no download: ``planner/run.py planner=learned model=NAME`` finds a zoo name by itself
(:mod:`models.resolve`). ``publish`` prints the zoo.yaml entry of a bundle folder: file list and
checksums and, with ``--data``, its per-category held-out and validation scores on that dataset
and its inference time; with ``--write`` it puts the entry into the index in place of the one of
its name (keeping where a bundled model lives) instead of printing it. With ``--data`` it first
stores the weights compactly (``--dtype``, float16 by default) in place, category by category
where that changes nothing measurable on those rows (:func:`models.publishing.compact`).
"""

from __future__ import annotations

import argparse
import sys

from models.zoo_index import INDEX, download_and_register, load_index, zoo_default
from planner.errors import DyncontactError


def list_text(index) -> str:
    """The leaderboard table, then each entry's description and headline metrics."""
    from models.leaderboard import leaderboard

    entries, base = load_index(index)
    default = zoo_default(index)
    lines = [leaderboard(entries, default), ""]
    lines.append(
        "Held-out (test) scenes of each entry's dataset; * the default (chosen on validation "
        "scenes: `python models/zoo.py rank`); '-' not published for that entry."
    )
    rows = comparable_rows(entries, default)
    other = [e.name for e in entries.values() if e.held_out and e.validation.get(ROWS) != rows]
    if other:
        lines.append(
            f"Not comparable with the rest (scored on other held-out rows): {', '.join(other)}."
        )
    for e in entries.values():
        size = f"{len(e.files)} files"
        where = "bundled in the repository" if e.bundled else (base or "no base URL")
        lines.append(f"{e.name} v{e.version} (dataset {e.dataset_version}, {size}, {where})")
        lines.append(f"    {e.description}")
        lines += [f"    {k}: {v}" for k, v in e.metrics.items()]
    return "\n".join(lines)


#: the key of a zoo entry's ``validation`` that names the rows it was scored on
ROWS = "manifest_sha256"


def comparable_rows(entries, default: str | None) -> str | None:
    """The held-out rows (manifest sha256) the ranking compares on: those most entries were
    scored on, the default's where that ties (None: entries published without the record)."""
    counts: dict = {}
    for e in entries.values():
        if e.validation.get("categories"):
            key = e.validation.get(ROWS)
            counts[key] = counts.get(key, 0) + 1
    if not counts:
        return None
    mine = entries[default].validation.get(ROWS) if default in entries else None
    return max(counts, key=lambda k: (counts[k], k == mine))


def rank_text(index) -> str:
    """The entries best first on their validation scores, and which one the rule picks."""
    from models.leaderboard import LATENCY_BUDGET_US, rank, rank_key, within_budget

    entries, _ = load_index(index)
    default = zoo_default(index)
    scored = {n: e.validation.get("categories", {}) for n, e in entries.items()}
    unscored = [n for n, s in scored.items() if not s]
    rows = comparable_rows(entries, default)
    other = [n for n, s in scored.items() if s and entries[n].validation.get(ROWS) != rows]
    order = rank({n: s for n, s in scored.items() if s and n not in other})
    lines = ["rule: min-over-categories balanced accuracy, then ROC-AUC, then max CoM MAE"]
    for i, n in enumerate(order, 1):
        bal, auc, com = rank_key(scored[n])
        lines.append(f"{i}. {n}: min bal. acc. {bal:.3f}, min ROC-AUC {auc:.3f}, CoM {-com:.1f} mm")
    lines += [
        f"-  {n}: not ranked, scored on other rows (manifest "
        f"{str(entries[n].validation.get(ROWS))[:12]}, the others {str(rows)[:12]}): publish it "
        "again with --data on the same held-out rows"
        for n in other
    ]
    lines += [f"-  {n}: no validation scores published" for n in unscored]
    best = order[0] if order else None
    lines.append(f"best on validation: {best or 'none (no entry has validation scores)'}")
    fast = [n for n in order if within_budget(entries[n].inference_us)]
    budget = ", ".join(f"{t:g} us at {b}" for b, t in LATENCY_BUDGET_US.items())
    pick = fast[0] if fast else None
    lines.append(f"best within the latency budget ({budget}): {pick or 'none'}")
    if pick is not None and best is not None and pick != best:
        (b0, a0, c0), (b1, a1, c1) = rank_key(scored[best]), rank_key(scored[pick])
        lines.append(
            f"the faster choice costs: min bal. acc. {b1 - b0:+.3f}, min ROC-AUC {a1 - a0:+.3f}, "
            f"max CoM MAE {c0 - c1:+.1f} mm"
        )
    chosen = pick or best
    lines.append(f"index default: {default}" + ("" if chosen in (None, default) else " (differs)"))
    return "\n".join(lines)


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="models/zoo.py", description="dyncontact model zoo")
    ap.add_argument("--index", default=str(INDEX), help="zoo index YAML (default models/zoo.yaml)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="the leaderboard and the published checkpoints")
    sub.add_parser("rank", help="rank the entries on their validation scores")
    d = sub.add_parser("download", help="fetch, verify and register a checkpoint")
    d.add_argument("name")
    d.add_argument("--base-url", default=None, help="mirror URL or folder ($DYNCONTACT_ZOO_URL)")
    d.add_argument("--tracking-uri", default=None, help="MLflow tracking URI")
    p = sub.add_parser("publish", help="print the zoo.yaml entry of a bundle folder")
    p.add_argument("bundle_dir")
    p.add_argument("name")
    p.add_argument("--version", type=int, default=1)
    p.add_argument("--description", default="", help="default: the bundle's (bundle.json)")
    p.add_argument("--data", default=None, help="dataset folder: add held-out/validation scores")
    p.add_argument(
        "--dtype",
        default="float16",
        help="with --data: store the weights in this precision where it loses nothing measurable "
        "on the data's rows (float16, float32)",
    )
    p.add_argument(
        "--write",
        action="store_true",
        help="put the entry into the index (--index) in place of the one of its name, keeping "
        "its bundled folder, instead of printing it",
    )
    return ap


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        if args.cmd == "list":
            print(list_text(args.index))
        elif args.cmd == "rank":
            print(rank_text(args.index))
        elif args.cmd == "download":
            mv = download_and_register(args.name, args.base_url, args.tracking_uri, args.index)
            print(
                f"fetched and verified {args.name}; registered as {mv.name} version "
                f"{mv.version} (alias champion): models:/{mv.name}@champion"
            )
        else:
            import yaml

            from models.publishing import compact, index_entry, write_entry

            if args.data is not None:
                for k, c in compact(args.bundle_dir, args.data, args.dtype)["categories"].items():
                    flips = c.get("verdict_flips")
                    print(
                        f"category {k}: {c['dtype']} (verdicts flipped: {flips})", file=sys.stderr
                    )
            entry = index_entry(
                args.bundle_dir, args.name, args.version, args.description, data_dir=args.data
            )
            if args.write:
                print(f"{write_entry(args.index, entry)} {args.name} in {args.index}")
            else:
                print(yaml.safe_dump([entry], sort_keys=False))
    except DyncontactError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
