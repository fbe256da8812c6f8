"""The slope's friction experiment: env.mu reaches the scene, and the search over the mu grid."""

from __future__ import annotations

from hydra import compose, initialize_config_dir

from planner.experiments import slope
from planner.experiments.protocol import plan_config
from planner.experiments.trial import Trial
from planner.scenes import make_scene
from tests.conftest import CONF


def _cfg(*overrides: str):
    with initialize_config_dir(config_dir=str(CONF), version_base="1.3"):
        return compose("evaluate", overrides=["experiment=slope", *overrides])


def test_a_trials_mu_reaches_every_surface_of_the_scene():
    cfg = _cfg()
    trial = Trial("steep_slope", 0, "quasi_static", mu=0.65)
    assert trial.name == "steep_slope-s000-quasi_static-mu0.65"
    env_cfg = plan_config(cfg, trial)["env"]
    env = make_scene(**{k: v for k, v in env_cfg.items() if k != "_target_"})
    assert {s.mu for s in env.surfaces} == {0.65}
    assert "mu" not in Trial("rubble_field", 0, "learned").to_dict()  # other records unchanged


def _rec(planner: str, mu: float, confirmed: bool) -> dict:
    return {"planner": planner, "mu": mu, "confirmed": confirmed, "seed": 0}


def test_the_grid_goes_up_until_a_confirmed_plan_then_runs_the_quasi_static_planner():
    cfg = _cfg()
    (first,) = slope.trials(cfg)
    assert (first.planner, first.mu) == ("learned", 0.5)
    recs = [_rec("learned", 0.5, False)]
    assert [(t.planner, t.mu) for t in slope.more_trials(cfg, recs)] == [("learned", 0.55)]
    recs += [_rec("learned", 0.55, False), _rec("learned", 0.6, True)]
    assert [(t.planner, t.mu) for t in slope.more_trials(cfg, recs)] == [("quasi_static", 0.6)]
    assert slope.more_trials(cfg, [*recs, _rec("quasi_static", 0.6, False)]) == []
    top = [_rec("learned", m, False) for m in slope._grid(cfg)]
    assert [(t.planner, t.mu) for t in slope.more_trials(cfg, top)] == [("quasi_static", 1.0)]
    assert slope.more_trials(cfg, [*top, _rec("quasi_static", 1.0, False)]) == []
