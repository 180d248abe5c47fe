#!/usr/bin/env python3
"""Entry point of `ffs.facility` (python/ffs/facility): see `python examples/facility_cosim.py --help`."""

import sys

from ffs.facility import main

if __name__ == "__main__":
    main(sys.argv[1:])
