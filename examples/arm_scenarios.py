#!/usr/bin/env python3
"""Entry point of `ffs.arms` (python/ffs/arms.py): the paper's scenarios on any arm built from
its URDF; see `python examples/arm_scenarios.py --help`."""

import sys

from ffs.arms import main

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
