"""The dataset card's one-line loads (datasets/README.md, ``## How to load``) run as written, from
the repository root, and load the committed held-out rows split by split."""

from __future__ import annotations

import json
import re
import subprocess
import sys

from datagen.layout import MANIFEST
from planner.transitions import FEATURE_DIMS
from tests.conftest import ROOT, subprocess_env

CARD = ROOT / "datasets" / "README.md"
HELDOUT = ROOT / "datasets" / "v4-heldout"
SECTION = "## How to load"

#: run after the card's blocks, in their namespace: what they loaded, as JSON
REPORT = """
import json as _json
print(_json.dumps({
    "val": val.num_rows,
    "val_categories": sorted(set(val.column("category").to_pylist())),
    "test": test.num_rows,
    "test_splits": sorted(set(test.column("split").to_pylist())),
    "val7": len(val7),
    "val7_categories": sorted(set(val7["category"].astype(int))),
    "val7_splits": sorted(set(val7["split"].astype(str))),
    "val7_sizes": sorted({len(x) for x in val7["x"]}),
    "hf": {name: part.num_rows for name, part in heldout.items()},
}))
"""


def card_blocks() -> list[str]:
    """The ```python blocks of the card's ``## How to load`` section, in order."""
    text = CARD.read_text()
    assert SECTION in text, f"{CARD}: no {SECTION!r} section"
    section = text.split(SECTION, 1)[1]
    section = re.split(r"^#{1,2} ", section, maxsplit=1, flags=re.M)[0]
    blocks = re.findall(r"^```python\n(.*?)^```", section, flags=re.M | re.S)
    assert len(blocks) >= 3, f"{CARD}: {SECTION} has {len(blocks)} python blocks"
    return blocks


def test_the_cards_loads_run_as_written(tmp_path):
    env = {
        **subprocess_env(),
        "HF_DATASETS_CACHE": str(tmp_path / "hf-datasets"),
        "HF_HOME": str(tmp_path / "hf-home"),
        "HF_HUB_OFFLINE": "1",
    }
    code = "\n".join([*card_blocks(), REPORT])
    res = subprocess.run(
        [sys.executable, "-c", code],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert res.returncode == 0, res.stderr[-3000:]
    got = json.loads(res.stdout.strip().splitlines()[-1])
    manifest = json.loads((HELDOUT / MANIFEST).read_text())
    rows = {split: entry["rows"] for split, entry in manifest["splits"].items()}
    assert rows["val"] > 0 and rows["test"] > 0 and sum(rows.values()) == manifest["rows"]
    assert got["val"] == rows["val"] and got["test"] == rows["test"]
    assert got["val_categories"] == sorted(int(k) for k in manifest["categories"])
    assert got["test_splits"] == ["test"]
    val7 = sum(
        s["rows"]
        for s in manifest["categories"]["7"]["shards"]
        if s["file"].startswith("split=val/category=7/")
    )
    assert got["val7"] == val7 > 0
    assert got["val7_categories"] == [7] and got["val7_splits"] == ["val"]
    assert got["val7_sizes"] == [FEATURE_DIMS[7]]
    assert got["hf"] == {"validation": rows["val"], "test": rows["test"]}
