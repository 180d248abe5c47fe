#!/usr/bin/env python3
"""Entry point of `ffs.capture` (python/ffs/capture.py): see `python examples/capture_cosim.py --help`."""

import sys

from ffs.capture import main

if __name__ == "__main__":
    main(sys.argv[1:])
