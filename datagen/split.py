"""Which side of the train/validation/test split a scene is on, from its seed alone.

A scene's part is a hash of its ``scene_seed`` and the split seed, so it does not depend on
which other scenes a category holds, and the held-out rows of a full build (datagen/heldout.py)
are exactly the validation and test rows a training run on it sees
(models.data.split_by_scene).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from datagen.errors import DatasetError
from datagen.layout import SPLITS

#: the parts, in the order of the fractions
PARTS = ("train", *SPLITS)

_MASK = np.uint64(0xFFFFFFFFFFFFFFFF)


def _splitmix64(z: np.ndarray) -> np.ndarray:
    """SplitMix64's finaliser, elementwise on uint64 (wrapping arithmetic)."""
    z = z + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return (z ^ (z >> np.uint64(31))) & _MASK


def scene_parts(
    scene_seed: np.ndarray, fractions: Sequence[float] = (0.8, 0.1, 0.1), seed: int = 0
) -> np.ndarray:
    """Part of each scene: 0 train, 1 validation, 2 test (int8, the shape of ``scene_seed``).

    Args:
        scene_seed: the rows' (or scenes') ``scene_seed`` values, integers >= 0.
        fractions: the (train, val, test) shares of scenes, normalised by their sum.
        seed: the split seed (``train.split_seed``): another seed, another split.
    """
    f = np.asarray(fractions, dtype=float)
    if f.shape != (3,) or np.any(f < 0) or f.sum() <= 0:
        raise DatasetError(
            f"split fractions: need 3 shares >= 0 (train, val, test), got {fractions}"
        )
    s = np.asarray(scene_seed, dtype=np.int64).astype(np.uint64)
    with np.errstate(over="ignore"):
        h = _splitmix64(s ^ _splitmix64(np.full(s.shape, int(seed), dtype=np.uint64)))
    u = (h >> np.uint64(11)).astype(np.float64) / float(1 << 53)  # uniform in [0, 1)
    edges = np.cumsum(f[:2]) / f.sum()
    return np.searchsorted(edges, u, side="right").astype(np.int8)
