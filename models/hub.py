"""The model zoo: published bundles listed in models/zoo.yaml, verified by their sha256.

Each entry lists its files with a URL (relative to the zoo's base URL unless absolute) and a
sha256. An entry marked ``bundled:`` ships inside the repository and is used from that folder
(its files checked against the index, nothing copied); other entries are downloaded with pooch
into the user cache (``~/.cache/dyncontact/zoo/<name>/<version>``, or ``$DYNCONTACT_CACHE``). A
downloaded file whose checksum differs is deleted. The base URL comes from, in order: the
``base_url`` argument, ``$DYNCONTACT_ZOO_URL``, the index's ``base_url``; a base that is a local
folder (or ``file://`` URL) is read directly, with the same checks, so a lab can mirror the zoo
on a shared disk.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlparse

import yaml

from planner.bundle import BUNDLE_FILE
from planner.errors import DyncontactError, UnknownChoiceError

INDEX = Path(__file__).resolve().parent / "zoo.yaml"
REPO = Path(__file__).resolve().parents[1]
ENV_URL = "DYNCONTACT_ZOO_URL"


class ZooChecksumError(DyncontactError):
    """A zoo file's sha256 differs from the index (a downloaded one has been deleted)."""


@dataclass(frozen=True)
class ZooFile:
    name: str
    sha256: str
    url: str | None = None


@dataclass(frozen=True)
class ZooEntry:
    name: str
    version: int
    description: str
    dataset_version: str
    metrics: dict = field(default_factory=dict)
    files: tuple[ZooFile, ...] = ()
    bundled: str | None = None

    def url(self, f: ZooFile, base: str | None) -> str:
        if f.url and re.match(r"^[a-z]+://", f.url):
            return f.url
        if base is None:
            raise DyncontactError(f"zoo entry {self.name} has no base URL; set ${ENV_URL}")
        rel = f.url or f"{self.name}/{self.version}/{f.name}"
        return base.rstrip("/") + "/" + rel


def load_index(path: str | Path = INDEX) -> tuple[dict[str, ZooEntry], str | None]:
    """({name: ZooEntry}, base_url) from a zoo index YAML."""
    data = yaml.safe_load(Path(path).read_text())
    entries = {}
    for e in data.get("models", []):
        files = tuple(ZooFile(f["name"], f["sha256"], f.get("url")) for f in e["files"])
        entries[e["name"]] = ZooEntry(
            e["name"],
            int(e["version"]),
            e.get("description", ""),
            str(e.get("dataset_version", "")),
            dict(e.get("metrics", {})),
            files,
            e.get("bundled"),
        )
    return entries, data.get("base_url")


def cache_root() -> Path:
    """Where downloads go: ``$DYNCONTACT_CACHE``, else ``~/.cache/dyncontact``."""
    return Path(os.environ.get("DYNCONTACT_CACHE", Path.home() / ".cache" / "dyncontact"))


def file_sha256(path: Path) -> str:
    with open(path, "rb") as f:
        return hashlib.file_digest(f, "sha256").hexdigest()


def bundled_folder(entry: ZooEntry) -> Path:
    """The repository folder of a bundled entry, every file checked against the index.

    Raises:
        ZooChecksumError: a file is missing or its hash differs (names the file and both hashes).
    """
    folder = REPO / str(entry.bundled)
    for f in entry.files:
        p = folder / f.name
        got = file_sha256(p) if p.is_file() else "no file"
        if got != f.sha256:
            raise ZooChecksumError(
                f"{p} of zoo model {entry.name}: sha256 mismatch (expected {f.sha256}, got "
                f"{got}); restore it with `git checkout {entry.bundled}`"
            )
    return folder


def _local_path(url: str) -> Path | None:
    if url.startswith("file://"):
        return Path(urlparse(url).path)
    if "://" not in url:
        return Path(url)
    return None


