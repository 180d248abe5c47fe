"""The campaign engine: cases on Dask (`dask.distributed`), a journal for resume, the results.

- No set-up: an embedded `LocalCluster` (processes, one thread each, one worker per core unless
  `workers` is given). `scheduler="tcp://host:port"`: the same campaign on an existing cluster
  (its workers need this package and fmpy installed; the FMUs are sent to them, no shared file
  system is assumed).
- Every finished case (ok or failed) is appended to `OUT/journal.jsonl` as soon as it arrives, one
  line per case, written and flushed by the client alone. A run started again on the same folder
  reads the journal and submits only the cases that are not in it; a torn last line (a killed
  client) is ignored. Cases lost with a worker that died more often than Dask retries are not
  journaled, so the next run does them.
- At the end the journal is compacted into the table (`results.parquet`, `results.csv`, rows
  sorted by case id), the Markdown summary and the plots (see `report.py`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import json
import math
import os
import pathlib
import signal
import sys
import threading
import time

from . import report
from .progress import Progress
from .simulate import run_case
from .campaign import Campaign
from .common import CampaignError

JOURNAL = "journal.jsonl"


class JournalMismatch(CampaignError):
    pass


@dataclasses.dataclass
class Outcome:
    out: pathlib.Path
    total: int
    ok: int
    failed: int
    missing: int  # not finished (interrupted, lost workers)
    resumed: int  # finished before this run started
    ran: int  # finished in this run
    seconds: float  # wall time of this run's cases (cluster start-up excluded)
    workers: int
    rows: list[dict]

    @property
    def complete(self) -> bool:
        return self.missing == 0

    @property
    def cases_per_minute(self) -> float:
        return 60.0 * self.ran / self.seconds if self.seconds > 0 and self.ran else math.nan


class Journal:
    """Append-only JSON lines: a header naming the campaign, then one finished case per line."""

    def __init__(self, path: pathlib.Path, campaign: Campaign, fresh: bool = False):
        self.path = path
        self.fp = campaign.fingerprint()
        self.rows: dict[int, dict] = {}
        if fresh and path.exists():
            path.unlink()
        if path.exists():
            lines = path.read_text().split("\n")
            header = None
            for n, line in enumerate(lines):
                if not line.strip():
                    continue
                try:
                    obj = json.loads(line)
                except json.JSONDecodeError:
                    if n >= len(lines) - 2:  # the torn last line of a killed run
                        continue
                    raise JournalMismatch([f"{path}: line {n + 1} is not JSON; remove the file or use --fresh"]) from None
                if header is None:
                    header = obj
                    if obj.get("fingerprint") != self.fp:
                        raise JournalMismatch([
                            f"{path.parent} holds the journal of another campaign ({obj.get('campaign')!r}, fingerprint "
                            f"{obj.get('fingerprint')} ≠ {self.fp}: the file, its seed or the FMU changed); use another --out, "
                            "or --fresh to discard it"
                        ])
                    continue
                self.rows[int(obj["case"])] = obj
            # rewrite without a torn tail, so that appends start on a fresh line
            if header is not None:
                self._rewrite(header)
                self._f = open(path, "a")
                return
        path.parent.mkdir(parents=True, exist_ok=True)
        self._f = open(path, "w")
        self._write({"campaign": campaign.name, "fingerprint": self.fp, "cases": "one JSON object per finished case"})

    def _rewrite(self, header):
        tmp = self.path.with_suffix(".tmp")
        with open(tmp, "w") as f:
            f.write(json.dumps(header) + "\n")
            for r in self.rows.values():
                f.write(json.dumps(r) + "\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, self.path)

    def _write(self, obj):
        self._f.write(json.dumps(obj) + "\n")
        self._f.flush()
        os.fsync(self._f.fileno())

    def append(self, row: dict):
        self.rows[int(row["case"])] = row
        self._write(row)

    def close(self):
        self._f.close()


def _same(a, b) -> bool:
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


@contextlib.contextmanager
def cluster(scheduler: str | None = None, workers: int | None = None, quiet: bool = True):
    """A `distributed.Client`: on `scheduler`, or on an embedded LocalCluster."""
    import logging

    from distributed import Client, LocalCluster

    if quiet:
        for name in ("distributed", "distributed.nanny", "distributed.scheduler", "distributed.worker", "tornado"):
            logging.getLogger(name).setLevel(logging.ERROR)
    if scheduler:
        client = Client(scheduler, timeout="30s")
        try:
            yield client
        finally:
            client.close()
        return
    n = workers or os.cpu_count() or 1
    with _sigint_ignored():  # the worker processes inherit it: Ctrl-C is the client's to handle
        lc = LocalCluster(
            n_workers=n, threads_per_worker=1, processes=True, dashboard_address=":0",  # no fixed port: no clash with another cluster
            silence_logs=logging.ERROR if quiet else logging.WARNING,
        )
    client = Client(lc)
    try:
        yield client
    finally:
        client.close()
        lc.close()


@contextlib.contextmanager
def _sigint_ignored():
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    old = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, old)


@contextlib.contextmanager
def _interrupt_flag():
    """SIGINT (Ctrl-C) and SIGTERM (a batch system ending the job) set a flag that the result loop
    checks, so that the campaign stops between two results, never inside a Dask call."""
    flag = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield flag
        return
    old = {}
    for sig in (signal.SIGINT, signal.SIGTERM):
        old[sig] = signal.signal(sig, lambda signum, frame: flag.set())
    try:
        yield flag
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


def _quiet_shutdown():
    """After an interrupt, Dask's own complaints about the cancelled work are noise."""
    import logging

    for name in ("distributed", "tornado", "tornado.application", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL)


