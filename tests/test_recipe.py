"""The training recipe's optimizer: AdamW's fused form is the same update rule as its
per-tensor loop (``train.fused_adam``), and ``train.schedule``'s learning rate over a run."""

from __future__ import annotations

import pytest
import torch

from models.module import MODULE_KEYS, SCHEDULES, TransitionNet
from planner.conf import defaults
from planner.errors import UnknownChoiceError

TRAIN = defaults("train/default.yaml")
ARGS = {k: TRAIN[k] for k in MODULE_KEYS}
SPEC = {k: v for k, v in defaults("arch/resmlp.yaml").items() if k != "_target_"}


def module(task: str, **over) -> TransitionNet:
    torch.manual_seed(0)
    return TransitionNet(SPEC, 12, task, **(ARGS | over))


def test_the_default_trains_with_the_fused_form():
    assert TRAIN["fused_adam"] is True
    opt = module("regressor").build_optimizer()
    assert isinstance(opt, torch.optim.AdamW) and opt.defaults["fused"] is True


def test_checkpoints_without_the_option_keep_the_loop():
    """Modules saved before the option (their hparams lack it) configure AdamW as they trained."""
    args = {k: v for k, v in ARGS.items() if k != "fused_adam"}
    torch.manual_seed(0)
    net = TransitionNet(SPEC, 12, "classifier", **args)
    assert net.hparams.get("fused_adam", False) is False
    assert not net.build_optimizer().defaults["fused"]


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
        opt = net.build_optimizer()
        for _ in range(2):  # the second step uses the first's moments
            opt.zero_grad()
            net.criterion(net(x), y).backward()
            opt.step()
        moved[fused] = [p.detach() - s for p, s in zip(net.parameters(), start, strict=True)]
    lr = TRAIN["lr"]
    for a, b in zip(moved[False], moved[True], strict=True):
        assert a.abs().max() > 0.1 * lr  # both moved: Adam's step is about lr per element
        assert torch.allclose(a, b, rtol=1e-3, atol=1e-3 * lr)


def test_an_unknown_schedule_names_the_choices():
    with pytest.raises(UnknownChoiceError) as e:
        module("regressor", schedule="exponential")
    assert "train.schedule" in str(e.value) and all(c in str(e.value) for c in SCHEDULES)


@pytest.mark.parametrize("epochs", [3, 1])
def test_cosine_warms_up_then_anneals_to_zero_by_the_last_epoch(epochs):
    """A real Lightning fit of ``epochs`` x 8 batches: the rate rises linearly to ``lr`` over
    the first 10 % of the steps, then falls along a half cosine to about zero at the last, so
    the epoch budget ends the schedule; a run of a few steps (tests, smoke runs) works too."""
    import lightning as L
    from torch.utils.data import DataLoader, TensorDataset

    rates: list[float] = []

    class Record(L.Callback):
        def on_train_batch_start(self, trainer, *args):
            rates.append(trainer.optimizers[0].param_groups[0]["lr"])

    g = torch.Generator().manual_seed(0)
    x, y = torch.randn(256, 12, generator=g), torch.randn(256, 7, generator=g)
    loader = DataLoader(TensorDataset(x, y), batch_size=32)
    net = module("regressor", schedule="cosine")
    trainer = L.Trainer(
        max_epochs=epochs,
        accelerator="cpu",
        logger=False,
        enable_checkpointing=False,
        enable_progress_bar=False,
        enable_model_summary=False,
        callbacks=[Record()],
    )
    trainer.fit(net, loader)
    lr = TRAIN["lr"]
    total = 8 * epochs
    warm = max(1, round(0.1 * total))
    assert len(rates) == total
    assert rates[:warm] == pytest.approx([lr * (s + 1) / warm for s in range(warm)])
    assert rates[warm - 1] == pytest.approx(lr)
    assert all(a >= b for a, b in zip(rates[warm - 1 : -1], rates[warm:], strict=True))
    assert rates[-1] < (0.01 if epochs == 3 else 0.05) * lr
