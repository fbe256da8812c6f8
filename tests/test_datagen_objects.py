"""datagen.objects: a unit's scenes built without Hydra are Hydra's."""

from __future__ import annotations

from hydra.utils import instantiate

from datagen.objects import build_scene
from datagen.run import generator_config
from tests.conftest import generate_config as config


def test_build_scene_is_hydras_instantiate(tmp_path):
    env_cfg = generator_config(config(tmp_path))["env"]
    for seed in (0, 7, 123456):
        a, b = build_scene(env_cfg, seed), instantiate(env_cfg, seed=seed)
        assert [s.to_dict() for s in a.surfaces] == [s.to_dict() for s in b.surfaces]
        assert [c.pose6().tolist() for c in a.start.contacts] == [
            c.pose6().tolist() for c in b.start.contacts
        ]


def test_plain_configs_skip_hydra(tmp_path, monkeypatch):
    """Dataset v4's env (scalars and the list ``wall_distance``) is called directly; a nested
    node still goes through Hydra."""
    import datagen.objects as objects

    env_cfg = generator_config(config(tmp_path))["env"]
    assert any(isinstance(v, list) for v in env_cfg.values())  # the case this covers
    calls = []
    monkeypatch.setattr(objects, "instantiate", lambda cfg, **kw: calls.append(cfg))
    assert len(build_scene(env_cfg, 3).surfaces) > 0
    assert calls == []
    build_scene({**env_cfg, "extra": {"a": 1}}, 3)
    build_scene({**env_cfg, "_partial_": False}, 3)
    assert len(calls) == 2