def _threads(client) -> int:
    try:
        return sum(w.get("nthreads", 1) for w in client.scheduler_info()["workers"].values())
    except Exception:
        return 1


def run(
    campaign: Campaign,
    out,
    scheduler: str | None = None,
    workers: int | None = None,
    client=None,
    progress: bool = True,
    fresh: bool = False,
    plots: bool = True,
    stream=None,
    priority=None,
) -> Outcome:
    """Run (or resume) the campaign into folder `out`; returns what was done. Failed cases are
    results; KeyboardInterrupt propagates after the journal is closed (a later run resumes).
    `priority(inputs) -> int` (optional; the case's inputs and its `case` id): Dask runs higher priorities first (e.g. long cases
    first, against a long tail); it changes the order of execution only, never the table."""
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    stream = stream or sys.stderr
    journal = Journal(out / JOURNAL, campaign, fresh=fresh)
    n = campaign.n_cases
    for i, r in list(journal.rows.items()):
        if i >= n:
            continue
        expect = campaign.case_inputs(i)
        if any(not _same(r.get(k), v) for k, v in expect.items()):
            journal.close()
            raise JournalMismatch([f"{out / JOURNAL}: case {i} has inputs {({k: r.get(k) for k in expect})}, the campaign gives {expect}; use --fresh"])
    done_before = {i: r for i, r in journal.rows.items() if i < n}
    todo = [i for i in range(n) if i not in done_before]
    ran, seconds, n_workers, lost = 0, 0.0, 0, 0
    interrupted = False
    try:
        if todo:
            specs = [campaign.case_spec(i) for i in todo]
            with contextlib.ExitStack() as stack:
                if client is None:
                    client = stack.enter_context(cluster(scheduler, workers))
                ran, seconds, n_workers, lost = _submit(client, campaign, specs, journal, done_before, progress, stream, priority)
    except KeyboardInterrupt:
        interrupted = True
        raise
    finally:
        journal.close()
        if interrupted:
            print(
                f"\ninterrupted: {len(journal.rows)} of {n} cases are journaled in {out / JOURNAL}; run the same command again to resume",
                file=stream, flush=True,
            )
    rows = [journal.rows[i] for i in sorted(journal.rows) if i < n]
    outcome = Outcome(
        out=out, total=n, ok=sum(r["status"] == "ok" for r in rows), failed=sum(r["status"] != "ok" for r in rows),
        missing=n - len(rows), resumed=len(done_before), ran=ran, seconds=seconds, workers=n_workers, rows=rows,
    )
    report.write_all(campaign, outcome, plots=plots)
    return outcome


def _submit(client, campaign, specs, journal, done_before, progress, stream, priority=None):
    from distributed import as_completed

    fp = campaign.fingerprint()
    topic = f"ffs-campaign-{fp}-{os.getpid()}-{time.monotonic_ns()}"
    fmu_data = {}
    for inst, f in campaign.fmus.items():
        fmu_data[inst] = client.scatter(f.path.read_bytes(), broadcast=True, hash=False)
    started: set[int] = set()
    finished: set[int] = set()
    lock = threading.Lock()

    def on_event(event):
        _, msg = event
        with lock:
            started.add(int(msg["start"]))

    subscribed = True
    try:
        client.subscribe_topic(topic, on_event)
    except Exception:
        subscribed = False

    n_threads = _threads(client)
    bar = Progress(
        total=campaign.n_cases, done=len(done_before), failed=sum(r["status"] != "ok" for r in done_before.values()),
        stream=stream, enabled=progress, label=campaign.name, workers=n_threads,
    )
    t0 = time.perf_counter()
    if priority:  # submitted in that order too: the first tasks go out before the last are submitted
        specs = sorted(specs, key=lambda s: -int(priority(dict(s["inputs"], case=s["case"]))))
    futures = [
        client.submit(
            run_case, s, fmu_data, topic, key=f"ffs-case-{fp}-{s['case']}", pure=False, retries=0,
            priority=int(priority(dict(s["inputs"], case=s["case"]))) if priority else 0,
        )
        for s in specs
    ]
    stop = threading.Event()

    def running():
        with lock:
            if subscribed:
                return len(started - finished)
        return min(n_threads, len(specs) - len(finished))

    def redraw():
        while not stop.wait(0.25):
            bar.draw(running())

    th = threading.Thread(target=redraw, daemon=True)
    th.start()
    lost = 0
    ran = 0
    ac = as_completed(futures, with_results=True, raise_errors=False)
    try:
        with _interrupt_flag() as interrupted:
            while not ac.is_empty():
                if interrupted.is_set():
                    raise KeyboardInterrupt
                batch = ac.next_batch(block=False)
                if not batch:
                    time.sleep(0.02)
                    continue
                for fut, res in batch:
                    # A result in hand is kept even if the future's status has moved on since (its
                    # worker died after the result was fetched and Dask marks the data lost). Only
                    # a task that never returned (a worker died more often than allowed) is lost.
                    if not (isinstance(res, dict) and "case" in res):
                        lost += 1
                        exc = res[1] if isinstance(res, tuple) and len(res) == 3 else res
                        bar.note(f"case lost ({type(exc).__name__}: {exc}); it is not journaled and a later run will do it")
                        continue
                    journal.append(res)
                    ran += 1
                    with lock:
                        finished.add(int(res["case"]))
                    bar.update(res["status"] != "ok")
                    fut.release()
    except BaseException:
        stop.set()
        _quiet_shutdown()
        for f in futures:
            f.cancel()
        raise
    finally:
        stop.set()
        th.join()
        try:
            client.unsubscribe_topic(topic)
        except Exception:
            pass
    seconds = time.perf_counter() - t0
    bar.close(running=0)
    return ran, seconds, n_threads, lost
