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


def test_the_scenarios_are_well_formed():
    """Names unique, every FMU compared, and the 2 ms prescribed-base scenario fed exactly its
    three inputs, without jitter (no build needed)."""
    import math
    import sys

    sys.path.insert(0, str(REPO / "scripts"))
    import bit_identity as bi
    from bit_identity.scenarios import Facility

    names = [s.name for s in bi.SCENARIOS]
    assert len(names) == len(set(names))
    assert {m for s in bi.SCENARIOS for m in s.models} == set(bi.MODELS)
    sc = next(s for s in bi.SCENARIOS if s.name == "servicer_prescribed_base_moving_friction_1g_2ms")
    assert len(sc.steps) == 1500 and set(sc.steps) == {2e-3}
    for k, t in ((0, 0.0), (7, 0.014), (1499, 2.998)):
        assert sc.inputs(k, t) == {"baseMotion.position[1]": 0.01 * math.sin(2 * t),
                                   "baseMotion.velocity[1]": 0.02 * math.cos(2 * t), "baseMotion.orientation[1]": 1.0}
    assert Facility.links(6) == [(f"{g}[{i}]", f"{g}[{i}]") for g in ("q", "qd") for i in range(1, 7)]


def test_the_facility_master_counts_the_servicers_joints():
    import sys
    from types import SimpleNamespace as V

    sys.path.insert(0, str(REPO / "scripts"))
    from bit_identity.runner import joint_count

    md = V(modelVariables=[V(name=n, causality=c) for n, c in
                           [("q0[1]", "parameter"), ("q[1]", "output"), ("q[2]", "output"), ("qd[1]", "output"),
                            ("q[3]", "output"), ("q[10]", "output"), ("tau[1]", "output"), ("q[4]", "input")]])
    assert joint_count(md) == 4
