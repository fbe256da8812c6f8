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
