"""Writes the hand-made seed inputs of the fuzz targets into fuzz/seeds/<target>/ (the fuzzer
grows fuzz/corpus/ from them; see fuzz/README.md). The byte layout is the one that
fuzz/src/harness.rs reads: call_sequence = model, loggingOn, then ops with their arguments;
state_bytes = model, mode, instance byte (fresh if % 8 == 0, then initialized if & 8), then mode-specific bytes; urdf_text = the file's bytes."""

import pathlib
import struct

ROOT = pathlib.Path(__file__).resolve().parent
GOOD = (ROOT.parent / "resources" / "servicer.urdf").read_text()

# op codes of harness::call_sequence
SETUP, ENTER, EXIT, STEP, STEP_AT, SET_REAL, SET_REAL_BAD, SET_INT, SET_BOOL, SET_STRING = range(10)
GET_REALS, GET_OTHERS, TERMINATE, RESET, GET_STATE, SET_STATE, FREE_STATE, SERIALIZE = range(10, 18)
DEBUG_LOGGING, STATUS, UNSUPPORTED, BAD_ARRAYS, REINSTANTIATE, STEPS = range(18, 24)
# indices into harness::INTERESTING
ZERO, ONE, MS, HALF_MS, TEN_MS, TENTH, NAN, INF, TWELVE = 0, 2, 4, 5, 7, 8, 22, 23, 28


def setup(start=ZERO, stop_on=0, stop=ZERO):
    return [SETUP, 0, ZERO, start, stop_on, stop]


def steps(n):
    return [STEPS, n - 1] + [1] * n


def u16(i):
    return list(struct.pack("<H", i))


INIT = setup() + [ENTER, EXIT]
CALLS = {
    "servicer_run": [0, 0] + INIT + steps(20) + [GET_REALS] + steps(20) + [TERMINATE],
    "tumbling_run": [1, 0] + INIT + steps(20) + [GET_REALS, GET_OTHERS, TERMINATE],
    "servicer_logging_on": [0, 1] + INIT + steps(5) + [GET_OTHERS],
    "state_round_trip": [0, 0] + INIT + steps(10) + [GET_STATE] + steps(10) + [SET_STATE] + u16(0)
    + [SERIALIZE] + u16(0) + [1] + steps(3) + [FREE_STATE, 0],
    "tumbling_state": [1, 0] + INIT + steps(10) + [GET_STATE, SERIALIZE] + u16(0) + [1, SET_STATE] + u16(1) + steps(3),
    "reset_loop": [0, 0] + INIT + steps(5) + [RESET] + INIT + steps(5) + [RESET, RESET] + INIT + steps(2),
    "parameters": [0, 0] + setup() + [ENTER, SET_REAL, 3] + u16(5) + [MS] + u16(40) + [TENTH] + u16(7) + [ONE]
    + u16(11) + [HALF_MS] + [EXIT] + steps(10),
    "bad_values": [0, 0] + setup() + [ENTER, SET_REAL_BAD, 0] + u16(3) + [NAN] + u16(9) + [INF, EXIT] + steps(2),
    "urdf_names": [0, 0] + setup() + [ENTER, SET_STRING] + u16(0) + [2, 3, EXIT, RESET] + setup()
    + [ENTER, SET_STRING] + u16(0) + [2, 6, EXIT, RESET] + setup() + [ENTER, SET_STRING] + u16(0) + [1, EXIT],
    "integers": [0, 0] + setup() + [ENTER, SET_INT] + u16(0) + [5, EXIT, RESET] + setup() + [ENTER, SET_INT]
    + u16(1) + [1, SET_BOOL] + u16(0) + [0, EXIT] + steps(5),
    "illegal": [0, 0, STEP, MS, 1, EXIT, GET_REALS, ENTER, ENTER, EXIT, EXIT, TERMINATE, TERMINATE, STEP, MS, 1],
    "step_sizes": [0, 0] + INIT + [STEP, HALF_MS, 1, STEP, 26, 1, STEP, ZERO, 1, STEP, TEN_MS, 1, STEP_AT, MS, ONE, 1],
    "stop_time": [1, 0] + setup(ZERO, 1, TENTH) + [ENTER, EXIT, STEP, TEN_MS, 1] * 12,
    "debug_logging": [0, 0, DEBUG_LOGGING, 1, 2, 0, 4, DEBUG_LOGGING, 0, 1, 0] + INIT + [DEBUG_LOGGING, 1, 0] + steps(2),
    "status": [0, 0] + INIT + steps(1) + [STATUS, 0, 0, STATUS, 2, 1, STATUS, 3, 3, STATUS, 1, 2, STATUS, 0, 4],
    "unsupported": [1, 0] + INIT + [UNSUPPORTED, 0, UNSUPPORTED, 1, UNSUPPORTED, 2, UNSUPPORTED, 3, BAD_ARRAYS, 0]
    + u16(1) + [BAD_ARRAYS, 1] + u16(2) + [BAD_ARRAYS, 2],
    "reinstantiate": [0, 0] + INIT + steps(2) + [REINSTANTIATE, 1, 5, 0] + INIT + steps(2)
    + [REINSTANTIATE, 0, 0, 0, REINSTANTIATE, 0, 1, 0, REINSTANTIATE, 0, 2, 0] + INIT
    + [REINSTANTIATE, 1, 3, 0, REINSTANTIATE, 0, 4, 0] + INIT + steps(1),
    "error_then_restore": [0, 0] + INIT + steps(3) + [GET_STATE, STEP_AT, MS, 12, 1, SET_STATE] + u16(0) + steps(3),
}


