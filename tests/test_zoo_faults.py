"""Zoo downloads from a real HTTP server on 127.0.0.1 that misbehaves: a checksum mismatch, a
truncated file, a truncated transfer, an HTTP error and a redirect to another host are each
refused with nothing cached or registered; unsafe file names in the index are refused."""

from __future__ import annotations

import http.server
import shutil
import threading
from pathlib import Path

import pytest
import yaml

from models.download import ZooDownloadError
from models.zoo_index import INDEX, REPO, ZooChecksumError, ZooIndexError, fetch, load_index

NAME = "cdyn-v4-resmlp"
#: the file the server breaks: late in the list, so earlier files have already arrived
VICTIM = "cat6_regressor.npz"


class Handler(http.server.SimpleHTTPRequestHandler):
    """Serves the zoo folder; ``server.fault`` says how to break requests for ``VICTIM``."""

    def log_message(self, *args):  # keep pytest's output readable
        pass

    def do_GET(self):
        fault = self.server.fault
        if not self.path.endswith(VICTIM) or self.path.startswith("/moved/") or fault is None:
            return super().do_GET()
        body = Path(self.translate_path(self.path)).read_bytes()
        if fault == "http-error":
            return self.send_error(503, "Service Unavailable")
        if fault in ("redirect-other-host", "redirect-same-host"):
            host = "localhost" if fault == "redirect-other-host" else "127.0.0.1"
            self.send_response(302)
            self.send_header("Location", f"http://{host}:{self.server.server_port}/moved/{VICTIM}")
            self.end_headers()
            return None
        if fault == "checksum":
            body = body[:-16] + b"0" * 16
        elif fault == "truncated-file":
            body = body[: len(body) // 2]
        self.send_response(200)
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        if fault == "truncated-transfer":  # promise every byte, send half, hang up
            self.wfile.write(body[: len(body) // 2])
            self.close_connection = True
            return None
        self.wfile.write(body)
        return None


@pytest.fixture
def zoo_server(tmp_path):
    entry = load_index()[0][NAME]
    root = tmp_path / "served"
    shutil.copytree(REPO / entry.bundled, root / NAME / str(entry.version))
    (root / "moved").mkdir()
    shutil.copy(REPO / entry.bundled / VICTIM, root / "moved" / VICTIM)

    def handler(*args, **kw):
        return Handler(*args, directory=str(root), **kw)

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    server.fault = None
    threading.Thread(target=server.serve_forever, daemon=True).start()
    index = yaml.safe_load(INDEX.read_text())
    index["base_url"] = f"http://127.0.0.1:{server.server_port}"
    for e in index["models"]:
        e.pop("bundled", None)
    (tmp_path / "zoo.yaml").write_text(yaml.safe_dump(index))
    yield server, tmp_path / "zoo.yaml"
    server.shutdown()
    server.server_close()


FAULTS = {
    "checksum": (ZooChecksumError, rf"{VICTIM} of zoo model {NAME}: sha256 mismatch"),
    "truncated-file": (ZooChecksumError, rf"{VICTIM} of zoo model {NAME}: sha256 mismatch"),
    "truncated-transfer": (ZooDownloadError, rf"{VICTIM}: truncated transfer"),
    "http-error": (ZooDownloadError, rf"{VICTIM}: HTTP 503"),
    "redirect-other-host": (ZooDownloadError, r"redirected to another host \(http://localhost:"),
}


@pytest.mark.parametrize("fault", FAULTS)
def test_bad_download_keeps_and_registers_nothing(zoo_server, tmp_path, fault):
    from models.zoo_index import download_and_register

    server, index = zoo_server
    server.fault = fault
    cache = tmp_path / "cache"
    error, message = FAULTS[fault]
    with pytest.raises(error, match=message) as err:
        download_and_register(
            NAME, tracking_uri=f"sqlite:///{tmp_path}/mlflow.db", index=index, cache=cache
        )
    left = [str(p.relative_to(cache)) for p in cache.rglob("*") if p.is_file()]
    assert left == []  # not the victim, nor the files that arrived before it
    assert not (tmp_path / "mlflow.db").exists()  # registering never started
    print(
        f"\n{fault}: refused ({type(err.value).__name__}: {err.value}); cache files: {left}, "
        "no MLflow store created"
    )


def test_redirect_on_the_same_host_is_followed(zoo_server, tmp_path):
    server, index = zoo_server
    server.fault = "redirect-same-host"
    folder = fetch(NAME, index=index, cache=tmp_path / "cache")
    assert (folder / VICTIM).read_bytes() == (REPO / "models/zoo" / NAME / VICTIM).read_bytes()
    print("\nredirect to the same host: followed, file verified")


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("file", "../cat0_classifier.npz"),
        ("file", "/etc/passwd"),
        ("file", "sub/cat0_classifier.npz"),
        ("file", ".."),
        ("name", "../../outside"),
        ("name", "a/b"),
    ],
)
def test_unsafe_names_in_the_index_are_refused(tmp_path, field, value):
    index = yaml.safe_load(INDEX.read_text())
    entry = index["models"][0]
    entry.pop("bundled", None)
    if field == "file":
        entry["files"][0]["name"] = value
    else:
        entry["name"] = value
    path = tmp_path / "zoo.yaml"
    path.write_text(yaml.safe_dump(index))
    with pytest.raises(ZooIndexError, match="is not a plain file name") as err:
        fetch(NAME, index=path, base_url=str(tmp_path), cache=tmp_path / "cache")
    assert str(path) in str(err.value) and repr(value) in str(err.value)
    assert not (tmp_path / "cache").exists()
    print(f"\nzoo.yaml {field} {value!r}: refused: {err.value}")
