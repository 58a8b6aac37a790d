#!/usr/bin/env python3
"""Runs every ```sh block of README.md, so that the README's commands and the CLI cannot drift apart.

usage: readme_commands.py README.md --exe VALSALVA [--section TITLE] [--cap DECK=T ...] [--install BUILD_DIR]

Each command line of each ```sh block runs in one fresh scratch folder (blocks in order, so later
commands see what earlier ones wrote) with `./build/valsalva` / `valsalva` replaced by VALSALVA. A
command fails on a non-zero exit status or when a file it names with -o/--output is missing after it.
A block right after `<!-- no-run: REASON -->` is skipped and reported with its reason. `run` gets `--ncpu 1` (tests run on one
thread; on a busy machine OpenMP threads wait for each other) and, with --cap DECK=T, `run DECK`
gets `--tend T` (a valve beat takes minutes); each change is printed. A command that runs past 120 s fails and says to cap it. --section runs only the blocks under that `## TITLE`.
--install BUILD_DIR: first `cmake --install BUILD_DIR --prefix TMP`, then run with TMP/bin/valsalva
from a folder outside the source and build trees, and check that every bundled file it reports
using lies under TMP (the installed binary must not reach back into the source tree).
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time

NO_RUN = re.compile(r"<!--\s*no-run:\s*(.*?)\s*-->")
BUNDLED = re.compile(r"using the bundled (\S+)")
LIMIT_S = 120
CURVES = re.compile(r"; curves (\S+)$", re.M)


def blocks(readme):
    """(section, line number, [command lines], no-run reason or None) for each ```sh block."""
    out, section, reason, cur = [], "", None, None
    for n, line in enumerate(open(readme, encoding="utf-8"), 1):
        s = line.rstrip("\n")
        if cur is not None:
            if s.startswith("```"):
                out.append(cur)
                cur = None
            else:
                cur[2].append(s)
            continue
        if s.startswith("## "):
            section = s[3:].strip()
        m = NO_RUN.search(s)
        if m:
            reason = m.group(1)
        elif s.startswith("```sh"):
            cur = (section, n, [], reason)
            reason = None
        elif s.strip():
            reason = None  # a marker counts for the block right after it only
    return out


def commands(lines):
    """Shell words of each command (comments dropped, backslash continuations joined)."""
    out, pending = [], ""
    for s in lines:
        if s.rstrip().endswith("\\"):
            pending += s.rstrip()[:-1] + " "
            continue
        words = shlex.split(pending + s, comments=True)
        pending = ""
        if words:
            out.append(words)
    return out


def prepare(words, exe, caps):
    """The command as run and what was changed in it."""
    if words[0] not in ("./build/valsalva", "valsalva"):
        return words, None
    words = [exe] + words[1:]
    extra = []
    if len(words) > 2 and words[1] == "run":
        if words[2] in caps and "--tend" not in words:
            extra += ["--tend", caps[words[2]]]
        if "--ncpu" not in words:
            extra += ["--ncpu", "1"]
    return words + extra, "appended " + " ".join(extra) if extra else None


def outputs(words):
    return [words[k + 1] for k, w in enumerate(words[:-1]) if w in ("-o", "--output")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("readme")
    ap.add_argument("--exe", help="the valsalva binary to run")
    ap.add_argument("--section")
    ap.add_argument("--cap", action="append", default=[], metavar="DECK=T")
    ap.add_argument("--install", metavar="BUILD_DIR")
    a = ap.parse_args()
    caps = dict(c.split("=", 1) for c in a.cap)
    scratch = tempfile.TemporaryDirectory(prefix="valsalva_readme_")
    prefix = None
    exe = a.exe
    if a.install:
        prefix = os.path.join(scratch.name, "prefix")
        r = subprocess.run(["cmake", "--install", a.install, "--prefix", prefix], capture_output=True, text=True)
        if r.returncode:
            print(r.stdout + r.stderr)
            print(f"error: cmake --install {a.install} failed ({r.returncode})")
            return 1
        exe = os.path.join(prefix, "bin", "valsalva")
    if not exe:
        ap.error("give --exe or --install")
    exe = os.path.abspath(exe)
    print(f"valsalva = {exe}")
    work = os.path.join(scratch.name, "work")
    os.makedirs(work)
    env = {k: v for k, v in os.environ.items() if k != "VALSALVA_DATA_DIR"}
    ran, failed, skipped = 0, [], []
    for section, line, text, reason in blocks(a.readme):
        if a.section and section != a.section:
            continue
        where = f"{a.readme}:{line} ({section})"
        if reason is not None:
            skipped.append(f"{where}: {reason}")
            continue
        for words in commands(text):
            argv, change = prepare(words, exe, caps)
            shown = " ".join(shlex.quote(w) for w in words)
            print(f"$ {shown}" + (f"    [{change}]" if change else ""), flush=True)
            t0 = time.monotonic()
            try:
                r = subprocess.run(argv, cwd=work, env=env, capture_output=True, text=True, timeout=LIMIT_S)
            except subprocess.TimeoutExpired:
                failed.append(f"{where}: `{shown}`: still running after {LIMIT_S} s (give it a --cap)")
                print(f"  FAILED: still running after {LIMIT_S} s")
                continue
            ran += 1
            log = r.stdout + r.stderr
            problem = f"exit status {r.returncode}" if r.returncode else ""
            missing = [o for o in outputs(words) if not os.path.exists(os.path.join(work, o))]
            if not problem and missing:
                problem = "did not write " + ", ".join(missing)
            if not problem and prefix:
                # Files reached through the bundled data must be the installed ones.
                deck_dir = os.path.dirname(os.path.join(work, (outputs(words) or [""])[0]))
                for p in BUNDLED.findall(log) + [os.path.join(deck_dir, c) for c in CURVES.findall(log)]:
                    if not os.path.realpath(p).startswith(os.path.realpath(prefix) + os.sep):
                        problem = f"used {p}, outside the install prefix {prefix}"
            tail = "\n".join(log.strip().splitlines()[-6:])
            print(f"  {time.monotonic() - t0:.1f} s" + (f"\n  {tail}".replace("\n", "\n  ") if tail else ""))
            if problem:
                failed.append(f"{where}: `{shown}`: {problem}")
                print(f"  FAILED: {problem}\n{log}")
    for s in skipped:
        print(f"not run: {s}")
    for f in failed:
        print(f"error: {f}")
    if ran == 0:
        print("error: no command was run")
        return 1
    print(f"{ran - len(failed)} passed, {len(failed)} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