def urdf_variants():
    yield "default", GOOD
    yield "continuous", GOOD.replace('name="joint7" type="revolute"', 'name="joint7" type="continuous"')
    yield "fixed_camera", GOOD.replace("</robot>", '<link name="camera"><inertial><origin xyz="0.1 0 0"/>'
                                       '<mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" '
                                       'izz="0.001"/></inertial></link><joint name="camera_joint" type="fixed">'
                                       '<parent link="link3"/><child link="camera"/><origin xyz="0 0.05 0.1"/></joint>'
                                       "</robot>")
    yield "six_joints", GOOD.replace('name="joint7" type="revolute"', 'name="joint7" type="fixed"')
    yield "prismatic", GOOD.replace('name="joint5" type="revolute"', 'name="joint5" type="prismatic"')
    yield "zero_mass", GOOD.replace('<mass value="1.3"/>', '<mass value="0"/>')
    yield "nan_mass", GOOD.replace('<mass value="2.54"/>', '<mass value="NaN"/>')
    yield "missing_link", GOOD.replace('<parent link="link3"/>', '<parent link="link_three"/>')
    yield "zero_axis", GOOD.replace('<axis xyz="0 1 0"/>', '<axis xyz="0 0 0"/>', 1)
    yield "deep", GOOD.replace('<link name="link3">', '<link name="link3">' + "<n>" * 31 + "</n>" * 31, 1)
    yield "doctype", "<!DOCTYPE robot [<!ENTITY a 'b'>]>" + GOOD
    yield "comments", GOOD.replace("<link ", "<!-- a --><link ").replace("<joint ", "<?pi x?><joint ")
    yield "not_urdf", "root:x:0:0::/root:/bin/bash\n"
    yield "other_root", "<html><body/></html>"
    yield "truncated", GOOD[: len(GOOD) // 2]
    yield "entities", GOOD.replace('name="base"', 'name="b&amp;&#x41;se"').replace('link="base"', 'link="b&amp;&#65;se"')


def state_seeds():
    yield "servicer_unchanged", bytes([0, 2, 0])
    yield "tumbling_unchanged", bytes([1, 3, 8])
    yield "servicer_raw_empty", bytes([0, 0, 1])
    yield "servicer_sealed_empty", bytes([0, 1, 8])
    yield "servicer_time_nan", bytes([0, 2, 0]) + bytes(u16(1)) + bytes([2, NAN])
    yield "servicer_flip", bytes([0, 2, 0]) + bytes(u16(300)) + bytes([1, 3])
    yield "servicer_truncate", bytes([0, 2, 0]) + bytes(u16(200)) + bytes([3])
    yield "servicer_insert", bytes([0, 2, 0]) + bytes(u16(60)) + bytes([4, 0x41])
    yield "tumbling_edit_real", bytes([1, 2, 0]) + bytes(u16(9)) + bytes([2, TWELVE])
    yield "tumbling_remove", bytes([1, 2, 0]) + bytes(u16(20)) + bytes([5])


def known_findings():
    """Inputs that break an invariant today, for bugs that another part of issue 10 fixes
    (fuzz/README.md): replayed by an ignored test until then, not by the suite. fuzz/known/
    also holds crash inputs the fuzzer found (copied from fuzz/artifacts/), listed in
    fuzz/README.md."""
    # Item 5: a sealed state with FMI state byte 8 (fatal) is accepted; the instance is then
    # fatal for good (fmi2GetFMUstate of the state just restored fails).
    yield "state_bytes", "fatal_state_byte", bytes([0, 2, 0]) + bytes(u16(0)) + bytes([0, 8])


def main():
    for target, items in [
        ("call_sequence", ((k, bytes(v)) for k, v in CALLS.items())),
        ("urdf_text", ((k, v.encode()) for k, v in urdf_variants())),
        ("state_bytes", state_seeds()),
    ]:
        d = ROOT / "seeds" / target
        d.mkdir(parents=True, exist_ok=True)
        for name, data in items:
            (d / name).write_bytes(data)
    for target, name, data in known_findings():
        d = ROOT / "known" / target
        d.mkdir(parents=True, exist_ok=True)
        (d / name).write_bytes(data)


if __name__ == "__main__":
    main()
