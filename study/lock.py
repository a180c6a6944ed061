"""One study at a time in an --out directory: DIR/.lock, created atomically (O_CREAT | O_EXCL).

The lock holds the holder's pid, host name, start time and command, and (on Linux) the boot id
and the process's start time, so a pid reused by another process is not taken for the holder. The
study removes its lock on every exit it sees (done, error, Ctrl-C, SIGTERM, SIGHUP). A study
killed outright (SIGKILL, a crash of the machine) leaves it behind: a stale lock. The next study
into DIR takes over a lock whose holder provably no longer runs (same host name, and that pid is
gone, or is another process, or the machine has rebooted since) and says so; a lock held by a live
process, or written on another host, is refused with a message that names the holder and says to
remove DIR/.lock once sure no study runs there.

Taking over a stale lock is itself serialised by DIR/.lock.takeover (also O_EXCL, held for a
few file operations), so two studies that find the same stale lock cannot both take it.
"""

from __future__ import annotations

import json
import os
import socket
import sys
import time
from pathlib import Path

from .spec import SpecError

NAME = ".lock"
#: How long a study waits for another one's takeover of a stale lock before refusing.
TAKEOVER_WAIT_S = 2.0


def _identity(pid: int) -> str | None:
    """boot id and start time of process `pid` (Linux), None where /proc does not tell."""
    try:
        boot = Path("/proc/sys/kernel/random/boot_id").read_text().strip()
        stat = Path(f"/proc/{pid}/stat").read_text()
        return f"{boot}:{stat.rsplit(')', 1)[1].split()[19]}"
    except (OSError, IndexError):
        return None


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process
        return True
    return True


def _describe(holder: dict) -> str:
    return (f"pid {holder.get('pid')} on host {holder.get('host')}, started "
            f"{holder.get('started')}: {str(holder.get('command', '?'))[:160]}")


def _stale(holder: dict) -> str | None:
    """Why the lock's holder certainly no longer runs, or None."""
    if holder.get("host") != socket.gethostname() or not isinstance(holder.get("pid"), int):
        return None
    pid = holder["pid"]
    if not _alive(pid):
        return f"pid {pid} no longer runs on this host"
    ident, theirs = _identity(pid), holder.get("identity")
    if ident and theirs and ident != theirs:
        same_boot = ident.split(":")[0] == theirs.split(":")[0]
        return f"pid {pid} is another process now" if same_boot else "the host has rebooted since"
    return None


def _read(path: Path) -> tuple[str, dict | None] | None:
    """(text, parsed or None) of the lock; None when it has gone. Waits briefly for a lock that
    is still being written (its creator writes right after the O_EXCL create)."""
    for _ in range(10):
        try:
            text = path.read_text()
        except FileNotFoundError:
            return None
        try:
            holder = json.loads(text)
            if isinstance(holder, dict):
                return text, holder
        except ValueError:
            pass
        time.sleep(0.05)
    return text, None


class StudyLock:
    def __init__(self, out: Path):
        self.path = Path(out) / NAME
        self.text: str | None = None

    def acquire(self) -> StudyLock:
        me = {"pid": os.getpid(), "host": socket.gethostname(),
              "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "command": " ".join(sys.argv),
              "identity": _identity(os.getpid())}
        text = json.dumps(me) + "\n"
        deadline = time.monotonic() + TAKEOVER_WAIT_S
        took_over = None
        while True:
            try:
                fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644)
            except FileExistsError:
                pass
            except OSError as e:
                raise SpecError(f"--out {self.path.parent}: cannot create {self.path}: "
                                f"{e.strerror or e}") from None
            else:
                with os.fdopen(fd, "w") as f:
                    f.write(text)
                self.text = text
                if took_over:
                    print(f"warning: took over the stale lock {self.path}: {took_over}",
                          file=sys.stderr, flush=True)
                return self
            seen = _read(self.path)
            if seen is None:  # released meanwhile: try again
                continue
            seen_text, holder = seen
            if holder is None:
                raise SpecError(f"--out {self.path.parent}: locked by {self.path}, which is not a "
                                f"study's lock ({seen_text[:60]!r}); if no study runs in "
                                f"{self.path.parent}, remove {self.path}")
            why = _stale(holder)
            if why is None:
                raise SpecError(f"--out {self.path.parent}: another study holds {self.path} "
                                f"({_describe(holder)}); if it no longer runs, remove {self.path}")
            removed = self._take_over(seen_text)
            if removed:
                took_over = f"{_describe(holder)}: {why}"
            elif removed is None and time.monotonic() > deadline:
                mutex = self.path.with_name(NAME + ".takeover")
                raise SpecError(f"--out {self.path.parent}: {mutex} has stayed for "
                                f"{TAKEOVER_WAIT_S:g} s (a study killed while taking over a stale "
                                f"lock); if no study runs in {self.path.parent}, remove {mutex} "
                                f"and {self.path}")
            elif removed is None:
                time.sleep(0.05)

    def _take_over(self, stale_text: str) -> bool | None:
        """Remove the lock if it still is `stale_text`, under the takeover mutex: True if removed,
        False if it has changed meanwhile, None when another study holds the mutex."""
        mutex = self.path.with_name(NAME + ".takeover")
        try:
            os.close(os.open(mutex, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644))
        except FileExistsError:
            return None
        try:
            # Only a mutex holder removes another's lock, so the lock read here is the one removed.
            try:
                if self.path.read_text() != stale_text:
                    return False
            except FileNotFoundError:
                return False
            self.path.unlink()
            return True
        finally:
            mutex.unlink()

    def release(self) -> None:
        """Remove the lock if it is still this study's."""
        if self.text is None:
            return
        try:
            if self.path.read_text() == self.text:
                self.path.unlink()
        except FileNotFoundError:
            pass
        self.text = None

    def __enter__(self) -> StudyLock:
        return self.acquire()

    def __exit__(self, *exc) -> None:
        self.release()
