"""Training data of one category: Parquet shards -> scene-split, standardised tensors.

Splits are by scene (``scene_seed``): rows of one scene never sit on both sides of a split. The
paper's angle handling duplicates training samples whose angles lie within ``angle_margin`` of
+/-pi with the angle shifted by -/+2 pi (training split only; queries stay in [-pi, pi)).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import lightning as L
import numpy as np
import pyarrow.parquet as pq
import torch
from torch.utils.data import DataLoader, TensorDataset

from datagen.errors import DatasetError
from datagen.layout import category_dir, shard_files
from datagen.schema import read_metadata
from datagen.split import scene_parts
from datagen.verify import verify_category
from planner.errors import DyncontactError
from planner.forced import physics_spec
from planner.network import encode_inputs, log_objective, objective_median
from planner.transitions.categories import CATEGORIES

TARGETS = ("objective", "com.x", "com.y", "com.z", "com_vel.x", "com_vel.y", "com_vel.z")


@dataclass
class CategoryData:
    """All rows of one category as arrays."""

    category: int
    x: np.ndarray  # (N, dim) float64 canonical features
    feasible: np.ndarray  # (N,) bool
    y: np.ndarray  # (N, 7) objective, com, com_vel (NaN where infeasible)
    scene: np.ndarray  # (N,) int scene seeds
    feature_names: list[str]
    version: str

    @property
    def angle_idx(self) -> np.ndarray:
        return np.array(
            [
                i
                for i, n in enumerate(self.feature_names)
                if n.rsplit(".", 1)[-1] in ("roll", "pitch", "yaw")
            ],
            dtype=int,
        )

    def subset(self, idx: np.ndarray) -> CategoryData:
        return CategoryData(
            self.category,
            self.x[idx],
            self.feasible[idx],
            self.y[idx],
            self.scene[idx],
            self.feature_names,
            self.version,
        )


class NoShardsError(DatasetError):
    """A dataset version folder holds no shards of the category asked for."""


def load_category(data_dir: str | Path, category: int) -> CategoryData:
    """Read every shard of ``category`` in the dataset version folder ``data_dir``.

    Raises:
        NoShardsError: the folder has no shards of ``category``.
        DatasetError: the shards are of a retired dataset format (names the command that
            builds the current one).
    """
    d = category_dir(data_dir, category)
    files = shard_files(data_dir, category)  # a held-out version: every split's
    if not files:
        raise NoShardsError(
            f"{d}: no shards of category {category} (generate them with "
            f"`python datagen/run.py category={category}` or `dvc pull`)"
        )
    # names a truncated, altered, extra, invalid or retired-format shard (validate_shard runs
    # require_current on each)
    verify_category(data_dir, category)
    meta = read_metadata(pq.ParquetFile(files[0]).schema_arrow)
    t = pq.read_table(files, columns=["x", "feasible", "objective", "com", "com_vel", "scene_seed"])
    x = np.stack(t.column("x").to_numpy(zero_copy_only=False)).astype(np.float64)
    feas = t.column("feasible").to_numpy(zero_copy_only=False).astype(bool)
    y = np.full((len(x), 7), np.nan)
    obj = t.column("objective").to_pandas().to_numpy(dtype=float, na_value=np.nan)
    y[:, 0] = obj
    for j, col in ((1, "com"), (4, "com_vel")):
        vals = t.column(col).to_pylist()
        y[:, j : j + 3] = np.array([v if v is not None else [np.nan] * 3 for v in vals])
    return CategoryData(
        category,
        x,
        feas,
        y,
        t.column("scene_seed").to_numpy(),
        meta["feature_names"],
        meta["version"],
    )


def first_scenes(scene: np.ndarray, max_rows: int) -> np.ndarray:
    """Row indices of the first whole scenes, in the order they appear (the shards' order), up to
    ``max_rows`` rows: a deterministic subset for equal-size comparisons and learning curves.
    The scene that crosses ``max_rows`` is left out, unless it is the first."""
    if max_rows <= 0:
        raise DyncontactError(f"train.max_rows: must be positive, got {max_rows}")
    uniq, first, counts = np.unique(scene, return_index=True, return_counts=True)
    order = np.argsort(first)
    total = np.cumsum(counts[order])
    keep = uniq[order][: max(1, int(np.searchsorted(total, max_rows, side="right")))]
    return np.flatnonzero(np.isin(scene, keep))


def com_anchor(feature_names: list[str]) -> dict[str, list[int]]:
    """Columns of the final left and right foot positions in ``x`` (the moved foot's new pose).

    The regressor predicts the final CoM relative to the mean of these (the centre of the final
    CoM bound), which removes most of the target's spread that the step itself explains.
    """

    def cols(foot: str) -> list[int]:
        name = f"new_{foot}" if f"new_{foot}.x" in feature_names else foot
        return [feature_names.index(f"{name}.{a}") for a in "xyz"]

    return {"left": cols("left_foot"), "right": cols("right_foot")}


#: versions split by a shuffle of the category's scenes; every later one by scene seed alone
SHUFFLED_SPLIT_VERSIONS = ("v1", "v2", "v3")


def split_by_scene(scene: np.ndarray, fractions=(0.8, 0.1, 0.1), seed: int = 0, version=None):
    """(train, val, test) row indices with every scene on one side only.

    For v1-v3 (and ``version=None``) scenes are shuffled with ``seed``; validation and test get
    at least one scene each (when there are three or more), training the rest. From v4 on a
    scene's side is a hash of its seed and ``seed`` (datagen.split.scene_parts), the function the
    committed held-out rows (datasets/v4-heldout) are cut with, so they are this split's
    validation and test rows.
    """
    if version is not None and version not in SHUFFLED_SPLIT_VERSIONS:
        parts = scene_parts(scene, fractions, seed)
        return tuple(np.flatnonzero(parts == p) for p in range(3))
    scenes = np.unique(scene)
    rng = np.random.default_rng(seed)
    rng.shuffle(scenes)
    n = len(scenes)
    least = 1 if n >= 3 else 0
    n_val = max(least, round(fractions[1] * n))
    n_test = max(least, round(fractions[2] * n))
    parts = (
        scenes[: n - n_val - n_test],
        scenes[n - n_val - n_test : n - n_test],
        scenes[n - n_test :],
    )
    return tuple(np.flatnonzero(np.isin(scene, p)) for p in parts)


def duplicate_wrapped_angles(x: np.ndarray, angle_idx: np.ndarray, margin: float):
    """Rows of ``x`` with an angle within ``margin`` [rad] of +/-pi, duplicated with that angle
    shifted by -/+2 pi (the paper's augmentation). Returns (extra rows, their source indices)."""
    extra, src = [], []
    for j in angle_idx:
        for sign in (1.0, -1.0):
            rows = np.flatnonzero(sign * x[:, j] > np.pi - margin)
            if len(rows):
                dup = x[rows].copy()
                dup[:, j] -= sign * 2 * np.pi
                extra.append(dup)
                src.append(rows)
    if not extra:
        return np.empty((0, x.shape[1])), np.empty(0, dtype=int)
    return np.concatenate(extra), np.concatenate(src)


class TransitionDataModule(L.LightningDataModule):
    """Tensors for the classifier (all rows) or the regressor (feasible rows only).

    Args:
        data: the category's rows; split: (train, val, test) indices from :func:`split_by_scene`.
        task: ``classifier`` or ``regressor``.
        encoding: the architecture's input encoding (``raw``).
        angle_margin: duplication band [rad] (raw only); batch_size: minibatch size (both
            ``train.*`` of conf/train/default.yaml).
        physics: append the physics features (planner.forced) of the category's held and
            final stance to the inputs (the architecture's ``physics``).
    """

    def __init__(
        self,
        data: CategoryData,
        split,
        task: str,
        encoding: str,
        angle_margin: float,
        batch_size: int,
        physics: bool = False,
    ):
        super().__init__()
        self.data, self.split, self.task = data, split, task
        self.batch_size = int(batch_size)
        angle_margin = float(angle_margin)
        self.input_spec = {"encoding": encoding, "angle_idx": data.angle_idx.tolist()}
        if physics:
            cat = CATEGORIES[data.category]
            self.input_spec["physics"] = physics_spec(data.feature_names, cat.held, cat.final)
        tr = split[0] if task == "classifier" else split[0][data.feasible[split[0]]]
        x_tr = data.x[tr]
        src = np.arange(len(tr))
        if encoding == "raw" and angle_margin > 0:
            extra, extra_src = duplicate_wrapped_angles(x_tr, data.angle_idx, angle_margin)
            x_tr = np.concatenate([x_tr, extra])
            src = np.concatenate([src, extra_src])
        enc = encode_inputs(data.x[tr], self.input_spec)
        self.input_spec["mean"] = enc.mean(axis=0).tolist()
        self.input_spec["std"] = np.maximum(enc.std(axis=0), 1e-6).tolist()
        if task == "regressor":
            self.anchor = com_anchor(data.feature_names)
            # the objective is learned as log(1 + J / J_median): its tail is heavy (SI
            # objectives span 1e-2..1e5; divided by their std, typical targets were ~0.002 and
            # the ReLU output died); log1p keeps it >= 0, so the ReLU contract holds
            self.objective_median = objective_median(data.y[tr, 0])
            y = self._relative(data.x[tr], data.y[tr])
            # the largest learned value bounds the inverted output: expm1 turns a network
            # extrapolating past the training range into objectives far beyond any label
            self.objective_log1p_max = float(y[:, 0].max())
            offset = np.concatenate([[0.0], y[:, 1:].mean(axis=0)])  # objective stays >= 0
            scale = np.maximum(np.concatenate([[y[:, 0].std()], y[:, 1:].std(axis=0)]), 1e-6)
            self.output_spec = {
                "offset": offset.tolist(),
                "scale": scale.tolist(),
                "names": list(TARGETS),
                "com_anchor": self.anchor,
                # planner.network.objective_from_log inverts it (in Network)
                "objective_log1p": self.objective_median,
                "objective_log1p_max": self.objective_log1p_max,
            }
        else:
            self.output_spec = {"names": ["feasible"]}
        self._train = (x_tr, tr[src])

    def _relative(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """Targets with the final CoM taken relative to the final feet mean (see com_anchor)
        and the objective as log(1 + J / J_median) (see ``objective_log1p``)."""
        y = y.copy()
        y[:, 1:4] -= 0.5 * (x[:, self.anchor["left"]] + x[:, self.anchor["right"]])
        y[:, 0] = log_objective(y[:, 0], self.objective_median)
        return y

    def _tensors(self, x: np.ndarray, rows: np.ndarray) -> TensorDataset:
        enc = encode_inputs(x, self.input_spec)
        xt = (enc - np.asarray(self.input_spec["mean"])) / np.asarray(self.input_spec["std"])
        if self.task == "classifier":
            y = self.data.feasible[rows].astype(np.float32)[:, None]
        else:
            y = (self._relative(x, self.data.y[rows]) - np.asarray(self.output_spec["offset"])) / (
                np.asarray(self.output_spec["scale"])
            )
        return _Rows(
            torch.as_tensor(xt, dtype=torch.float32), torch.as_tensor(y, dtype=torch.float32)
        )

    def rows(self, part: int) -> np.ndarray:
        """Row indices of split ``part`` (0 train, 1 val, 2 test) used by this task."""
        r = self.split[part]
        return r if self.task == "classifier" else r[self.data.feasible[r]]

    def train_dataloader(self) -> DataLoader:
        x, rows = self._train
        g = torch.Generator().manual_seed(0)
        return DataLoader(
            self._tensors(x, rows),
            batch_size=self.batch_size,
            shuffle=True,
            generator=g,
            collate_fn=_as_batch,
        )

    def val_dataloader(self) -> DataLoader:
        r = self.rows(1)
        return DataLoader(self._tensors(self.data.x[r], r), batch_size=4096, collate_fn=_as_batch)

    def test_dataloader(self) -> DataLoader:
        r = self.rows(2)
        return DataLoader(self._tensors(self.data.x[r], r), batch_size=4096, collate_fn=_as_batch)


class _Rows(TensorDataset):
    """Tensors whose batches are fetched with one index per tensor: the same batches, in the
    same order, as a TensorDataset's row-by-row fetch and stack, at a fifth of its time."""

    def __getitems__(self, idx: list[int]) -> tuple[torch.Tensor, ...]:
        i = torch.as_tensor(idx)
        return tuple(t[i] for t in self.tensors)


def _as_batch(batch: tuple[torch.Tensor, ...]) -> tuple[torch.Tensor, ...]:
    """The loaders' collate function: ``_Rows`` returns whole batches already."""
    return batch
