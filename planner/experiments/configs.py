"""Composing a config of conf/ from code, inside or outside a Hydra context."""

from __future__ import annotations

from omegaconf import DictConfig

from planner.conf import CONF_DIR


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
