"""The project's Hydra config folder, the one source of every default, and the objects a composed
config builds.

The dataclasses that configs build (``OptimizerConfig``, ``PlannerParams``, ...) take their
defaults from the YAML files under ``conf/`` through :func:`yaml_defaults`, so a default is
written once, in the file a user reads and overrides.
"""

from __future__ import annotations

import copy
import inspect
from dataclasses import field
from functools import cache
from pathlib import Path

import yaml

from planner.errors import ConfigError, DyncontactError

#: ``conf/`` at the repository root (the package is installed editable from it).
CONF_DIR = Path(__file__).resolve().parents[1] / "conf"


@cache
def _load(path: Path) -> dict:
    if not path.is_file():
        raise ConfigError(f"{path}: config file not found (the defaults live in {CONF_DIR})")
    data = yaml.safe_load(path.read_text()) or {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of keys, got {type(data).__name__}")
    return data


def _composed(group_file: str) -> dict:
    """The keys of ``conf/<group_file>`` over those of the same-group options its ``defaults``
    list names, merged as Hydra merges them (mappings key by key, ``_self_`` last unless
    placed); entries of other groups are not followed."""
    data = copy.deepcopy(_load(CONF_DIR / group_file))
    chain = data.pop("defaults", None) or []
    out: dict = {}
    for entry in chain if "_self_" in chain else [*chain, "_self_"]:
        if entry == "_self_":
            _merge(out, data)
        elif isinstance(entry, str):
            _merge(out, _composed(f"{Path(group_file).parent}/{entry}.yaml"))
    return out


def _merge(into: dict, over: dict) -> None:
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(into.get(k), dict):
            _merge(into[k], v)
        else:
            into[k] = v


def defaults(group_file: str, *, drop: tuple[str, ...] = ("_target_", "_convert_")) -> dict:
    """The keys of ``conf/<group_file>`` (e.g. ``"optimizer/fast.yaml"``) as Hydra composes
    that option (over the options its ``defaults`` list names in its group), Hydra's own keys
    (``_target_``, ``_convert_``, ``defaults``) dropped. Interpolations resolve as in a tree
    that holds only this option (``${oc.select:time_limit,30}`` gives 30). A fresh copy per
    call.
    """
    data = _composed(group_file)
    for k in drop:
        data.pop(k, None)
    if "${" in repr(data):  # interpolations resolve as in a config without the rest of the tree
        from omegaconf import OmegaConf

        data = OmegaConf.to_container(OmegaConf.create({"_": data}), resolve=True)["_"]
    return data


def yaml_defaults(group_file: str, key: str | None = None):
    """Class decorator, applied under ``@dataclass``: every annotated field whose name is a key
    of ``conf/<group_file>`` (or of its ``key`` sub-mapping) gets that value as its default.

    A YAML key that is not a field is an error, so the file and the class cannot drift apart;
    a field the YAML lacks keeps the default written in the class (or none).
    """

    def deco(cls):
        data = defaults(group_file)
        if key is not None:
            data = data[key]
        names = list(inspect.get_annotations(cls))
        extra = sorted(set(data) - set(names))
        if extra:
            raise ConfigError(
                f"{CONF_DIR / group_file}: key(s) {extra} are not fields of {cls.__name__}; "
                f"valid: {', '.join(names)}"
            )
        for name in names:
            if name not in data:
                continue
            value = data[name]
            if isinstance(value, (dict, list)):
                setattr(cls, name, field(default_factory=lambda v=value: copy.deepcopy(v)))
            else:
                setattr(cls, name, value)
        return cls

    return deco


def instantiate(node, **kwargs):
    """``hydra.utils.instantiate``, but a DyncontactError raised by the target (an unknown scene,
    an unknown solver) comes out as itself, not wrapped in Hydra's InstantiationException."""
    from hydra.errors import InstantiationException
    from hydra.utils import instantiate as hydra_instantiate

    try:
        return hydra_instantiate(node, **kwargs)
    except InstantiationException as exc:
        cause = exc.__cause__
        while cause is not None and not isinstance(cause, DyncontactError):
            cause = cause.__cause__
        if cause is None:
            raise
        raise cause from exc


def build_scene(cfg, env=None):
    """(env, robot, optimizer) of a composed config; optimizer None without one; ``env``, when
    given, is used instead of ``cfg.env``."""
    env = instantiate(cfg.env) if env is None else env
    robot = instantiate(cfg.robot)
    optimizer = instantiate(cfg.optimizer, robot=robot) if cfg.get("optimizer") else None
    return env, robot, optimizer
