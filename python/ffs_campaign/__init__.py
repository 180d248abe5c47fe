"""ffs-campaign: Monte Carlo dispersions and sweeps of FreeFloatingServicer.fmu on Dask.

    ffs-campaign run CAMPAIGN.toml [--out DIR] [--scheduler ADDRESS] [--workers N] [--runs N]

From Python:

    import ffs_campaign
    c = ffs_campaign.load("examples/campaigns/stiffness_dispersion.toml", runs=4)
    outcome = ffs_campaign.run(c, "out/campaigns/stiffness_dispersion")

`from_dict` builds a campaign from the same structure as the TOML file (ffs.paper.sweep
does that for its stiffness sweep); `cluster()` gives a Dask client to share between campaigns and
other tasks.
"""

from .engine import JournalMismatch, Outcome, cluster, run
from .campaign import Campaign
from .common import CampaignError
from .validate import from_dict, load

__all__ = ["Campaign", "CampaignError", "JournalMismatch", "Outcome", "cluster", "from_dict", "load", "run"]
