"""``train.fused_adam``: AdamW's fused form is the same update rule as its per-tensor loop."""

from __future__ import annotations

import pytest
import torch

from models.module import MODULE_KEYS, TransitionNet
from planner.conf import defaults

TRAIN = defaults("train/default.yaml")
ARGS = {k: TRAIN[k] for k in MODULE_KEYS}
SPEC = {k: v for k, v in defaults("arch/resmlp.yaml").items() if k != "_target_"}


def module(task: str, **over) -> TransitionNet:
    torch.manual_seed(0)
    return TransitionNet(SPEC, 12, task, **(ARGS | over))


def test_the_default_trains_with_the_fused_form():
    assert TRAIN["fused_adam"] is True
    opt = module("regressor").configure_optimizers()["optimizer"]
    assert isinstance(opt, torch.optim.AdamW) and opt.defaults["fused"] is True


def test_checkpoints_without_the_option_keep_the_loop():
    """Modules saved before the option (their hparams lack it) configure AdamW as they trained."""
    args = {k: v for k, v in ARGS.items() if k != "fused_adam"}
    torch.manual_seed(0)
    net = TransitionNet(SPEC, 12, "classifier", **args)
    assert net.hparams.get("fused_adam", False) is False
    assert not net.configure_optimizers()["optimizer"].defaults["fused"]


@pytest.mark.parametrize("task", ["classifier", "regressor"])
def test_one_fused_step_is_the_loops_step(task):
    """From the same weights and batch, two steps of each form move every parameter by the same
    amount to float32 rounding of the weights (1e-6 absolute, about 10 ulps of a weight of 1):
    the fused form changes how AdamW is computed, not what. A rule without the decoupled weight
    decay would differ by lr * weight_decay * |w|, 5e-6 at |w| = 0.1; one without bias correction
    by a multiple of lr."""
    g = torch.Generator().manual_seed(1)
    x = torch.randn(64, 12, generator=g)
    y = torch.randn(64, 1 if task == "classifier" else 7, generator=g)
    y = (y > 0).float() if task == "classifier" else y
    moved = {}
    for fused in (False, True):
        net = module(task, fused_adam=fused)
        start = [p.detach().clone() for p in net.parameters()]
        opt = net.configure_optimizers()["optimizer"]
        for _ in range(2):  # the second step uses the first's moments
            opt.zero_grad()
            net.criterion(net(x), y).backward()
            opt.step()
        moved[fused] = [p.detach() - s for p, s in zip(net.parameters(), start, strict=True)]
    lr = TRAIN["lr"]
    for a, b in zip(moved[False], moved[True], strict=True):
        assert a.abs().max() > 0.1 * lr  # both moved: Adam's step is about lr per element
        assert torch.allclose(a, b, rtol=1e-3, atol=1e-3 * lr)
