"""LightningModules: the feasibility classifier and the dynamics regressor of one category."""

from __future__ import annotations

import math

import lightning as L
import torch
from torch import nn

from models.nets import MLPSpec
from planner.errors import ConfigError, UnknownChoiceError

REGRESSION_LOSSES = ("huber", "l1", "mse")
#: learning-rate schedules: halve on a validation plateau, or warm up and anneal over the budget
SCHEDULES = ("plateau", "cosine")
#: the keys of conf/train/default.yaml that are TransitionNet's arguments (their defaults)
MODULE_KEYS = (
    "lr",
    "weight_decay",
    "lr_patience",
    "loss",
    "huber_delta",
    "input_noise",
    "objective_weight",
    "fused_adam",
    "schedule",
)


class TransitionNet(L.LightningModule):
    """One network of a category.

    The classifier has one logit output (the feasibility probability is its sigmoid: the paper's
    two-way softmax, with one redundant output removed) and trains with binary cross-entropy. The
    regressor has 7 outputs, (objective, final CoM xyz, final CoM velocity xyz), each divided by
    its training standard deviation: the objective through a ReLU (never negative), learned as
    log(1 + J / J_median) without centring, so that zero stays zero; CoM position and velocity
    standardised. It trains with the ``loss`` on feasible transitions only; ``objective_weight``
    weighs the objective's term against the six CoM terms (the loss is the weighted mean over
    outputs: 1 is the plain mean).

    Args (the keyword ones are ``MODULE_KEYS``, whose defaults are conf/train/default.yaml's):
        spec: the architecture; n_in: encoded input size; task: ``classifier`` or ``regressor``.
        lr: Adam learning rate; weight_decay: AdamW decoupled weight decay.
        loss: regressor loss, one of ``REGRESSION_LOSSES`` (``huber`` with ``huber_delta`` in
            standard deviations, ``l1`` or ``mse``).
        input_noise: standard deviation of Gaussian noise added to the standardised inputs of
            each training batch (0: none); a smoothness prior across scenes.
        objective_weight: weight of the objective output in the regressor's loss (> 0; the
            CoM outputs weigh 1 each).
        fused_adam: AdamW's fused implementation (one kernel for all parameters) instead of
            its per-tensor loop: the same update rule, rounded differently, so a run's
            trajectory differs from the loop's as a run with another seed's would. False for
            checkpoints that predate the option (they were trained with the loop).
        schedule: one of ``SCHEDULES``: ``plateau`` halves the rate after ``lr_patience``
            epochs without validation improvement; ``cosine`` warms up linearly to ``lr`` over
            the first 10 % of the run's steps (``max_epochs``) and anneals it to zero by the
            last along a half cosine, so a fixed epoch budget ends converged. ``plateau`` for
            checkpoints that predate the option.
    """

    def __init__(
        self,
        spec: dict,
        n_in: int,
        task: str,
        *,
        lr: float,
        weight_decay: float,
        lr_patience: int,
        loss: str,
        huber_delta: float,
        input_noise: float,
        objective_weight: float,
        fused_adam: bool = False,
        schedule: str = "plateau",
    ):
        super().__init__()
        if loss not in REGRESSION_LOSSES:
            raise UnknownChoiceError("train.loss", loss, REGRESSION_LOSSES)
        if schedule not in SCHEDULES:
            raise UnknownChoiceError("train.schedule", schedule, SCHEDULES)
        if not float(objective_weight) > 0:
            raise ConfigError(f"train.objective_weight must be > 0, got {objective_weight!r}")
        # model args travel inside every checkpoint (logged to MLflow once, from the config)
        self.save_hyperparameters(logger=False)
        self.spec = MLPSpec(**{k: v for k, v in spec.items() if k != "_target_"})
        self.task = task
        self.net = self.spec.build(n_in, 1 if task == "classifier" else 7)
        losses = {  # per element: the outputs are weighed in criterion()
            "huber": nn.HuberLoss(delta=float(huber_delta), reduction="none"),
            "l1": nn.L1Loss(reduction="none"),
            "mse": nn.MSELoss(reduction="none"),
        }
        self.loss_fn = nn.BCEWithLogitsLoss() if task == "classifier" else losses[loss]
        w = torch.ones(7)
        w[0] = float(objective_weight)
        self.register_buffer("output_weight", w / w.sum(), persistent=False)
        self.prefix = "clf" if task == "classifier" else "reg"
        self.on_train_epoch_start()

    def criterion(self, out: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
        """The training loss of a batch: BCE, or the weighted mean of the element losses."""
        if self.task == "classifier":
            return self.loss_fn(out, y)
        return (self.loss_fn(out, y) @ self.output_weight).mean()

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        out = self.net(x)
        if self.task == "regressor":
            out = torch.cat([torch.relu(out[:, :1]), out[:, 1:]], dim=1)
        return out

    def training_step(self, batch, batch_idx):
        x, y = batch
        if self.hparams.input_noise > 0:
            x = x + self.hparams.input_noise * torch.randn_like(x)
        loss = self.criterion(self(x), y)
        # the epoch's mean training loss, summed here and logged once per epoch: Lightning's
        # per-step log bookkeeping cost about a tenth of a training step
        self._train_loss += loss.detach() * len(x)
        self._train_rows += len(x)
        return loss

    def on_train_epoch_start(self) -> None:
        self._train_loss, self._train_rows = torch.zeros(()), 0

    def on_train_epoch_end(self) -> None:
        mean = self._train_loss / max(self._train_rows, 1)
        self.log(f"{self.prefix}_train_loss", mean, on_step=False, on_epoch=True)

    def validation_step(self, batch, batch_idx):
        x, y = batch
        loss = self.criterion(self(x), y)
        self.log(
            f"{self.prefix}_val_loss",
            loss,
            on_step=False,
            on_epoch=True,
            prog_bar=True,
            batch_size=len(x),
        )
        return loss

    def build_optimizer(self) -> torch.optim.AdamW:
        """The recipe's AdamW over this network's parameters, without its schedule (which needs
        the Trainer's step count): what ``configure_optimizers`` steps."""
        return torch.optim.AdamW(
            self.parameters(),
            lr=self.hparams.lr,
            weight_decay=self.hparams.weight_decay,
            fused=self.hparams.fused_adam or None,  # None: torch's default, the loop on CPU
        )

    def configure_optimizers(self):
        opt = self.build_optimizer()
        if self.hparams.schedule == "cosine":
            total = max(1, int(self.trainer.estimated_stepping_batches))
            warm = max(1, round(0.1 * total))

            def rate(step: int) -> float:  # a factor of lr: linear warm-up, cosine to zero
                if step < warm:
                    return (step + 1) / warm
                return 0.5 * (
                    1.0 + math.cos(math.pi * min(1.0, (step - warm) / max(1, total - warm)))
                )

            cosine = torch.optim.lr_scheduler.LambdaLR(opt, rate)
            return {"optimizer": opt, "lr_scheduler": {"scheduler": cosine, "interval": "step"}}
        sched = torch.optim.lr_scheduler.ReduceLROnPlateau(
            opt, factor=0.5, patience=self.hparams.lr_patience
        )
        return {
            "optimizer": opt,
            "lr_scheduler": {"scheduler": sched, "monitor": f"{self.prefix}_val_loss"},
        }
