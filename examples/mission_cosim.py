#!/usr/bin/env python3
"""Entry point of `ffs.mission` (python/ffs/mission.py): see `python examples/mission_cosim.py --help`."""

import sys

from ffs.mission import main

if __name__ == "__main__":
    main(sys.argv[1:])
