# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""docs/architecture.md's file map names every C++ file of modules/ and tools/, and only
files that exist: a file added, moved or removed without its line fails here.

Usage: file_map_check.py SOURCE_DIR
"""
import os
import re
import sys


def listed_files(architecture):
    """The files the map names, as paths from the source folder."""
    section = architecture[architecture.index("## Files"):architecture.index("## Decisions")]
    folder, files = None, set()
    for line in section.splitlines():
        heading = re.match(r"### \w+ \(`([^`]+)`", line)
        if heading:
            folder = heading.group(1).rstrip("/")
            continue
        if line.startswith("- ") and folder:
            names = line.split(":")[0]  # the names before the description
            for name in re.findall(r"`([^`]+\.(?:h|cpp))`", names):
                files.add(os.path.normpath(os.path.join(folder, name)))
    return files


def source_files(root):
    """Every .h and .cpp file under modules/ and tools/."""
    found = set()
    for top in ("modules", "tools"):
        for folder, _, names in os.walk(os.path.join(root, top)):
            for name in names:
                if name.endswith((".h", ".cpp")):
                    found.add(os.path.relpath(os.path.join(folder, name), root))
    return found


def main():
    root = sys.argv[1]
    with open(os.path.join(root, "docs", "architecture.md"), encoding="utf-8") as f:
        listed = listed_files(f.read())
    present = source_files(root)
    failed = False
    for path in sorted(present - listed):
        print(f"file_map_check: {path} is not in docs/architecture.md's file map")
        failed = True
    for path in sorted(listed - present):
        print(f"file_map_check: docs/architecture.md's file map names {path}, which does not exist")
        failed = True
    if not failed:
        print(f"file_map_check: the {len(present)} files of modules/ and tools/ are all in the map")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
