"""The model zoo command.

    python models/zoo.py list
    python models/zoo.py download NAME [--base-url URL] [--tracking-uri URI]
    python models/zoo.py publish BUNDLE_DIR NAME --version N [--description TEXT]
    python models/zoo.py bound BUNDLE_DIR DATA_DIR

``download`` fetches a published bundle, verifies every sha256 and registers it in the MLflow
registry under NAME (alias champion), so that ``planner/run.py planner=learned model=NAME`` finds
it. ``publish`` prints the zoo.yaml entry (file list and checksums) of a bundle folder.
``bound`` adds the largest trained objective to a bundle trained before training stored it
(:func:`models.bundling.bound_objectives`); the weights are unchanged.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # run from anywhere

from models.hub import INDEX, download_and_register, index_entry, load_index
from planner.errors import DyncontactError


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="models/zoo.py", description="dyncontact model zoo")
    ap.add_argument("--index", default=str(INDEX), help="zoo index YAML (default models/zoo.yaml)")
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("list", help="list the published checkpoints")
    d = sub.add_parser("download", help="fetch, verify and register a checkpoint")
    d.add_argument("name")
    d.add_argument("--base-url", default=None, help="mirror URL or folder ($DYNCONTACT_ZOO_URL)")
    d.add_argument("--tracking-uri", default=None, help="MLflow tracking URI")
    p = sub.add_parser("publish", help="print the zoo.yaml entry of a bundle folder")
    p.add_argument("bundle_dir")
    p.add_argument("name")
    p.add_argument("--version", type=int, default=1)
    p.add_argument("--description", default="")
    b = sub.add_parser("bound", help="bound a bundle's objective by its training data's largest")
    b.add_argument("bundle_dir")
    b.add_argument("data_dir", help="the dataset version folder the bundle was trained on")
    args = ap.parse_args(argv)
    try:
        if args.cmd == "list":
            entries, base = load_index(args.index)
            for e in entries.values():
                size = f"{len(e.files)} files"
                where = "bundled in the repository" if e.bundled else (base or "no base URL")
                print(f"{e.name} v{e.version} (dataset {e.dataset_version}, {size}, {where})")
                print(f"    {e.description}")
                for k, v in e.metrics.items():
                    print(f"    {k}: {v}")
        elif args.cmd == "download":
            mv = download_and_register(args.name, args.base_url, args.tracking_uri, args.index)
            print(
                f"downloaded and verified {args.name}; registered as {mv.name} version "
                f"{mv.version} (alias champion): models:/{mv.name}@champion"
            )
        elif args.cmd == "bound":
            from models.bundling import bound_objectives

            for k, v in bound_objectives(args.bundle_dir, args.data_dir).items():
                print(f"category {k}: objective_log1p_max {v:.4f}")
        else:
            import yaml

            entry = index_entry(args.bundle_dir, args.name, args.version, args.description)
            print(yaml.safe_dump([entry], sort_keys=False))
    except DyncontactError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
