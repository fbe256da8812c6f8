"""The viewer writes a self-contained HTML and a real PNG for every scene."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from planner.contact import Contact
from planner.scenes import make_scene
from planner.viewer import contact_corners, render
from tests.conftest import ROOT

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("name", ["wide_gap", "rubble_corridor"])
def test_render_writes_offline_html_and_png(tmp_path, name):
    env = make_scene(name)
    palm = Contact("left_palm", [0.5, 0.6, 1.2], [np.pi / 2, 0, 0], None)
    path = np.column_stack([np.linspace(0, 1, 5), np.zeros(5), np.full(5, 0.85)])
    html, png = render(
        env,
        tmp_path / "view",
        contacts=[*env.start.contacts, palm],
        com_paths={"predicted": path, "optimized": path + 0.01},
    )
    text = html.read_text()
    assert '<script src="http' not in text and 'src="https://cdn' not in text  # nothing fetched
    assert "plotly.js" in text.lower()
    assert len(text) > 1_000_000  # the plotly bundle is embedded
    assert "left_palm" in text and "optimized" in text
    data = png.read_bytes()
    assert data.startswith(PNG_MAGIC) and len(data) > 20_000


def test_contact_rectangle_lies_in_contact_plane():
    env = make_scene("rubble_field")
    c = env.start["left_foot"]
    q = contact_corners(c, (0.22, 0.135), lift=0.0)
    assert np.allclose((q - c.position) @ c.normal, 0.0, atol=1e-12)
    assert np.linalg.norm(q[0] - q[1]) == pytest.approx(0.22)


def test_show_command(tmp_path):
    out = tmp_path / "scene"
    res = subprocess.run(
        [sys.executable, "planner/show.py", "env=wide_gap", f"out={out}"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert res.returncode == 0, res.stderr
    assert out.with_suffix(".html").exists() and out.with_suffix(".png").exists()
    assert str(out.with_suffix(".html")) in res.stdout
