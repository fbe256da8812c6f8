"""``python datagen/run.py category=7 n=100000``: generate labelled transitions of one category."""

from __future__ import annotations

import hydra
from omegaconf import DictConfig, OmegaConf

from datagen.generate import GenerateSummary, generate


def generator_config(cfg: DictConfig) -> dict:
    """The resolved config a dataset version is bound to (what determines the labels)."""
    keep = {
        k: OmegaConf.to_container(cfg[k], resolve=True)
        for k in ("robot", "optimizer", "transitions", "datagen")
    }
    env = OmegaConf.to_container(cfg.env, resolve=True)
    env.pop("seed", None)  # every work unit draws its own scene seed
    return {"env": env, **keep}


def run(cfg: DictConfig) -> GenerateSummary:
    """Plain function behind the entry point (tests call it with a composed config)."""
    return generate(
        category=int(cfg.category),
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


@hydra.main(version_base="1.3", config_path="../conf", config_name="generate")
def main(cfg: DictConfig) -> None:
    summary = run(cfg)
    print("\n".join(summary.lines()))


if __name__ == "__main__":
    main()
