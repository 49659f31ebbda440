"""Box spaces: gymnasium.spaces.Box when gymnasium is importable, else a small class with the same surface
(low, high, shape, dtype, sample(), contains(), seed())."""
from __future__ import annotations

import numpy as np

try:  # gymnasium is optional: finerl depends on numpy only
    import gymnasium as _gym
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None

HAVE_GYMNASIUM = _gym is not None


class FallbackBox:
    """A continuous box of float32 values, as gymnasium.spaces.Box (used when gymnasium is not installed)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        self.dtype = np.dtype(dtype)
        low = np.asarray(low, dtype=self.dtype)
        high = np.asarray(high, dtype=self.dtype)
        if shape is not None:
            low = np.broadcast_to(low, shape).astype(self.dtype)
            high = np.broadcast_to(high, shape).astype(self.dtype)
        if low.shape != high.shape:
            raise ValueError(f"Box: low has shape {low.shape}, high {high.shape}")
        if np.any(low > high):
            raise ValueError("Box: low > high in some dimension")
        self.low, self.high = low, high
        self.shape = low.shape
        self._np_random = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._np_random = np.random.default_rng(seed)
        return [seed]

    @property
    def np_random(self):
        return self._np_random

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(np.isfinite(self.low))), bool(np.all(np.isfinite(self.high)))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        """Uniform in bounded dimensions; normal, shifted exponential or exponential in the others (as
        gymnasium's Box)."""
        lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
        out = np.empty(self.shape, dtype=np.float64)
        bounded = np.isfinite(lo) & np.isfinite(hi)
        only_low = np.isfinite(lo) & ~np.isfinite(hi)
        only_high = ~np.isfinite(lo) & np.isfinite(hi)
        unbounded = ~np.isfinite(lo) & ~np.isfinite(hi)
        rng = self._np_random
        out[bounded] = rng.uniform(lo[bounded], hi[bounded])
        out[only_low] = lo[only_low] + rng.exponential(size=int(only_low.sum()))
        out[only_high] = hi[only_high] - rng.exponential(size=int(only_high.sum()))
        out[unbounded] = rng.normal(size=int(unbounded.sum()))
        return out.astype(self.dtype)

    def contains(self, x) -> bool:
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(
            np.can_cast(x.dtype, self.dtype)
            and x.shape == self.shape
            and np.all(x >= self.low)
            and np.all(x <= self.high)
        )

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (
            isinstance(other, FallbackBox)
            and self.shape == other.shape
            and self.dtype == other.dtype
            and np.array_equal(self.low, other.low)
            and np.array_equal(self.high, other.high)
        )


Box = _gym.spaces.Box if HAVE_GYMNASIUM else FallbackBox


def box(low, high):
    """A float32 Box of finerl's bounds (numpy arrays)."""
    return Box(low=np.asarray(low, np.float32), high=np.asarray(high, np.float32), dtype=np.float32)


def batched(space, n):
    """The space of n stacked samples of `space` (Gymnasium's batch_space for a Box)."""
    return Box(
        low=np.broadcast_to(space.low, (n,) + space.shape).copy(),
        high=np.broadcast_to(space.high, (n,) + space.shape).copy(),
        dtype=space.dtype,
    )
