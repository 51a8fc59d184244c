#!/usr/bin/env python3
# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Keeps the command-line docs and the tools' --help in step: every option README's usage
block names for a tool exists in that tool's --help, and every option a --help lists is
named in README's usage of the tool (bde-bench's per-case options in docs/performance.md,
where each case's command is). The man pages are generated from --help (help2man), so
they are in step by construction.

usage: cli_docs_check.py TOOLS_DIR README [PERFORMANCE_MD]; exit 1 listing every mismatch."""

import re
import subprocess
import sys

OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*|-[a-zA-Z])(?![\w-])")
SUBCOMMANDS = {"bde-tile": ["split", "merge"],
               "bde-bench": ["convert", "knn", "rays", "normals", "render", "view", "scale"]}


def usage_block(readme):
    """The lines of README's tool usage block (the ```sh block that names bde-convert)."""
    for block in re.findall(r"```sh\n(.*?)```", open(readme).read(), re.S):
        if "bde-convert IN OUT" in block:
            return block.splitlines()
    sys.exit(f"{readme}: no usage block naming 'bde-convert IN OUT'")


def documented_options(lines):
    """Tool -> the options its usage lines name (comments left out)."""
    names, tool = {}, None
    for line in lines:
        code = line.split("#", 1)[0]
        first = code.split()[0] if code.split() else ""
        if first.startswith("bde-"):
            tool = first
        elif not code.startswith(" ") or not code.strip():
            if not code.strip():
                continue
            tool = None
        if tool:
            names.setdefault(tool, set()).update(OPTION.findall(code))
    return names


def help_options(command):
    """Each option of a --help as the set of its names (-q,--quiet -> {-q, --quiet})."""
    text = subprocess.run(command + ["--help"], capture_output=True, text=True).stdout
    options = []
    for line in text.splitlines():
        m = re.match(r"\s+((?:-[a-zA-Z],)?--?[a-z][\w-]*(?:,--[\w-]+)*)", line)
        if m and line.lstrip().startswith("-"):
            options.append(set(m.group(1).split(",")))
    return [o for o in options if not o & {"-h", "--help", "--version"}]


def main():
    tools, readme = sys.argv[1], sys.argv[2]
    performance = open(sys.argv[3]).read() if len(sys.argv) > 3 else ""
    documented = documented_options(usage_block(readme))
    problems = []
    for tool, named in sorted(documented.items()):
        commands = [[f"{tools}/{tool}"]] + [[f"{tools}/{tool}", s] for s in SUBCOMMANDS.get(tool, [])]
        listed = [o for c in commands for o in help_options(c)]
        known = set().union(*listed) if listed else set()
        for name in sorted(named - known):
            problems.append(f"README names {tool} {name}, which its --help does not list")
        for option in listed:
            if option & named:
                continue
            if tool == "bde-bench" and any(re.search(rf"(?<![\w-]){re.escape(n)}(?![\w-])", performance)
                                           for n in option):
                continue
            problems.append(f"{tool} --help lists {'/'.join(sorted(option))}, which README's usage "
                            "of it does not name")
    for p in problems:
        print(p)
    print(f"{len(documented)} tools, {len(problems)} mismatches")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
