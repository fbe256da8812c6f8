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

import contextlib
import os
import re
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlparse

import yaml

from datagen.verify import sha256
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
    #: {"split", "data", "categories": {k: {score: value}}} on the bundle's test scenes
    held_out: dict = field(default_factory=dict)
    #: the same on its validation scenes: what the default model is chosen on
    validation: dict = field(default_factory=dict)
    #: {"batch1": us, "batch64": us} per sample (models.timing)
    inference_us: dict = field(default_factory=dict)

    def url(self, f: ZooFile, base: str | None) -> str:
        if f.url and re.match(r"^[a-z]+://", f.url):
            return f.url
        if base is None:
            raise DyncontactError(f"zoo entry {self.name} has no base URL; set ${ENV_URL}")
        rel = f.url or f"{self.name}/{self.version}/{f.name}"
        return base.rstrip("/") + "/" + rel


#: what a zoo entry or file name may be: one path component, never "..", "/" or absolute
SAFE_NAME = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9._-]*$")


class ZooIndexError(DyncontactError):
    """The zoo index is malformed or names an unsafe file path."""


def _safe(name, index: Path, what: str) -> str:
    if not isinstance(name, str) or not SAFE_NAME.match(name) or ".." in name:
        raise ZooIndexError(
            f"{index}: {what} {name!r} is not a plain file name (letters, digits, '._-'; no "
            "'/', '..' or absolute path): a zoo name becomes a path in the cache"
        )
    return name


def load_index(path: str | Path = INDEX) -> tuple[dict[str, ZooEntry], str | None]:
    """({name: ZooEntry}, base_url) from a zoo index YAML.

    Raises:
        ZooIndexError: a missing field, or an entry or file name that is not a plain file name
            (it would place a download outside the cache).
    """
    path = Path(path)
    data = yaml.safe_load(path.read_text())
    entries = {}
    try:
        for e in data.get("models", []):
            name = _safe(e["name"], path, "model name")
            files = tuple(
                ZooFile(_safe(f["name"], path, f"file of {name}"), f["sha256"], f.get("url"))
                for f in e["files"]
            )
            entries[name] = ZooEntry(
                name,
                int(e["version"]),
                e.get("description", ""),
                str(e.get("dataset_version", "")),
                dict(e.get("metrics", {})),
                files,
                e.get("bundled"),
                dict(e.get("held_out") or {}),
                dict(e.get("validation") or {}),
                dict(e.get("inference_us_per_sample") or {}),
            )
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise ZooIndexError(f"{path}: malformed zoo index ({type(exc).__name__}: {exc})") from exc
    return entries, data.get("base_url")


def zoo_default(path: str | Path = INDEX) -> str | None:
    """The index's ``default`` model name (the one chosen on validation scenes), if any."""
    data = yaml.safe_load(Path(path).read_text()) or {}
    return data.get("default")


def cache_root() -> Path:
    """Where downloads go: ``$DYNCONTACT_CACHE``, else ``~/.cache/dyncontact``."""
    return Path(os.environ.get("DYNCONTACT_CACHE", Path.home() / ".cache" / "dyncontact"))


def bundled_folder(entry: ZooEntry) -> Path:
    """The repository folder of a bundled entry, every file checked against the index.

    Raises:
        ZooChecksumError: a file is missing or its hash differs (names the file and both hashes).
    """
    folder = REPO / str(entry.bundled)
    for f in entry.files:
        p = folder / f.name
        got = sha256(p) if p.is_file() else "no file"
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


def _complete(folder: Path, entry: ZooEntry) -> bool:
    return all(
        (folder / f.name).is_file() and sha256(folder / f.name) == f.sha256 for f in entry.files
    )


def download(entry: ZooEntry, base: str | None, cache: str | Path | None = None) -> Path:
    """Download (or copy from a mirror folder) every file of ``entry``, each verified.

    The files go into a hidden staging folder that becomes the cache folder only when every
    file has arrived whole with its checksum; any failure deletes the staging folder, so the
    cache never holds a partial or unverified entry.

    Raises:
        ZooChecksumError: a file's hash differs.
        ZooDownloadError: an HTTP error, a redirect to another host or a truncated transfer.
    """
    import pooch

    from models.download import http_downloader

    dst = Path(cache or cache_root() / "zoo") / entry.name / str(entry.version)
    if _complete(dst, entry):
        return dst
    dst.parent.mkdir(parents=True, exist_ok=True)
    stage = Path(tempfile.mkdtemp(prefix=f".{entry.version}.", suffix=".partial", dir=dst.parent))
    try:
        for f in entry.files:
            url = entry.url(f, base)
            local = _local_path(url) is not None
            try:
                pooch.retrieve(
                    url,
                    known_hash=f"sha256:{f.sha256}",
                    fname=f.name,
                    path=stage,
                    downloader=_copy_downloader if local else http_downloader,
                    progressbar=False,
                )
            except ValueError as exc:
                m = re.search(r"expected (\S+) but got (\S+?)\.", str(exc))
                got = m.group(2) if m else "unknown"
                raise ZooChecksumError(
                    f"{f.name} of zoo model {entry.name}: sha256 mismatch (expected "
                    f"{f.sha256}, got {got}) from {url}; nothing was kept"
                ) from exc
        if not (stage / BUNDLE_FILE).is_file():
            raise DyncontactError(f"zoo model {entry.name}: its files hold no {BUNDLE_FILE}")
        if dst.exists():
            shutil.rmtree(dst)
        os.replace(stage, dst)
    except BaseException:
        shutil.rmtree(stage, ignore_errors=True)
        with contextlib.suppress(OSError):  # leave no empty folders behind either
            dst.parent.rmdir()
        raise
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
        ZooDownloadError: an HTTP error, a redirect to another host or a truncated transfer.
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
    from models.tracking import register_bundle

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
