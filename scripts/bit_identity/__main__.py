"""`python scripts/bit_identity ...` (the folder as a script) or `python -m bit_identity ...`."""

import pathlib
import sys

if not __package__:  # run as a folder: make `bit_identity` importable as the package it is
    sys.path[0] = str(pathlib.Path(__file__).resolve().parent.parent)

from bit_identity.cli import main  # noqa: E402

sys.exit(main())
