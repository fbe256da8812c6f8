"""``python datagen/run.py category=7 n=100000``: generate labelled transitions of one category.

``category=all`` generates every category of the version (:func:`datagen.generate.generate_all`).
"""

from __future__ import annotations

import hydra
from omegaconf import DictConfig, OmegaConf

from datagen import blas
from datagen.errors import RunConfigError
from datagen.executor import EXECUTORS
from datagen.generate import generate, generate_all
from datagen.objects import OPTIMIZER_FORMULATION
from datagen.summary import CategorySummary, VersionSummary
from planner.cli import call_or_exit

CATEGORY_CHOICES = "valid choices: 0..9 or all (every category)"


def generator_config(cfg: DictConfig) -> dict:
    """The resolved config a dataset version is bound to (what determines the labels).

    It records the optimizer's fixed formulation (:data:`datagen.objects.OPTIMIZER_FORMULATION`)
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


def _int(cfg: DictConfig, field: str, least: int, valid: str) -> int:
    value = OmegaConf.select(cfg, field)
    if isinstance(value, bool) or not isinstance(value, int) or value < least:
        raise RunConfigError(field, value, valid)
    return value


def checked_options(cfg: DictConfig) -> dict:
    """The run's options from ``cfg``, each checked (RunConfigError names the field, the value
    and what is valid)."""
    if cfg.executor not in EXECUTORS:
        raise RunConfigError("executor", cfg.executor, EXECUTORS)
    workers = cfg.workers
    if workers is not None:
        workers = _int(cfg, "workers", 1, "processes or Ray tasks, >= 1 (null: all cores)")
    return dict(
        n=_int(cfg, "n", 1, "rows wanted per category, an integer > 0"),
        seed=_int(cfg, "seed", 0, "an integer >= 0"),
        version=str(cfg.version),
        out_dir=str(cfg.out_dir),
        shard_size=_int(cfg, "shard_size", 1, "rows per shard, an integer > 0"),
        generator=generator_config(cfg),
        executor=str(cfg.executor),
        workers=workers,
        ray_address=cfg.ray.address,
        ray_max_retries=_int(cfg, "ray.max_retries", 0, "retries of a lost Ray task, >= 0"),
        progress=bool(cfg.progress),
    )


def run(cfg: DictConfig) -> CategorySummary | VersionSummary:
    """Plain function behind the entry point (tests call it with a composed config)."""
    category = cfg.category
    if category == "all":
        return generate_all(**checked_options(cfg))
    if isinstance(category, str) and category.isdigit():
        category = int(category)
    if not isinstance(category, int) or isinstance(category, bool) or category not in range(10):
        raise RunConfigError("category", category, CATEGORY_CHOICES)
    return generate(category=category, **checked_options(cfg))


@hydra.main(version_base="1.3", config_path="../conf", config_name="generate")
def main(cfg: DictConfig) -> None:
    summary = call_or_exit(run, cfg)
    print("\n".join(summary.lines()))
    # rows computed with other BLAS kernels differ in their last bits (datagen.blas)
    print(f"BLAS kernels: {blas.kernel()}")


if __name__ == "__main__":
    main()
