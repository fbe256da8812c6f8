"""The model zoo command.

    python models/zoo.py list
    python models/zoo.py download NAME [--base-url URL] [--tracking-uri URI]
    python models/zoo.py publish BUNDLE_DIR NAME --version N [--description TEXT]

``download`` fetches a published bundle (a bundled one is its repository folder), verifies every
sha256 and registers it in the MLflow registry under NAME (alias champion). Planning with a zoo
model needs no download: ``planner/run.py planner=learned model=NAME`` finds a zoo name by itself
(:mod:`models.resolve`). ``publish`` prints the zoo.yaml entry (file list and checksums) of a
bundle folder.
"""

from __future__ import annotations

import argparse
import sys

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
                f"fetched and verified {args.name}; registered as {mv.name} version "
                f"{mv.version} (alias champion): models:/{mv.name}@champion"
            )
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
