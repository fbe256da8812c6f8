"""Every option of every config group composes and instantiates; entry points stay thin."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir
from hydra.utils import instantiate
from omegaconf import OmegaConf

from tests.conftest import CONF, ROOT

GROUPS = (
    "env",
    "robot",
    "optimizer",
    "planner",
    "transitions",
    "arch",
    "datagen",
    "train",
    "mip",
)


def options():
    for group in GROUPS:
        for f in sorted((CONF / group).glob("*.yaml")) if (CONF / group).is_dir() else []:
            yield group, f.stem


@pytest.mark.parametrize(("group", "option"), list(options()))
def test_group_option_composes_and_instantiates(group, option):
    overrides = [f"+{group}={option}", "+seed=0"]
    if group != "robot":
        overrides.append("+robot=humanoid")
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        cfg = compose(overrides=overrides)
    node = cfg[group]
    OmegaConf.resolve(cfg)
    if "_target_" in node:
        # nodes that need live objects get them the way the entry points pass them
        live = {"robot": instantiate(cfg.robot)} if group == "optimizer" else {}
        obj = instantiate(node, **live)
        assert type(obj).__module__.split(".")[0] in {"planner", "datagen", "models"}
    else:  # plain parameter groups must still be non-empty mappings
        assert len(node) > 0


def test_every_group_has_options():
    present = {g for g, _ in options()}
    assert present == set(GROUPS)


@pytest.mark.parametrize(
    "script",
    [
        p
        for p in sorted(ROOT.glob("*/*.py"))
        if p.parent.name != "tests" and "@hydra.main(" in p.read_text()
    ],
)
def test_entry_points_are_thin_hydra_wrappers(script: Path):
    tree = ast.parse(script.read_text())
    mains = [f for f in tree.body if isinstance(f, ast.FunctionDef) and f.name == "main"]
    assert len(mains) == 1, f"{script}: a Hydra entry point defines one main()"
    (main,) = mains
    src = ast.unparse(main.decorator_list[0])
    assert "hydra.main" in src and "version_base='1.3'" in src and "../conf" in src
    assert len(main.body) <= 12, "entry point should call a plain, importable function"


@pytest.mark.parametrize(
    ("cls", "conf_file"),
    [
        ("planner.optimizer:OptimizerConfig", "optimizer/fast.yaml"),
        ("planner.robot:Robot", "robot/humanoid.yaml"),
        ("planner.contact_planner:PlannerParams", "planner/search.yaml"),
        ("datagen.walk:WalkConfig", "datagen/v4.yaml"),
        ("planner.mip:MipOptions", "mip/default.yaml"),
    ],
)
def test_dataclass_defaults_are_the_yaml_defaults(cls, conf_file):
    """One source per default: a dataclass built without arguments equals the config file."""
    import dataclasses
    import importlib

    from planner.conf import defaults

    mod, name = cls.split(":")
    obj = getattr(importlib.import_module(mod), name)()
    want = defaults(conf_file)
    got = {k: getattr(obj, k) for k in want}
    for k, v in want.items():
        g = got[k]
        if dataclasses.is_dataclass(g):
            g = dataclasses.asdict(g)
        if isinstance(g, tuple):
            g = list(g)
        assert g == v, f"{name}.{k} = {g!r}, {conf_file} says {v!r}"


def test_a_yaml_key_that_is_no_field_is_refused(tmp_path, monkeypatch):
    from dataclasses import dataclass

    import planner.conf as conf
    from planner.errors import ConfigError

    (tmp_path / "g").mkdir()
    (tmp_path / "g" / "x.yaml").write_text("a: 1\nb: 2\n")
    monkeypatch.setattr(conf, "CONF_DIR", tmp_path)
    with pytest.raises(ConfigError, match=r"x\.yaml: key\(s\) \['b'\] are not fields of X"):

        @dataclass
        @conf.yaml_defaults("g/x.yaml")
        class X:
            a: int


def test_the_learned_planner_sees_edge_costs_after_a_dear_first_solution():
    """After a first solution dearer than 30 h(start) the learned planner orders by h + g / 20;
    the quasi-static planner keeps the paper's search."""
    from planner.contact_planner import PlannerParams

    got = {}
    for name in ("learned", "quasi_static"):
        with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
            cfg = compose("plan", overrides=[f"planner={name}"])
        got[name] = PlannerParams.from_config(OmegaConf.to_container(cfg.planner, resolve=True))
    assert (got["learned"].greedy_weight, got["learned"].dear_ratio) == (20, 30)
    assert (got["quasi_static"].greedy_weight, got["quasi_static"].dear_ratio) == (None, None)
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        paper = compose(
            "plan",
            overrides=["planner=learned", "planner.greedy_weight=null", "planner.dear_ratio=null"],
        )
    assert paper.planner.greedy_weight is None and paper.planner.dear_ratio is None
