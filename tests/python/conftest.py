"""Fixtures for the tests of the packaged FMUs (built by `cargo run --release -p fmu-build`)."""

import os
import pathlib
import shutil
import tempfile
from ctypes import byref

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi1 import FMICallException, calloc, free
from fmpy.logging import addLoggerProxy

REPO = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target")) / "fmu"
if not FMU_DIR.is_absolute():
    FMU_DIR = REPO / FMU_DIR
# The main jobs that tests run write their replay pages without the film strip (a Chromium run
# each); tests/python/test_replay.py draws one strip itself.
os.environ.setdefault("FFS_REPLAY_STRIP", "0")


@pytest.fixture(autouse=True)
def _working_directory_is_the_repository():
    """fmpy's FMU2Slave chdirs into the FMU's binaries folder while it loads the library and back
    after; two threads instantiating at once (the tests of instances on two threads) can leave
    the process in that folder, which the fixture then deletes, and every later FMU2Slave fails
    in os.getcwd(). Each test starts and ends in the repository."""
    os.chdir(REPO)
    yield
    os.chdir(REPO)


@pytest.fixture(autouse=True)
def _fmpy_logger_restored():
    """A test's `simulate_fmu(logger=...)` leaves fmpy's native logger proxy pointing at a
    callback that is freed when the call returns; the next run without a logger would call it
    (ffs.fmus.restore_fmpy_logger). Each test ends with fmpy's own logger restored."""
    yield
    from ffs.fmus import restore_fmpy_logger

    restore_fmpy_logger()


def fmu_path(name: str) -> pathlib.Path:
    p = FMU_DIR / f"{name}.fmu"
    if not p.is_file():
        pytest.fail(f"{p} does not exist: run `cargo run --release -p fmu-build` first")
    return p


@pytest.fixture(scope="session")
def fmu_dir() -> pathlib.Path:
    """The folder of the three packaged FMUs (each one checked to be there)."""
    for name in ("FreeFloatingServicer", "TumblingTarget", "BaseEmulator"):
        fmu_path(name)
    return FMU_DIR


@pytest.fixture(scope="session")
def servicer_fmu() -> pathlib.Path:
    return fmu_path("FreeFloatingServicer")


@pytest.fixture(scope="session")
def tumbling_fmu() -> pathlib.Path:
    return fmu_path("TumblingTarget")


# fmpy's native logger proxy keeps ONE process-wide pointer to the last Python logger given to
# addLoggerProxy, and every FMU instance (simulate_fmu's too) logs through it. A logger that
# was garbage-collected would then be called from C: keep every one alive for the session.
_LOGGERS_KEEP_ALIVE = []


class Unpacked:
    """An extracted FMU with helpers to make FMU2Slave instances that record log messages."""

    def __init__(self, fmu: pathlib.Path, directory: str):
        self.fmu = fmu
        self.dir = directory
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []

        def log(env, name, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        self._logger = fmi2CallbackLoggerTYPE(log)
        cb = fmi2CallbackFunctions()
        cb.logger = self._logger
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))  # formats "%s" + argument in C, as a real importer does
        self.callbacks = cb
        _LOGGERS_KEEP_ALIVE.append((self._logger, cb))

    def slave(self, name="instance", guid=None, logging_on=False) -> FMU2Slave:
        s = FMU2Slave(
            guid=guid or self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        return s

    def initializing(self, name="instance"):
        """A new instance in initialization mode (fmi2SetupExperiment at t = 0 done)."""
        s = self.slave(name)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        return s

    def expect_bad_states_refused(self, s, data: bytes, byte: int, mask: int, cut: int, fresh="fresh"):
        """A serialized FMU state with one byte flipped (`data[byte] ^= mask`) is refused by `s` as
        corrupted, and one cut short by `cut` bytes by a new instance as of the wrong length, both
        with fmi2Error. Returns the new instance (to be freed)."""
        bad = bytearray(data)
        bad[byte] ^= mask
        expect_error(self, lambda: s.deSerializeFMUstate(bytes(bad)), "corrupted")
        other = self.slave(fresh)
        expect_error(self, lambda: other.deSerializeFMUstate(data[:-cut]), "length")
        return other

    def last_error(self) -> str:
        errs = [m for (st, _, m) in self.messages if st >= 3]
        return errs[-1] if errs else ""


def init(s, reals=None, integers=None, booleans=None, vr=None, start=0.0):
    """Setup at `start`, initialization mode with these start values (by name, through vr), exit."""
    s.setupExperiment(startTime=start)
    s.enterInitializationMode()
    for name, value in (reals or {}).items():
        s.setReal([vr[name]], [value])
    for name, value in (integers or {}).items():
        s.setInteger([vr[name]], [value])
    for name, value in (booleans or {}).items():
        s.setBoolean([vr[name]], [value])
    s.exitInitializationMode()


def expect_error(u, call, needle):
    """`call()` fails with fmi2Error and the FMU's last error message contains `needle`."""
    with pytest.raises(FMICallException) as e:
        call()
    assert e.value.status == 3, f"expected fmi2Error, got status {e.value.status}"
    assert needle in u.last_error(), f"expected {needle!r} in the log, got {u.last_error()!r}"


def _unpacked(fmu: pathlib.Path, prefix: str):
    d = tempfile.mkdtemp(prefix=prefix)  # a space in it: percent-encoded resource URI
    extract(str(fmu), d)
    yield Unpacked(fmu, d)
    shutil.rmtree(d, ignore_errors=True)


@pytest.fixture()
def tumbling(tumbling_fmu):
    yield from _unpacked(tumbling_fmu, "tumbling target ")


@pytest.fixture()
def servicer(servicer_fmu):
    yield from _unpacked(servicer_fmu, "free floating servicer ")


@pytest.fixture()
def emulator(fmu_dir):
    yield from _unpacked(fmu_dir / "BaseEmulator.fmu", "base emulator ")
