"""Names and limits shared by the campaign modules, and the error of an invalid campaign."""

from __future__ import annotations

SERVICER = "servicer"
TARGET = "target"
SERVICER_NAME = "FreeFloatingServicer"
TARGET_NAME = "TumblingTarget"
RESERVED_COLUMNS = ("case", "status", "error", "t_end", "wall_time_s", "worker")
DISTRIBUTIONS = ("grid", "uniform", "normal", "log-uniform")
REDUCTIONS = ("max", "min", "max-abs", "final", "mean", "rms", "crossing")
WINDOW_EPS = 1e-9  # s: communication points within 1 ns of a window end are inside (k·h rounds)
TOP_KEYS = {
    "name", "description", "fmu", "fmi", "stop_time", "step", "seed", "runs", "start", "parameters", "cases",
    "metrics", "target",
}


class CampaignError(Exception):
    """An invalid campaign: `errors` lists every problem as "key: message"."""

    def __init__(self, errors: list[str], source: str | None = None):
        self.errors = list(errors)
        self.source = source
        head = f"invalid campaign {source}" if source else "invalid campaign"
        super().__init__(head + ":\n" + "\n".join(f"  - {e}" for e in self.errors))