def _copy_downloader(url: str, output_file, pooch_obj) -> None:
    """pooch downloader for local files (pooch refuses file:// URLs); hashes are still checked."""
    src = _local_path(url)
    if src is None or not src.is_file():
        raise FileNotFoundError(f"zoo mirror file not found: {url}")
    shutil.copyfile(src, output_file)


def download(entry: ZooEntry, base: str | None, cache: str | Path | None = None) -> Path:
    """Download (or copy from a mirror folder) every file of ``entry``, each verified.

    Raises:
        ZooChecksumError: a file's hash differs (the file is deleted).
    """
    import pooch

    dst = Path(cache or cache_root() / "zoo") / entry.name / str(entry.version)
    dst.mkdir(parents=True, exist_ok=True)
    for f in entry.files:
        url = entry.url(f, base)
        downloader = _copy_downloader if _local_path(url) is not None else None
        try:
            pooch.retrieve(
                url,
                known_hash=f"sha256:{f.sha256}",
                fname=f.name,
                path=dst,
                downloader=downloader,
                progressbar=False,
            )
        except ValueError as exc:
            m = re.search(r"expected (\S+) but got (\S+?)\.", str(exc))
            got = m.group(2) if m else "unknown"
            raise ZooChecksumError(
                f"{f.name} of zoo model {entry.name}: sha256 mismatch (expected {f.sha256}, "
                f"got {got}) from {url}; the file was deleted"
            ) from exc
    if not (dst / BUNDLE_FILE).is_file():
        raise DyncontactError(f"zoo model {entry.name}: its files hold no {BUNDLE_FILE}")
    return dst


def fetch(
    name: str,
    base_url: str | None = None,
    index: str | Path = INDEX,
    cache: str | Path | None = None,
) -> Path:
    """The local, verified bundle folder of zoo entry ``name``.

    A bundled entry is its repository folder; any other entry is downloaded from ``base_url``,
    ``$DYNCONTACT_ZOO_URL`` or the index's base URL.

    Raises:
        UnknownChoiceError: ``name`` is not in the index (the message lists the zoo).
        ZooChecksumError: a file's hash differs (names the file and both hashes).
    """
    entries, index_base = load_index(index)
    if name not in entries:
        raise UnknownChoiceError("zoo model", name, entries)
    entry = entries[name]
    if entry.bundled:
        return bundled_folder(entry)
    return download(entry, base_url or os.environ.get(ENV_URL) or index_base, cache)


def download_and_register(
    name: str,
    base_url: str | None = None,
    tracking_uri: str | None = None,
    index: str | Path = INDEX,
    cache: str | Path | None = None,
):
    """Fetch and verify ``name``, then register it in MLflow under ``name`` (alias champion);
    nothing is registered when a check fails."""
    from models.registry import register_bundle

    folder = fetch(name, base_url, index, cache)
    entry = load_index(index)[0][name]
    return register_bundle(
        folder,
        name,
        "champion",
        tracking_uri,
        tags={
            "source": "zoo",
            "zoo_version": entry.version,
            "dataset_version": entry.dataset_version,
        },
    )


def index_entry(
    bundle_dir: str | Path, name: str, version: int, description: str, url_prefix: str | None = None
) -> dict:
    """A zoo.yaml entry for a bundle folder (file list with sha256), for publishing."""
    import json

    bundle_dir = Path(bundle_dir)
    meta = json.loads((bundle_dir / BUNDLE_FILE).read_text())
    files = []
    for p in sorted(bundle_dir.iterdir()):
        if p.is_file():
            entry = {"name": p.name, "sha256": file_sha256(p)}
            if url_prefix:
                entry["url"] = f"{url_prefix.rstrip('/')}/{p.name}"
            files.append(entry)
    return {
        "name": name,
        "version": version,
        "description": description,
        "dataset_version": meta.get("dataset_version"),
        "metrics": {k: round(float(v), 5) for k, v in meta.get("metrics", {}).items()},
        "files": files,
    }
