#!/usr/bin/env python3
"""Entry point of `ffs.paper` (python/ffs/paper): see `python examples/paper_scenarios.py --help`."""

import sys

from ffs.paper import main

if __name__ == "__main__":
    main(sys.argv[1:])
