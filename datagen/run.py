"""``python datagen/run.py category=7 n=100000``: generate labelled transitions of one category.

``category=all`` builds every category of the version (datagen.build).
"""

from __future__ import annotations

import hydra
from omegaconf import DictConfig, OmegaConf

from datagen.build import BuildSummary, build_all
from datagen.collect import OPTIMIZER_FORMULATION
from datagen.generate import GenerateSummary, generate
from planner.cli import call_or_exit
from planner.errors import ConfigError


def generator_config(cfg: DictConfig) -> dict:
    """The resolved config a dataset version is bound to (what determines the labels).

    It records the optimizer's fixed formulation (:data:`datagen.collect.OPTIMIZER_FORMULATION`)
    with its options, so that readers can refuse rows labelled with another objective.
    """
    keep = {
        k: OmegaConf.to_container(cfg[k], resolve=True)
        for k in ("robot", "optimizer", "transitions", "datagen")
    }
    keep["optimizer"].update(OPTIMIZER_FORMULATION)
    env = OmegaConf.to_container(cfg.env, resolve=True)
    env.pop("seed", None)  # every work unit draws its own scene seed
    return {"env": env, **keep}


def run(cfg: DictConfig) -> GenerateSummary | BuildSummary:
    """Plain function behind the entry point (tests call it with a composed config)."""
    common = dict(
        n=int(cfg.n),
        seed=int(cfg.seed),
        version=str(cfg.version),
        out_dir=str(cfg.out_dir),
        shard_size=int(cfg.shard_size),
        generator=generator_config(cfg),
        executor=str(cfg.executor),
        workers=cfg.workers,
        ray_address=cfg.ray.address,
        progress=bool(cfg.progress),
    )
    if str(cfg.category) == "all":
        return build_all(**common)
    try:
        category = int(cfg.category)
    except ValueError:
        raise ConfigError(
            f"category must be 0..9 or all, got {cfg.category!r} (conf/generate.yaml: category)"
        ) from None
    return generate(category=category, **common)


@hydra.main(version_base="1.3", config_path="../conf", config_name="generate")
def main(cfg: DictConfig) -> None:
    summary = call_or_exit(run, cfg)
    print("\n".join(summary.lines()))


if __name__ == "__main__":
    main()
