"""A progress bar: done / failed / running counts and an ETA from this run's rate.

On a terminal it redraws one line in place; otherwise (a log file, CI) it prints a line at most
every 10 s and at the end, so logs stay short.
"""

from __future__ import annotations

import sys
import threading
import time


def _hms(s: float) -> str:
    if s != s or s == float("inf"):
        return "--:--"
    s = int(round(s))
    h, rem = divmod(s, 3600)
    m, sec = divmod(rem, 60)
    return f"{h}:{m:02d}:{sec:02d}" if h else f"{m:02d}:{sec:02d}"


class Progress:
    def __init__(self, total, done=0, failed=0, stream=None, enabled=True, label="", workers=1, width=28):
        self.total, self.done, self.failed = total, done, failed
        self.resumed = done
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.label = label
        self.width = width
        self.workers = workers
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self.t0 = time.perf_counter()
        self.last_line = 0.0
        self.running = 0
        self.lock = threading.Lock()
        if enabled and done:
            self._print(f"{label}: resuming, {done} of {total} cases already done ({failed} failed)")

    def _print(self, text):
        if self.tty:
            self.stream.write("\r\x1b[2K" + text + "\n")
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def line(self) -> str:
        frac = self.done / self.total if self.total else 1.0
        fill = int(round(self.width * frac))
        bar = "█" * fill + "·" * (self.width - fill)
        new = self.done - self.resumed
        el = time.perf_counter() - self.t0
        eta = el / new * (self.total - self.done) if new else float("nan")
        return (
            f"{self.label} [{bar}] {self.done}/{self.total} done, {self.failed} failed, {self.running} running"
            f" | {_hms(el)} elapsed, ETA {_hms(eta) if self.done < self.total else '00:00'}"
        )

    def draw(self, running: int | None = None, force=False):
        if not self.enabled:
            return
        with self.lock:
            if running is not None:
                self.running = running
            if self.tty:
                self.stream.write("\r\x1b[2K" + self.line())
                self.stream.flush()
            elif force or time.perf_counter() - self.last_line >= 10.0:
                self.last_line = time.perf_counter()
                self.stream.write(self.line() + "\n")
                self.stream.flush()

    def update(self, failed: bool):
        with self.lock:
            self.done += 1
            self.failed += int(failed)
        if self.tty:
            self.draw()

    def note(self, text):
        """Printed even without a bar: something the user must know (a lost case)."""
        with self.lock:
            self._print(text)

    def close(self, running=0):
        if not self.enabled:
            return
        self.running = running
        with self.lock:
            if self.tty:
                self.stream.write("\r\x1b[2K" + self.line() + "\n")
            else:
                self.stream.write(self.line() + "\n")
            self.stream.flush()
