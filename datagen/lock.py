"""The writer lock of one category of a dataset version: one run at a time, stale locks taken over.

The lock is an ``flock`` on ``<version>/.writer-category=<k>.lock``, which the kernel releases
when its process ends, however it ends: a killed run can never block the next one. The file
holds ``<pid> <host>`` of the run holding it and is emptied when a run ends normally, so a
non-empty file found by the next run names a run that was killed (or died) while writing: that
run's process is gone, and the new run takes over and resumes after its last complete shard.
"""

from __future__ import annotations

import fcntl
import os
import socket
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from datagen.errors import LockHeldError


@dataclass
class LockState:
    """What the lock file said when a run took it.

    Attributes:
        path: the lock file.
        stale: the ``<pid> <host>`` of a run that ended without releasing it, else None.
        stale_gone: that run's process no longer exists (checked on this host only).
    """

    path: Path
    stale: str | None = None
    stale_gone: bool | None = None

    def line(self) -> str | None:
        if self.stale is None:
            return None
        pid, _, host = self.stale.partition(" ")
        state = {True: "its process is gone", False: "its process still exists"}.get(
            self.stale_gone, "not checked: another host"
        )
        return (
            f"  writer lock: took over {self.path} from pid {pid} on {host or '?'} ({state}); "
            "resumed after its last complete shard"
        )


def process_exists(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True


def _previous(text: str) -> tuple[str | None, bool | None]:
    if not text:
        return None, None
    pid, _, host = text.partition(" ")
    if (host and host != socket.gethostname()) or not pid.isdigit():
        return text, None
    return text, not process_exists(int(pid))


@contextmanager
def writer_lock(path: Path, category: int, version: str) -> Iterator[LockState]:
    """Hold the writer lock of ``category`` of ``version`` at ``path``.

    Raises:
        LockHeldError: a live run holds it (names the lock file and the run's pid).
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a+") as f:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            f.seek(0)
            raise LockHeldError(path, f.read().strip() or "unknown", category, version) from None
        f.seek(0)
        state = LockState(path, *_previous(f.read().strip()))
        f.seek(0)
        f.truncate()
        f.write(f"{os.getpid()} {socket.gethostname()}")
        f.flush()
        try:
            yield state
        finally:
            f.seek(0)
            f.truncate()  # ended normally (or by an exception): nothing stale to report
            f.flush()
            fcntl.flock(f, fcntl.LOCK_UN)
