"""A rebuild on another machine repeats dataset v4's rows: the BLAS kernels are pinned
(datagen.blas), and the committed held-out rows of a scene come back bit for bit."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from datagen.blas import DECIDED, ENV, KEEP, PINNED_CORETYPE, cpu_has_avx512, pin
from datagen.fetch import kernel_hint
from datagen.layout import MANIFEST, shard_files
from tests.conftest import ROOT, subprocess_env

HELDOUT = ROOT / "datasets" / "v4-heldout"
#: the columns a rebuild must repeat (all but the solve time)
COMPARED = ("x", "feasible", "objective", "com", "com_vel", "status", "iterations")


def fresh_env(**env: str) -> dict[str, str]:
    """A child's environment as a shell gives it: no kernel decision inherited from this test
    process (which imported datagen after numpy, so it pinned nothing)."""
    out = subprocess_env()
    out.pop(DECIDED, None)
    return {**out, **env}


def _python(code: str, **env: str) -> str:
    out = subprocess.run(
        [sys.executable, "-c", code],
        env=fresh_env(**env),
        capture_output=True,
        text=True,
        check=True,
        timeout=120,
    )
    return out.stdout.strip()


def test_pin_needs_avx512_and_an_unloaded_numpy(tmp_path):
    avx, plain = tmp_path / "avx", tmp_path / "plain"
    avx.write_text("processor : 0\nflags : fpu sse2 avx2 avx512f avx512dq avx512bw avx512vl\n")
    plain.write_text("processor : 0\nflags : fpu sse2 avx2\n")
    assert cpu_has_avx512(avx) and not cpu_has_avx512(plain)
    assert not cpu_has_avx512(tmp_path / "missing")
    # this process has numpy loaded: its kernels are fixed, so nothing is set for its children
    env = {ENV: "Haswell"}
    assert pin(env, avx) == "Haswell" and env == {ENV: "Haswell", DECIDED: "1"}
    assert pin({}, plain) is None
    # a child of a process that decided follows it
    assert pin({ENV: "Haswell", DECIDED: "1"}, avx) == "Haswell"


def test_importing_datagen_pins_the_kernels_before_numpy_loads():
    """The generator's processes run the pinned kernels over the environment's choice (these
    machines set OPENBLAS_CORETYPE=Haswell), unless DYNCONTACT_KEEP_BLAS=1 keeps it."""
    code = "import os, datagen, datagen.blas as b; print(os.environ.get(b.ENV), b.kernel())"
    pinned = _python(code, **{ENV: "Haswell", KEEP: "0"}).split()
    kept = _python(code, **{ENV: "Haswell", KEEP: "1"}).split()
    followed = _python(code, **{ENV: "Haswell", DECIDED: "1"}).split()
    assert kept[0] == "Haswell" and followed == kept  # the environment's choice stays
    if cpu_has_avx512():
        assert pinned == [PINNED_CORETYPE, PINNED_CORETYPE]
        assert kept[1] == "Haswell"  # an x86-64 OpenBLAS runs the kernels it is told to
    else:
        assert pinned == kept


def _rows(table: pa.Table, scenes: set[int]) -> dict[str, list]:
    keep = np.isin(np.asarray(table["scene_seed"].to_pylist()), list(scenes))
    t = table.filter(pa.array(keep))
    return {c: t[c].to_pylist() for c in COMPARED}


def test_a_rebuild_repeats_the_committed_held_out_rows(tmp_path):
    """Category 9's work unit 0 explores a test or validation scene, whose rows are committed in
    datasets/v4-heldout. ``datagen/run.py`` regenerates the unit; with the pinned kernels every
    compared value is equal bit for bit, and with other kernels within round-off."""
    res = subprocess.run(
        [
            sys.executable,
            "datagen/run.py",
            "category=9",
            "n=48",
            "version=v4",
            "workers=1",
            f"out_dir={tmp_path}",
            "shard_size=48",
            "progress=false",
        ],
        cwd=ROOT,
        env=fresh_env(),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    (shard,) = (tmp_path / "v4" / "category=9").glob("part-*.parquet")
    new = pq.read_table(shard)
    kernel = json.loads((tmp_path / "v4" / MANIFEST).read_text())["categories"]["9"]
    kernel = kernel["shards"][0]["blas_kernel"]
    assert f"BLAS kernels: {kernel}" in res.stdout
    old = pa.concat_tables([pq.read_table(p) for p in shard_files(HELDOUT, 9)])
    scenes = set(new["scene_seed"].to_pylist()) & set(old["scene_seed"].to_pylist())
    a, b = _rows(new, scenes), _rows(old.filter(pa.compute.equal(old["unit"], 0)), scenes)
    assert len(a["feasible"]) >= 40 and len(a["feasible"]) == len(b["feasible"])
    assert a["feasible"] == b["feasible"] and a["status"] == b["status"]
    if kernel == PINNED_CORETYPE:
        assert all(a[c] == b[c] for c in COMPARED)
        return
    for c in ("x", "objective", "com", "com_vel"):
        for u, v in zip(a[c], b[c], strict=True):
            assert (u is None) == (v is None)
            if u is not None:
                np.testing.assert_allclose(u, v, rtol=1e-9, atol=1e-12)


UNIT = """
import datagen, json, numpy as np
from datagen.blas import kernel
from datagen.unit import UnitTask, run_unit
from datagen.run import generator_config
from hydra import compose, initialize_config_dir
with initialize_config_dir(config_dir="{conf}", version_base="1.3"):
    cfg = generator_config(compose("generate", overrides=["category=9"]))
