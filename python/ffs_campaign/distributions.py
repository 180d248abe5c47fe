"""The campaign's parameters and their draws: grid values, or uniform, log-uniform and
(truncated) normal distributions, each draw from its own stream SeedSequence(seed, (r, crc32(name)))."""

from __future__ import annotations

import dataclasses
import math
import zlib

@dataclasses.dataclass
class Parameter:
    name: str
    distribution: str
    variables: list[tuple[str, str]]  # (instance, FMU variable)
    relative: bool = False
    values: list | None = None  # grid
    low: float | None = None
    high: float | None = None
    mean: float | None = None
    std: float | None = None

    @property
    def random(self) -> bool:
        return self.distribution != "grid"

    def draw(self, seed: int, r: int) -> float:
        import numpy as np

        ss = np.random.SeedSequence(entropy=seed, spawn_key=(r, zlib.crc32(self.name.encode())))
        rng = np.random.default_rng(ss)
        if self.distribution == "uniform":
            return float(rng.uniform(self.low, self.high))
        if self.distribution == "log-uniform":
            return float(math.exp(rng.uniform(math.log(self.low), math.log(self.high))))
        lo = -math.inf if self.low is None else self.low
        hi = math.inf if self.high is None else self.high
        for _ in range(10_000):  # truncated normal by rejection (validated: the interval is not negligible)
            x = float(rng.normal(self.mean, self.std))
            if lo <= x <= hi:
                return x
        raise RuntimeError(f"parameter {self.name}: no draw inside [{lo}, {hi}] in 10000 tries")
