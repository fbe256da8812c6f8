"""An experiment's config: composing conf/ from code (inside or outside a Hydra context) and
reading its seeds."""

from __future__ import annotations

from omegaconf import DictConfig, OmegaConf

from planner.conf import CONF_DIR
from planner.errors import ConfigError


def compose(config_name: str | None, overrides: list[str]) -> DictConfig:
    """``config_name`` (a file of conf/, or None for the overrides alone) composed with
    ``overrides``. Inside ``@hydra.main`` or a test's ``initialize`` Hydra is already set up and
    is used as it is; elsewhere conf/ is initialised for this one call."""
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra

    if GlobalHydra.instance().is_initialized():
        return hydra_compose(config_name=config_name, overrides=overrides)
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base="1.3"):
        return hydra_compose(config_name=config_name, overrides=overrides)


def seeds(cfg: DictConfig) -> list[int]:
    """``seeds``: a count N (seeds 0..N-1) or an explicit list."""
    s = cfg.seeds
    if isinstance(s, int) and not isinstance(s, bool) and s > 0:
        return list(range(s))
    if OmegaConf.is_list(s) and len(s) and all(isinstance(x, int) for x in s):
        return [int(x) for x in s]
    raise ConfigError(f"seeds must be a positive count or a list of integers, got {s!r}")
