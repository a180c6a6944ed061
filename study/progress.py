"""A progress bar with an ETA on stderr: redrawn in place on a terminal, a line every 10 % or
30 s otherwise (CI logs)."""

from __future__ import annotations

import sys
import time


def _hms(s: float) -> str:
    s = int(round(s))
    return f"{s // 3600}h{s % 3600 // 60:02d}m" if s >= 3600 else f"{s // 60}m{s % 60:02d}s"


class Progress:
    def __init__(self, total: int, already: int = 0, enabled: bool = True, stream=None):
        self.total, self.already, self.done = total, already, 0
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.t0 = time.monotonic()
        self.last_print, self.last_decile = 0.0, -1
        if already:  # said even without the bar: what a resume skips is part of its log
            print(f"resuming: {already} rows done, {total} to run", file=self.stream, flush=True)

    def line(self) -> str:
        el = time.monotonic() - self.t0
        rate = self.done / el if el > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else float("inf")
        width = 30
        fill = int(width * self.done / self.total) if self.total else width
        return (f"[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} rows "
                f"{100 * self.done / max(self.total, 1):5.1f} %  {rate:.2f} rows/s  "
                f"elapsed {_hms(el)}  ETA {_hms(eta) if eta != float('inf') else '?'}")

    def update(self, n: int) -> None:
        self.done += n
        if not self.enabled:
            return
        now = time.monotonic()
        decile = 10 * self.done // max(self.total, 1)
        if self.tty:
            if now - self.last_print > 0.2 or self.done == self.total:
                print("\r" + self.line(), end="", file=self.stream, flush=True)
                self.last_print = now
        elif decile != self.last_decile or now - self.last_print > 30:
            print(self.line(), file=self.stream, flush=True)
            self.last_print, self.last_decile = now, decile

    def close(self) -> None:
        if self.enabled and self.tty:
            print(file=self.stream, flush=True)
