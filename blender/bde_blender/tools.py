# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Finding the BDE command-line tools and running them."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import threading
import time
from typing import Callable, Optional


class BDEError(Exception):
    """A problem to show in Blender's report: one line, no traceback."""


# The project's build folder, when the add-on is loaded from a clone (blender/bde_blender).
_BUILD_TOOLS = os.path.normpath(os.path.join(os.path.dirname(os.path.realpath(__file__)), "..", "..",
                                            "build", "tools"))


def find_tool(name: str, folder: str = "") -> str:
    """The path of BDE tool `name`: in `folder` when one is set (the add-on's preference;
    no fallback then, so a wrong setting is never hidden), else on PATH, else in the
    project's build folder."""
    if folder:
        path = os.path.join(folder, name)
        if os.access(path, os.X_OK):
            return path
        raise BDEError(f"{name} not found in the BDE tools folder '{folder}' "
                       "(Edit > Preferences > Add-ons > BDE)")
    found = shutil.which(name)
    if found:
        return found
    path = os.path.join(_BUILD_TOOLS, name)
    if os.access(path, os.X_OK):
        return path
    raise BDEError(f"{name} not found: set the BDE tools folder in the add-on's preferences "
                   "(Edit > Preferences > Add-ons > BDE), put the tools on PATH, or build them "
                   "with ./setup.sh build")


def last_error_line(stderr: str) -> str:
    lines = [line.strip() for line in stderr.replace("\r", "\n").splitlines() if line.strip()]
    errors = [line for line in lines if ": error: " in line]
    return (errors or lines or ["no message"])[-1]


_LINE = re.compile(rb"^progress ([01]\.[0-9]+) (.+)$")


class _ProgressLines:
    """Follows the lines a BDE tool prints with --progress=lines, "progress 0.42 rendering",
    one per percent of each phase (the documented form for programs; the bars' wording may
    change). Fed stderr as it arrives; a line is read once it is whole."""

    def __init__(self, phase: str, progress: Callable[[float], None],
                 phase_started: Optional[Callable[[str], None]]):
        self.phase, self.progress, self.phase_started = phase, progress, phase_started
        self.tail, self.current = b"", None

    def feed(self, data: bytes) -> None:
        lines = (self.tail + data).split(b"\n")
        self.tail = lines.pop()  # the last line may be cut off: kept until it is whole
        for line in lines:
            match = _LINE.match(line)
            if not match:
                continue
            name = match.group(2).decode()
            if name != self.current:
                self.current = name
                if self.phase_started:
                    self.phase_started(name)
            if name == self.phase:
                self.progress(float(match.group(1)))


def run_with_progress(command: list[str], progress: Callable[[float], None],
                      cancelled: Callable[[], bool], phase: str = "rendering",
                      phase_started: Optional[Callable[[str], None]] = None) -> Optional[str]:
    """Runs a BDE tool with --progress=lines (added here), one phase after another:
    reports the fraction done of `phase`, calls `phase_started(name)` as each phase
    begins ("reading", "building the tree", "rendering"), ends the tool when
    `cancelled()` turns true (then returns None), raises BDEError with the tool's error
    line when it fails, and returns its stderr."""
    command = [*command, "--progress=lines"]
    try:
        process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    except OSError as e:
        raise BDEError(f"cannot run {command[0]}: {e.strerror}") from None
    chunks: list[bytes] = []

    def read() -> None:
        while True:
            chunk = process.stderr.read1(4096)
            if not chunk:
                return
            chunks.append(chunk)

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    lines, seen = _ProgressLines(phase, progress, phase_started), 0
    while process.poll() is None:
        if cancelled():
            process.terminate()
            process.wait()
            reader.join()
            return None
        count = len(chunks)
        lines.feed(b"".join(chunks[seen:count]))
        seen = count
        time.sleep(0.05)
    reader.join()
    lines.feed(b"".join(chunks[seen:]))
    stderr = b"".join(chunks).decode("utf-8", "replace")
    if process.returncode != 0:
        raise BDEError(last_error_line(stderr))
    return stderr
