"""The progress line: points done, failed, running, and the time left at this session's rate. Redrawn in place on
a terminal; elsewhere (CI, a log file) a line every tenth of the study or every 30 s."""
from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, total: int, stream=sys.stderr, enabled: bool = True):
        self.total = total
        self.done = 0
        self.failed = 0
        self.running = 0
        self.stream = stream
        self.enabled = enabled
        self.tty = stream.isatty()
        self.started = time.monotonic()
        self._printed_at = 0.0
        self._printed_done = 0

    def update(self, done: int = 0, failed: int = 0, running: int | None = None):
        self.done += done
        self.failed += failed
        if running is not None:
            self.running = running
        if self.enabled and self._due():
            self._print()

    def line(self) -> str:
        finished = self.done + self.failed
        elapsed = time.monotonic() - self.started
        if finished and finished < self.total:
            eta = f", {_duration(elapsed / finished * (self.total - finished))} left"
        else:
            eta = ""
        return (f"{finished}/{self.total} points: {self.done} done, {self.failed} failed, {self.running} running, "
                f"{_duration(elapsed)} elapsed{eta}")

    def finish(self):
        if self.enabled and (self.tty or self._printed_done != self.done + self.failed):
            self._print()
            if self.tty:
                self.stream.write("\n")

    def _due(self) -> bool:
        if self.tty:
            return True
        finished = self.done + self.failed
        return (finished - self._printed_done >= max(1, self.total // 10)
                or time.monotonic() - self._printed_at >= 30)

    def _print(self):
        text = self.line()
        self.stream.write(f"\r{text}\033[K" if self.tty else text + "\n")
        self.stream.flush()
        self._printed_at = time.monotonic()
        self._printed_done = self.done + self.failed


def _duration(seconds: float) -> str:
    seconds = int(round(seconds))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60:02d} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60:02d} min"
