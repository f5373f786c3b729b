"""One command per output folder: an OS file lock on ``DIR/.odosil.lock``.

``odosil campaign`` and ``odosil falsify`` write a store (``campaign.sqlite``) and run
folders that a second command on the same folder would delete (a fresh start) or run
again (``--resume``). Each takes an exclusive ``flock`` on ``DIR/.odosil.lock`` before it
changes anything in DIR and holds it until it has written its last output; a second one
is refused (exit 2) with a message naming the holder (pid, host, command, since when),
which the holder writes into the file once it has the lock.

The lock belongs to the open file, not to a pid: it goes away with the process that
holds it however that process ends (even SIGKILL), so a stale lock file never blocks
anything. Processes forked by the holder (warm workers, their runs) share it: a folder
is free again only once they are gone too.
"""

from __future__ import annotations

import datetime
import fcntl
import json
import os
import socket
import sys
from pathlib import Path

from .errors import InputError, InputErrors

LOCK_NAME = ".odosil.lock"


def _command_line() -> str:
    try:
        with open("/proc/self/cmdline", "rb") as fh:
            parts = fh.read().split(b"\0")
        return " ".join(p.decode("utf-8", "backslashreplace") for p in parts if p)
    except OSError:
        return " ".join([sys.executable] + sys.argv)


class FolderLock:
    """The exclusive lock of ``folder`` (which must exist), for ``command`` (how the
    holder is named, e.g. ``odosil campaign``)."""

    def __init__(self, folder: Path, command: str):
        self.path = Path(folder) / LOCK_NAME
        self.command = command
        self.fd: int | None = None

    def acquire(self) -> "FolderLock":
        fd = os.open(self.path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _read_holder(fd)
            os.close(fd)
            raise InputErrors([InputError(
                self.path, "", f"a folder that no other odosil command is using ({self.command} "
                "takes an exclusive lock on it)",
                f"one in use by {holder}: wait for it to end or stop it, or use another --out")])
        except BaseException:
            os.close(fd)
            raise
        info = {"pid": os.getpid(), "host": socket.gethostname(), "command": _command_line(),
                "started": datetime.datetime.now(datetime.timezone.utc)
                .isoformat(timespec="seconds")}
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(info) + "\n").encode(), 0)
        self.fd = fd
        return self

    def release(self) -> None:
        if self.fd is None:
            return
        try:
            os.ftruncate(self.fd, 0)  # the holder's details are true only while it holds it
        except OSError:
            pass
        os.close(self.fd)  # closing the file releases the lock
        self.fd = None

    def __enter__(self) -> "FolderLock":
        return self.acquire()

    def __exit__(self, *exc: object) -> None:
        self.release()


def _read_holder(fd: int) -> str:
    try:
        info = json.loads(os.pread(fd, 65536, 0).decode("utf-8", "replace") or "{}")
    except (OSError, ValueError):
        info = {}
    if not isinstance(info, dict) or "pid" not in info:
        return "another process (it has not written its details yet)"
    return (f"pid {info.get('pid')} on host {info.get('host')} since {info.get('started')} "
            f"({info.get('command')})")