res = run_unit(UnitTask(9, 0, 6, cfg))
cols = {cols}
rows = [{{c: np.asarray(r[c]).tolist() for c in cols}} for r in res.rows]
print(json.dumps({{"kernel": kernel(), "rows": rows}}))
"""


def _unit_six(**env: str) -> tuple[str, dict[str, list]]:
    code = UNIT.format(conf=ROOT / "conf", cols=(*COMPARED, "scene_seed"))
    out = json.loads(_python(code, **env))
    rows = {c: [r[c] for r in out["rows"]] for c in (*COMPARED, "scene_seed")}
    return out["kernel"], rows


@pytest.mark.skipif(not cpu_has_avx512(), reason="the pinned kernels need AVX-512")
def test_the_pin_is_what_repeats_the_rows():
    """Category 9's unit 6 (a held-out scene) is where the kernels part: with the pinned ones
    its rows are the committed rows bit for bit; with this machine's Haswell kernels half of its
    rows differ in their last bits (and every one within round-off)."""
    old = pa.concat_tables([pq.read_table(p) for p in shard_files(HELDOUT, 9)])
    old = old.filter(pa.compute.equal(old["unit"], 6))
    kernel, pinned = _unit_six(**{KEEP: "0"})
    assert kernel == PINNED_CORETYPE
    b = _rows(old, set(pinned["scene_seed"]))
    assert len(b["x"]) >= 40 and all(pinned[c] == b[c] for c in COMPARED)
    kernel, kept = _unit_six(**{ENV: "Haswell", KEEP: "1"})
    assert kernel == "Haswell" and kept["feasible"] == b["feasible"]
    differ = sum(u != v for u, v in zip(kept["x"], b["x"], strict=True))
    assert differ >= 5
    for u, v in zip(kept["objective"], b["objective"], strict=True):
        assert (u is None) == (v is None) and (u is None or abs(u - v) <= 1e-9 * abs(v))


def test_a_mismatched_rebuild_names_its_kernels():
    shards = [{"file": "a", "blas_kernel": "Haswell"}, {"file": "b"}]
    hint = kernel_hint({"categories": {"0": {"shards": shards}}})
    assert "Haswell, not recorded" in hint and PINNED_CORETYPE in hint


@pytest.mark.parametrize(
    ("flags", "has"),
    [
        ("avx512f avx512bw avx512dq avx512vl", True),
        ("avx512f avx512cd avx512er avx512pf", False),  # a Xeon Phi: no SkylakeX kernels
        ("avx512f_x avx512bw_x avx512dq_x avx512vl_x avx2", False),  # words, not prefixes
    ],
)
def test_cpu_flags_are_read_as_words(tmp_path, flags, has):
    info = tmp_path / "cpuinfo"
    info.write_text(f"processor\t: 0\nflags\t\t: fpu {flags}\n")
    assert cpu_has_avx512(info) == has


def _perturb(shard, column: str, row: int, factor: float | None = None) -> None:
    """Rewrite one value of a shard in place (scaled by ``factor``, or a verdict flipped), with
    its metadata and labels hash, and its version's manifest rebuilt."""
    from datagen.schema import with_labels_sha256
    from datagen.shards import DatasetVersion

    t = pq.read_table(shard)
    values = t.column(column).to_pylist()
    values[row] = (not values[row]) if factor is None else values[row] * factor
    i = t.column_names.index(column)
    t = t.set_column(i, column, pa.array(values, type=t.schema.field(column).type))
    pq.write_table(with_labels_sha256(t.replace_schema_metadata(t.schema.metadata)), shard)
    version = shard.parent.parent
    DatasetVersion(version.parent, version.name).write_manifest()


def test_a_rebuild_on_other_kernels_is_checked_against_its_kernels_reference(
    tmp_path, capsys, monkeypatch
):
    """``make data``'s check (datagen.fetch.check) of a rebuild whose shards say they were
    computed with other kernels than the pinned ones: bit for bit against the committed
    reference of those kernels (``_manifest-Haswell.json``) where there is one, so a value moved
    by 1e-15 relative fails, naming the shard; without a reference it fails against the pinned
    build, saying which kernels ran."""
    from datagen.fetch import check
    from datagen.run import run
    from tests.conftest import generate_config

    # the shards say what a machine without the pinned kernels writes, whatever this one runs
    monkeypatch.setattr("datagen.blas.kernel", lambda: "Haswell")
    run(generate_config(tmp_path, "category=0", "n=8", "shard_size=8", "workers=1"))
    version = tmp_path / "v4"
    reference = json.loads((version / MANIFEST).read_text())
    pinned_build = json.loads(json.dumps(reference))
    for s in pinned_build["categories"]["0"]["shards"]:
        s["labels_sha256"], s["blas_kernel"] = "0" * 64, PINNED_CORETYPE
    assert check(version, pinned_build, "labels_sha256") == 1  # no reference of its kernels
    err = capsys.readouterr().err
    assert "category=0/part-00000.parquet: rows, labels_sha256" in err
    assert "rebuilt with BLAS kernels Haswell" in err
    (version / "_manifest-Haswell.json").write_text(json.dumps(reference))
    assert check(version, pinned_build, "labels_sha256") == 0
    out = capsys.readouterr().out
    assert "checked against _manifest-Haswell.json" in out
    assert "every shard as in the committed manifest" in out
    (shard,) = (version / "category=0").glob("part-*.parquet")
    row = pq.read_table(shard).column("feasible").to_pylist().index(True)
    _perturb(shard, "objective", row, 1 + 1e-15)
    assert check(version, pinned_build, "labels_sha256") == 1
    assert "category=0/part-00000.parquet: rows, labels_sha256" in capsys.readouterr().err
