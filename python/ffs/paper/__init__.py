"""The paper pipeline (examples/paper_scenarios.py): `scenarios` (definitions, one run, its
metrics), `sweep` (the §4.3 stiffness study, also as a campaign), `figures`, `report`
(results.md / results.csv) and `pipeline.main`, which runs them on one Dask cluster."""

from .pipeline import main
from .scenarios import DURATIONS, SCENARIOS, init_worker, run, scenario_task
from .sweep import step_check, sweep_campaign, sweep_settings, sweep_task

__all__ = ["DURATIONS", "SCENARIOS", "init_worker", "main", "run", "scenario_task", "step_check", "sweep_campaign", "sweep_settings", "sweep_task"]
