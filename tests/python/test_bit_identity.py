"""Every output bit of the four FMUs against a git revision (scripts/bit_identity.sh,
docs/bit_identity.md). The revision's build takes minutes, so this runs only on request:

    FFS_BIT_IDENTITY=1 bash scripts/test.sh            # against 5e49c6c, --strict
    FFS_BIT_IDENTITY=1 FFS_BIT_IDENTITY_REV=REV ...    # against another revision, --common
"""

import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
# The revision every output bit is held to (docs/bit_identity.md, *Against bec9f80*).
REFERENCE = "5e49c6c"


@pytest.mark.skipif(os.environ.get("FFS_BIT_IDENTITY") != "1",
                    reason="set FFS_BIT_IDENTITY=1 to build the reference revision (minutes) and compare every "
                           "output bit of the four FMUs with it (scripts/bit_identity.sh)")
def test_every_output_bit_matches_the_reference_revision():
    rev = os.environ.get("FFS_BIT_IDENTITY_REV", REFERENCE)
    # Against the reference every value must hold, FIXED excuses none (--strict). An older
    # revision lacks variables (the capture's, docs/model.md section 11): --common compares the
    # outputs both builds declare, still bit for bit.
    flag = "--strict" if rev == REFERENCE else "--common"
    proc = subprocess.run(["bash", str(REPO / "scripts" / "bit_identity.sh"), rev, "--diffs", "5", flag],
                          cwd=REPO, capture_output=True, text=True, timeout=3 * 3600)
    print(proc.stdout)
    assert proc.returncode == 0, f"bit identity against {rev} failed:\n{proc.stdout}\n{proc.stderr[-4000:]}"


def test_the_comparison_sees_signed_zeros_nan_payloads_and_one_ulp():
    """The comparison of scripts/bit_identity/ works on bit patterns (no build needed)."""
    import struct
    import sys

    import numpy as np

    sys.path.insert(0, str(REPO / "scripts"))
    import bit_identity as bi

    def bits(*xs):
        return np.array([xs], dtype=np.float64).view(np.uint64)

    nan2 = struct.unpack("<d", struct.pack("<Q", 0x7FF8000000000001))[0]
    a = bits(0.0, float("nan"), 1.0, 2.5)
    typ = ["Real"] * 4
    assert bi.compare_bits(a, a.copy(), typ)[1] == 0
    _, n, d = bi.compare_bits(a, bits(-0.0, float("nan"), 1.0, 2.5), typ)
    assert (n, d) == (1, 0.0)
    _, n, d = bi.compare_bits(a, bits(0.0, nan2, 1.0, 2.5), typ)
    assert n == 1 and np.isnan(d)
    _, n, d = bi.compare_bits(a, bits(0.0, float("nan"), np.nextafter(1.0, 2.0), 2.5), typ)
    assert (n, d) == (1, 2.0**-52)
