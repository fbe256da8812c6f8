"""planner.forced: the forced CoM acceleration of a stance against its closed form, its
frame equivariance, and the physics features of the transition categories."""

from __future__ import annotations

import numpy as np
import pytest

from planner.bundle import ModelBundle
from planner.forced import (
    G,
    forced_acceleration,
    physics_features,
    physics_spec,
    pyramid_rays,
)
from planner.geometry import rpy_to_matrix
from planner.transitions.categories import CATEGORIES
from tests.problems import write_bundle_json

MU = 0.5
PHI = np.arctan(MU / np.sqrt(2.0))  # the inner pyramid's half-angle along its axes


def slope(pitch: float, yaw: float = 0.0) -> np.ndarray:
    return rpy_to_matrix(np.array([0.0, pitch, yaw]))


def test_flat_and_gentle_stances_stand_still_and_no_contact_falls():
    assert np.allclose(forced_acceleration([slope(0.0), slope(0.0)], MU), 0.0, atol=1e-12)
    assert np.allclose(forced_acceleration([slope(0.9 * PHI)], MU), 0.0, atol=1e-12)
    np.testing.assert_allclose(forced_acceleration([], MU), [0.0, 0.0, -G])


@pytest.mark.parametrize("pitch", [0.4, 0.6, 0.8, -0.6])
def test_a_steep_slope_forces_g_sin_of_the_excess_angle(pitch):
    """Past the pyramid's edge, the achievable force nearest to vertical lies on the edge at
    |pitch| - phi from it: the unit weight is off by sin(|pitch| - phi), at right angles to that
    edge, so the acceleration has size g sin(|pitch| - phi), in the slope's vertical plane,
    pointing down the slope."""
    a = forced_acceleration([slope(pitch)], MU)
    assert np.linalg.norm(a) == pytest.approx(G * np.sin(abs(pitch) - PHI), rel=1e-9)
    assert a[1] == pytest.approx(0.0, abs=1e-12)
    edge = np.array([np.sin(np.sign(pitch) * (abs(pitch) - PHI)), 0.0, np.cos(abs(pitch) - PHI)])
    assert np.dot(a, edge) == pytest.approx(0.0, abs=1e-9)  # perpendicular to the edge force
    normal = slope(pitch)[:, 2]
    assert np.sign(a[0]) == np.sign(normal[0])  # down the slope: the way its normal leans


def test_facing_slopes_cancel_and_the_result_turns_with_the_stance():
    assert np.allclose(forced_acceleration([slope(0.8), slope(-0.8)], MU), 0.0, atol=1e-9)
    rng = np.random.default_rng(0)
    rots = [rpy_to_matrix(rng.uniform(-0.9, 0.9, 3)) for _ in range(2)]
    a = forced_acceleration(rots, MU)
    yaw = rpy_to_matrix(np.array([0.0, 0.0, 1.1]))  # gravity is yaw-invariant
    np.testing.assert_allclose(forced_acceleration([yaw @ r for r in rots], MU), yaw @ a, atol=1e-9)
    # no force can do better than the returned one: random pyramid forces stay farther
    gen = np.hstack([r @ pyramid_rays(MU) for r in rots])
    for lam in rng.uniform(0.0, 1.0, size=(200, gen.shape[1])):
        assert np.linalg.norm(G * (gen @ lam - [0, 0, 1])) >= np.linalg.norm(a) - 1e-9


def test_physics_features_read_the_category_stances_from_the_features():
    """Category 0 (move a foot): the held stance is the right foot alone, the final one adds
    the new left foot. A right foot on a steep slope is forced; a flat new foot cancels it."""
    cat = CATEGORIES[0]
    names = cat.feature_names()
    spec = physics_spec(names, cat.held, cat.final)
    x = np.zeros((2, len(names)))
    x[:, names.index("right_foot.pitch")] = 0.8
    x[1, names.index("new_left_foot.pitch")] = -0.8  # the other way: the final stance stands
    f = physics_features(x, spec)
    want = forced_acceleration([slope(0.8)], MU)
    np.testing.assert_allclose(f[:, :3], [want, want], atol=1e-12)
    np.testing.assert_allclose(f[0, 3:], forced_acceleration([slope(0.8), slope(0.0)], MU))
    np.testing.assert_allclose(f[1, 3:], 0.0, atol=1e-9)
    assert spec["held"] == [[names.index(f"right_foot.{a}") for a in ("roll", "pitch", "yaw")]]


def test_no_stance_does_worse_than_free_fall():
    """Zero force is always allowed, so |a| <= g; random stances of the ten categories (angles
    across the wrap) give finite vectors no longer than that."""
    rng = np.random.default_rng(1)
    for cat in CATEGORIES:
        names = cat.feature_names()
        x = rng.uniform(-3.5, 3.5, size=(300, len(names)))
        f = physics_features(x, physics_spec(names, cat.held, cat.final))
        assert np.isfinite(f).all()
        assert np.linalg.norm(f.reshape(-1, 3), axis=1).max() <= G * (1 + 1e-12)


def _bundle(folder, physics) -> None:
    """A one-category bundle (category 0, 24 features) whose networks take the physics inputs."""
    from models.nets import MLPSpec, export_ops

    ops, arrays = export_ops(MLPSpec(name="tiny", hidden=[8]).build(30, 1))
    np.savez(folder / "c.npz", **arrays)
    write_bundle_json(folder, ops, 30, "tiny", ("c.npz", "c.npz"), physics=physics)


def test_a_bad_physics_spec_is_refused_naming_the_file_and_field(tmp_path):
    """Checked when the bundle loads (not on every query): the message names the file, the
    category, the field and the value."""
    from planner.network import BundleError, encode_inputs

    cat = CATEGORIES[0]
    spec = physics_spec(cat.feature_names(), cat.held, cat.final)
    x = np.zeros((2, len(cat.feature_names())))
    assert encode_inputs(x, {"physics": spec}).shape == (2, x.shape[1] + 6)
    _bundle(tmp_path, spec)
    assert ModelBundle(tmp_path).net(0, "classifier").forward(x).shape == (2, 1)
    _bundle(tmp_path, {**spec, "final": [[3, 4, 99]]})
    with pytest.raises(
        BundleError,
        match=r"bundle\.json: category 0 classifier: input\.physics\.final .*\[0, 24\).*99",
    ):
        ModelBundle(tmp_path)
    _bundle(tmp_path, {"held": spec["held"]})
    with pytest.raises(BundleError, match="keys mu, held, final"):
        ModelBundle(tmp_path)


def test_category_stances():
    for cat in CATEGORIES:
        assert cat.moved not in cat.held
        assert set(cat.held) <= set(cat.contacts)
        assert len(cat.final) == len(cat.held) + cat.new
    assert CATEGORIES[4].final == ("left_foot", "right_foot")  # the palm breaks
    assert CATEGORIES[1].final == ("left_foot", "right_foot", "new_left_palm")
