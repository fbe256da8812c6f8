"""``make data``: dataset v4 from the DVC remote, or rebuilt, and checked against git either way.

With a DVC remote configured, pulls the ``datagen_v4`` stage's shards; without one, or when the
pull fails, says so in one line and rebuilds them with ``dvc repro datagen_v4`` (which resumes a
partial build), printing a progress line a minute. Then checks the shards against the manifest
committed in git (sha256 and rows of every shard, none missing or extra) and reads each one
(datagen.verify.verify_version); exit status 0 only when both hold.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pyarrow.parquet as pq

from datagen.blas import PINNED_CORETYPE
from datagen.layout import MANIFEST, shard_files
from datagen.verify import listed_shards, verify_version

STAGE = "datagen_v4"
VERSION_DIR = Path("datasets/v4")
NO_REMOTE = "no DVC remote configured (see datasets/README.md); rebuilding v4 with dvc repro"


def dvc_executable() -> str:
    """The ``dvc`` beside this Python (the project's venv), else the one on PATH."""
    here = Path(sys.executable).parent / "dvc"
    return str(here) if here.exists() else (shutil.which("dvc") or "dvc")


def dvc(*args: str, cwd: Path, quiet: bool = True) -> subprocess.CompletedProcess:
    """Run ``dvc args`` in ``cwd`` (captured when ``quiet``)."""
    return subprocess.run([dvc_executable(), *args], cwd=cwd, capture_output=quiet, text=True)


def remotes(root: Path) -> list[str]:
    """Names of the configured DVC remotes (empty when none, or when DVC cannot say)."""
    res = dvc("remote", "list", cwd=root)
    return (
        [ln.split()[0] for ln in res.stdout.splitlines() if ln.strip()]
        if res.returncode == 0
        else []
    )


def shard_table(manifest: dict, key: str = "sha256") -> dict[str, tuple[int, str]]:
    """``{file: (rows, key's checksum)}`` of every shard a manifest lists."""
    return {
        s["file"]: (s["rows"], s.get(key))
        for c in manifest.get("categories", {}).values()
        for s in c["shards"]
    }


def manifest_differences(committed: dict, current: dict, key: str = "sha256") -> list[str]:
    """What differs between two manifests' shards, one line per shard (empty: the same).

    ``key``: ``sha256`` compares the files (a pull); ``labels_sha256`` the rows without their
    solve times (a rebuild, whose timings differ: datagen.schema.labels_sha256).
    """
    a, b = shard_table(committed, key), shard_table(current, key)
    out = [f"{f}: missing (the committed manifest lists it)" for f in sorted(set(a) - set(b))]
    out += [f"{f}: not in the committed manifest" for f in sorted(set(b) - set(a))]
    out += [
        f"{f}: rows, {key} {b[f]} != committed {a[f]}"
        for f in sorted(set(a) & set(b))
        if a[f] != b[f]
    ]
    return out


def fetch(
    root: Path, stage: str = STAGE, version_dir: Path = VERSION_DIR, every_s: float = 60.0
) -> int:
    """Pull or rebuild ``stage``, then check ``version_dir`` (relative to ``root``); exit status.
    A rebuild prints its progress every ``every_s`` seconds (:func:`rebuild`)."""
    manifest = root / version_dir / MANIFEST
    committed = json.loads(manifest.read_text()) if manifest.exists() else None
    names = remotes(root)
    if names:
        pulled = dvc("pull", stage, cwd=root)
        if pulled.returncode != 0:
            last = (pulled.stderr.strip().splitlines() or ["no output"])[-1]
            print(
                f"dvc pull from remote {names[0]!r} failed ({last}); rebuilding v4 with dvc repro",
                flush=True,
            )
            names = []
        else:
            print(f"pulled {stage} from DVC remote {names[0]!r}", flush=True)
    else:
        print(NO_REMOTE, flush=True)
    if not names:
        code = rebuild(root, stage, root / version_dir, committed, every_s)
        if code != 0:
            print(f"error: dvc repro {stage} failed (exit {code})", file=sys.stderr)
            return code
    return check(root / version_dir, committed, "sha256" if names else "labels_sha256")


def rows_on_disk(version_dir: Path) -> int:
    """Rows of the complete shards in ``version_dir`` (their Parquet footers; a shard being
    written is a temporary file until it is complete)."""
    rows = 0
    for path in shard_files(version_dir):
        try:
            rows += pq.ParquetFile(path).metadata.num_rows
        except Exception:  # replaced or removed while read: counted at the next look
            continue
    return rows


def progress_line(rows: int, total: int | None, elapsed_s: float, new_rows: int) -> str:
    """One line of a rebuild's progress: rows so far against the committed build's, the rate of
    this run [rows/s] and the time left at that rate."""
    rate = new_rows / max(elapsed_s, 1e-9)
    line = f"rebuilding: {rows:,} rows"
    if total:
        line += f" of the committed {total:,} ({rows / total:.0%})"
    line += f", {elapsed_s / 60:.0f} min, {rate:.1f} rows/s"
    if total and rate > 0 and rows < total:
        line += f", about {(total - rows) / rate / 60:.0f} min left at this rate"
    return line


def rebuild(
    root: Path, stage: str, version_dir: Path, committed: dict | None, every_s: float
) -> int:
    """``dvc repro stage`` (DVC's output shown), with a :func:`progress_line` every ``every_s``
    seconds: the stage's own runs print nothing until they end (``progress=false``)."""
    proc = subprocess.Popen([dvc_executable(), "repro", stage], cwd=root)
    t0, start = time.monotonic(), rows_on_disk(version_dir)
    total = committed.get("rows") if committed else None
    while True:
        try:
            return proc.wait(timeout=every_s)
        except subprocess.TimeoutExpired:
            rows = rows_on_disk(version_dir)
            print(progress_line(rows, total, time.monotonic() - t0, rows - start), flush=True)


def check(version_dir: Path, committed: dict | None, key: str = "sha256") -> int:
    """Shards of ``version_dir`` against the committed manifest (by ``key``, see
    :func:`manifest_differences`) and against their own (every file); exit status.

    A rebuild computed with other BLAS kernels than the pinned ones (datagen.blas) is checked
    against the committed reference build of its kernels (:func:`kernel_reference`) where there
    is one: the rows' last bits differ between kernels, and through them some branches of the
    search (v4 at n = 48,000 on Haswell kernels: 39 of 323 shards hold other row counts).
    """
    problems = [f"{f}: {why}" for f, why in verify_version(version_dir)]
    current = None
    if committed is None:
        print(f"{version_dir}: no committed {MANIFEST}; checked against the rebuilt one only")
    else:
        current = json.loads((version_dir / MANIFEST).read_text())
        if key == "labels_sha256" and not pinned(current):
            committed = kernel_reference(version_dir, current) or committed
        problems += manifest_differences(committed, current, key)
    for p in problems:
        print(f"BAD {version_dir}/{p}", file=sys.stderr)
    if problems:
        if current is not None and key == "labels_sha256":
            print(kernel_hint(current), file=sys.stderr)
        print(f"{version_dir}: {len(problems)} problem(s); see datasets/README.md", file=sys.stderr)
        return 1
    rows = json.loads((version_dir / MANIFEST).read_text())["rows"]
    print(f"{version_dir}: {rows} rows, every shard as in the committed manifest ({key}, rows)")
    return 0


def kernels(manifest: dict) -> set[str]:
    """The BLAS kernels a manifest's shards say they were computed with."""
    return {str(e.get("blas_kernel", "not recorded")) for _, e in listed_shards(manifest).values()}


def kernel_reference(version_dir: Path, current: dict) -> dict | None:
    """The committed reference build of the kernels a rebuild ran (``_manifest-<kernels>.json``
    beside the shards), or None. Other kernels change the rows' last bits, and with them some of
    the search's branch choices, so such a rebuild is checked bit for bit against a build of its
    own kernels, not against the pinned one."""
    ran = kernels(current)
    if len(ran) != 1:
        return None
    (kernel,) = ran
    path = version_dir / MANIFEST.replace(".json", f"-{kernel}.json")
    if not path.exists():
        return None
    print(f"{version_dir}: rebuilt with BLAS kernels {kernel}: checked against {path.name}")
    return json.loads(path.read_text())


def pinned(manifest: dict) -> bool:
    """Whether every shard of a manifest says it was computed with the pinned kernels."""
    return all(e.get("blas_kernel") == PINNED_CORETYPE for _, e in listed_shards(manifest).values())


def kernel_hint(manifest: dict) -> str:
    """Which BLAS kernels a rebuild's shards (its ``manifest``) were computed with, against the
    pinned ones."""
    return (
        f"rebuilt with BLAS kernels {', '.join(sorted(kernels(manifest)))}; v4 was labelled with "
        f"{PINNED_CORETYPE} (datagen.blas): rows computed with other kernels (a CPU without "
        "AVX-512, or DYNCONTACT_KEEP_BLAS=1) differ in their last bits and cannot match its "
        "labels_sha256; a build of other kernels is checked against _manifest-<kernels>.json "
        "where one is committed"
    )


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--root", default=".", help="the project checkout (where dvc.yaml is)")
    ap.add_argument(
        "--every", type=float, default=60.0, help="seconds between a rebuild's progress lines"
    )
    args = ap.parse_args(argv)
    return fetch(Path(args.root).resolve(), every_s=args.every)


if __name__ == "__main__":
    sys.exit(main())
