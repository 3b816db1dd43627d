#!/usr/bin/env python3
"""Runs every command example of docs/*.md and README.md and checks its exit code (0).

An example is a line in a fenced block that starts with `autotiler`, `gap8-emu` (either as
a build path or bare, optionally after `$ `), with its `\\` continuation lines; `NAME=value`
lines of the same block set shell variables for the lines after them. Skipped, with the
reason printed: synopses (upper-case placeholders such as DIR or GRAPH, `[...]`), examples
that need ../shared or the guest build when they are absent, and the two that rewrite
checked-in files (`calibrate` without -o, `explore -o docs/report`: scripts/update-report.sh
runs that one). The commands run in a scratch folder whose graphs/ and tests/ are the
source tree's and whose build/ is the build tree, with ../shared beside it, so every output
lands in the scratch folder or the build tree.

Usage: doc_examples.py SOURCE_DIR BUILD_DIR
"""
import glob
import os
import re
import subprocess
import sys
import tempfile

PLACEHOLDER = re.compile(r"\b[A-Z][A-Z0-9_]*[A-Z0-9]\b|\[|\.\.\.")
COMMAND = re.compile(r"^(build/autotiler/cli/)?autotiler [-a-z]|^(build/runtime/emu/)?gap8-emu [-a-z]")
ASSIGN = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*=\S+$")


def examples(path):
    """(line number, command or assignment) of every example in the file's fenced blocks."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out, fenced, i = [], False, 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("```"):
            fenced = not fenced
            if not fenced:
                out.append((i + 1, None))  # the block's end forgets its variables
            i += 1
            continue
        if fenced:
            start = i + 1
            s = line.strip()
            if s.startswith("$ "):
                s = s[2:]
            while s.endswith("\\") and i + 1 < len(lines):
                i += 1
                s = s[:-1].rstrip() + " " + lines[i].strip()
            s = re.sub(r"\s+#.*$", "", s)
            if COMMAND.match(s) or ASSIGN.match(s):
                out.append((start, s))
        i += 1
    return out


def skip_reason(cmd, shared, build):
    if PLACEHOLDER.search(cmd.replace("--", " ")):
        return "a synopsis (placeholders)"
    words = cmd.split()
    if words[1:2] == ["calibrate"] and "-o" not in words:
        return "rewrites autotiler/tiling/cost_table.inc"
    if "-o docs/" in cmd:
        return "rewrites docs/ (scripts/update-report.sh)"
    if ("../shared" in cmd or "$w" in cmd) and not os.path.isdir(shared):
        return "../shared is absent"
    if "build/gap8/" in cmd:
        m = re.search(r"build/gap8/\S+", cmd)
        if not os.path.exists(os.path.join(build, m.group(0)[len("build/"):])):
            return "the guest build is absent"
    return None


def main():
    src, build = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    shared = os.path.join(os.path.dirname(src), "shared")
    tmp = tempfile.mkdtemp(prefix="at-doc-examples-")
    work = os.path.join(tmp, "work")
    os.mkdir(work)
    for name in ("graphs", "tests"):
        os.symlink(os.path.join(src, name), os.path.join(work, name))
    os.symlink(build, os.path.join(work, "build"))
    if os.path.isdir(shared):
        os.symlink(shared, os.path.join(tmp, "shared"))
    tools = {"autotiler": os.path.join(build, "autotiler/cli/autotiler"),
             "gap8-emu": os.path.join(build, "runtime/emu/gap8-emu")}
    passed = failed = skipped = 0
    files = sorted(glob.glob(os.path.join(src, "docs", "*.md"))) + [os.path.join(src, "README.md")]
    for path in files:
        rel = os.path.relpath(path, src)
        env = {}
        for line, cmd in examples(path):
            if cmd is None:
                env = {}
                continue
            if ASSIGN.match(cmd):
                k, v = cmd.split("=", 1)
                env[k] = v
                continue
            where = f"{rel}:{line}"
            why = skip_reason(cmd, os.path.join(tmp, "shared"), build)
            if why:
                print(f"skip {where}: {why}: {cmd}")
                skipped += 1
                continue
            first, rest = cmd.split(" ", 1)
            exe = tools.get(os.path.basename(first))
            script = "".join(f"{k}={v}\n" for k, v in env.items()) + f"'{exe}' {rest}"
            r = subprocess.run(["bash", "-c", script], cwd=work, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, errors="replace", timeout=1200)
            if r.returncode == 0:
                print(f"ok   {where}: {cmd}")
                passed += 1
            else:
                print(f"FAIL {where}: exit {r.returncode}: {cmd}\n{r.stderr[-2000:]}")
                failed += 1
    subprocess.run(["rm", "-rf", tmp])
    print(f"doc examples: {passed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
