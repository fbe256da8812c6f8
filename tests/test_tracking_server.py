"""A real tracking server: ``mlflow server`` on 127.0.0.1 (SQLite backend, local artifact root),
a tiny model trained against it over HTTP and registered there, and the planner loading models
by name from it (:func:`models.resolve.resolve_model` with an ``http://`` tracking URI)."""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

from tests.conftest import CONF, ROOT

TINY = ROOT / "tests" / "data" / "v4"
START_TIMEOUT_S = 240  # a loaded 2-core machine; an idle one starts it in about 10 s


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """``mlflow server`` in its own process group, stopped (group and all) at the end."""
    tmp = tmp_path_factory.mktemp("mlflow-server")
    port = free_port()
    env = dict(os.environ, MLFLOW_SERVER_ENABLE_JOB_EXECUTION="false")
    env["MLFLOW_DISABLE_TELEMETRY"] = env["DO_NOT_TRACK"] = "true"
    cmd = [
        str(Path(sys.executable).with_name("mlflow")),
        "server",
        "--backend-store-uri",
        f"sqlite:///{tmp}/server.db",
        "--artifacts-destination",
        str(tmp / "artifacts"),
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--workers",
        "1",
    ]
    log = open(tmp / "server.log", "wb")  # closed in the finally below, after the server
    proc = subprocess.Popen(cmd, cwd=tmp, env=env, stdout=log, stderr=log, start_new_session=True)
    url = f"http://127.0.0.1:{port}"
    t0 = time.monotonic()
    try:
        while True:
            try:
                with urllib.request.urlopen(f"{url}/health", timeout=2) as r:
                    if r.status == 200:
                        break
            except OSError:
                pass
            assert proc.poll() is None, (tmp / "server.log").read_text()[-3000:]
            assert time.monotonic() - t0 < START_TIMEOUT_S, "mlflow server did not start"
            time.sleep(0.2)
        print(f"\nmlflow server up at {url} in {time.monotonic() - t0:.1f} s")
        yield {"uri": url, "dir": tmp}
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)
        log.close()


def cfg(name: str, *overrides: str):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose(name, overrides=list(overrides))


def test_train_register_and_plan_against_a_server(server, tmp_path, monkeypatch):
    from models.fit import train_category
    from models.register import register
    from models.resolve import resolve_model
    from models.zoo_index import download_and_register
    from planner.bundle import BundleError, load_bundle
    from planner.errors import UnknownChoiceError
    from planner.run import run

    uri = server["uri"]
    monkeypatch.setenv("DYNCONTACT_CACHE", str(tmp_path / "cache"))
    monkeypatch.chdir(tmp_path)
    t0 = time.monotonic()
    trained = train_category(
        cfg(
            "train",
            "category=4",
            f"data={TINY}",
            "max_epochs=1",
            "train.batch_size=128",
            f"mlflow.tracking_uri={uri}",
            f"train.checkpoint_root={tmp_path}/ck",
        )
    )
    reg = register(cfg("register", "name=cdyn-srv", f"data={TINY}", f"mlflow.tracking_uri={uri}"))
    assert str(reg["version"]) == "1" and reg["runs"] == {4: trained["run_id"]}
    folder = resolve_model("cdyn-srv", uri)
    assert folder.is_relative_to(tmp_path / "cache" / "registry")
    bundle = load_bundle(folder)
    assert bundle.categories == (4,)
    plan = [
        "env=rubble_field",
        "+env.rows=3",
        "+env.goal_x=1.2",
        "planner=learned",
        f"mlflow.tracking_uri={uri}",
        "+planner.max_expansions=60",
        "viewer=false",
        f"out={tmp_path}/plan.json",
    ]
    # an unknown name through planner/run.py: the error lists the server's models and the zoo's
    with pytest.raises(UnknownChoiceError, match=r"cdyn-srv \(registered in http://127") as err:
        run(cfg("plan", *plan, "model=cdyn-nope"))
    assert "cdyn-v4-resmlp (zoo)" in str(err.value)
    # the planner finds the one-category model by name on the server, and refuses it
    with pytest.raises(BundleError, match=r"cdyn-srv.*lacks categories \[0, 1, 2, 3, 5"):
        run(cfg("plan", *plan, "model=cdyn-srv"))
    # the default model registered on the server: a bare name resolves there before the zoo
    download_and_register("cdyn-v4-resmlp", tracking_uri=uri)
    data = run(cfg("plan", *plan, "model=cdyn-v4-resmlp"))
    assert data["solutions"] and data["model"] == "cdyn-v4-resmlp"
    assert resolve_model("cdyn-v4-resmlp", uri).is_relative_to(tmp_path / "cache" / "registry")
    print(
        f"over HTTP in {time.monotonic() - t0:.1f} s: trained run {trained['run_id']}, "
        f"registered cdyn-srv v{reg['version']}, resolved it to {folder}; the planner refused "
        f"it by name (category 4 only), listed the server's names for an unknown one "
        f"({err.value}), and planned with cdyn-v4-resmlp registered on the "
        f"server: {data['message']}"
    )
