"""Network architectures (conf/arch/) and their export to the planner's numpy bundle ops."""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

from planner.errors import UnknownChoiceError
from planner.network import ENCODINGS


@dataclass(frozen=True)
class MLPSpec:
    """An MLP family member (one conf/arch/*.yaml; the optional fields default to off).

    Attributes:
        name: architecture name used in runs and registered models.
        hidden: hidden layer widths (plain MLP) or the block width repeated ``blocks`` times.
        residual: residual blocks (LayerNorm, Linear, ReLU, Linear) instead of plain layers.
        blocks: number of residual blocks (residual only).
        encoding: ``raw`` angles (planner.network.ENCODINGS).
        dropout: dropout probability after each hidden ReLU while training (plain MLP only; an
            identity at inference, so the exported bundle is unchanged).
        physics: append the forced CoM accelerations of the held and the final stance to the
            inputs (planner.forced, computed from the features' contact orientations).
    """

    name: str
    hidden: list[int]
    residual: bool = False
    blocks: int = 0
    encoding: str = "raw"
    dropout: float = 0.0
    physics: bool = False

    def __post_init__(self) -> None:
        if self.encoding not in ENCODINGS:
            raise UnknownChoiceError("input encoding", self.encoding, ENCODINGS)
        if not 0.0 <= float(self.dropout) < 1.0:
            raise ValueError(f"arch.dropout must be in [0, 1), got {self.dropout!r}")
        if self.residual and self.dropout:
            raise ValueError("arch.dropout applies to plain MLPs only (residual: true)")
        object.__setattr__(self, "hidden", [int(h) for h in self.hidden])

    def build(self, n_in: int, n_out: int) -> nn.Sequential:
        """The torch network: ReLU hidden layers, linear output (heads are applied outside)."""
        if not self.residual:
            layers: list[nn.Module] = []
            prev = n_in
            for h in self.hidden:
                layers += [nn.Linear(prev, h), nn.ReLU()]
                if self.dropout > 0:
                    layers.append(nn.Dropout(self.dropout))
                prev = h
            return nn.Sequential(*layers, nn.Linear(prev, n_out))
        w = self.hidden[0]
        blocks = [
            Residual(nn.Sequential(nn.LayerNorm(w), nn.Linear(w, w), nn.ReLU(), nn.Linear(w, w)))
            for _ in range(self.blocks)
        ]
        return nn.Sequential(
            nn.Linear(n_in, w), *blocks, nn.LayerNorm(w), nn.ReLU(), nn.Linear(w, n_out)
        )


class Residual(nn.Module):
    def __init__(self, body: nn.Module):
        super().__init__()
        self.body = body

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return x + self.body(x)


def export_ops(net: nn.Module, prefix: str = "") -> tuple[list[dict], dict]:
    """(ops, arrays) describing ``net`` for :mod:`planner.bundle`'s numpy forward pass."""
    ops: list[dict] = []
    arrays: dict = {}
    modules = net.children() if isinstance(net, nn.Sequential) else [net]
    for i, m in enumerate(modules):
        name = f"{prefix}{i}"
        if isinstance(m, nn.Linear):
            arrays[f"{name}.w"] = m.weight.detach().cpu().numpy()
            arrays[f"{name}.b"] = m.bias.detach().cpu().numpy()
            ops.append({"op": "linear", "weight": f"{name}.w", "bias": f"{name}.b"})
        elif isinstance(m, nn.ReLU):
            ops.append({"op": "relu"})
        elif isinstance(m, nn.Dropout):
            continue  # identity at inference
        elif isinstance(m, nn.LayerNorm):
            arrays[f"{name}.w"] = m.weight.detach().cpu().numpy()
            arrays[f"{name}.b"] = m.bias.detach().cpu().numpy()
            ops.append(
                {"op": "layernorm", "weight": f"{name}.w", "bias": f"{name}.b", "eps": float(m.eps)}
            )
        elif isinstance(m, Residual):
            body, sub = export_ops(m.body, prefix=f"{name}.")
            ops.append({"op": "residual", "body": body})
            arrays.update(sub)
        else:
            raise TypeError(f"cannot export layer {type(m).__name__}")
    return ops, arrays
