"""Draw a scene: ``python planner/show.py env=rubble_corridor [out=outputs/scene]``."""

from __future__ import annotations

import hydra
from omegaconf import DictConfig

from planner.conf import build_scene


def show(cfg: DictConfig) -> dict:
    """Build the configured scene and write its HTML and PNG views; returns their paths."""
    from planner.viewer import render

    env, robot, _ = build_scene(cfg)
    html, png = render(env, cfg.out, robot=robot)
    return {"env": env.name, "surfaces": len(env.surfaces), "html": str(html), "png": str(png)}


@hydra.main(version_base="1.3", config_path="../conf", config_name="show")
def main(cfg: DictConfig) -> None:
    info = show(cfg)
    print(f"scene {info['env']}: {info['surfaces']} surfaces")
    print(f"  interactive 3-D view: {info['html']}")
    print(f"  image:                {info['png']}")


if __name__ == "__main__":
    main()
