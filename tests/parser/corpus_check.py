#!/usr/bin/env python3
"""Every entry deck of the corpus behaves as corpus/expectations.json says.

Runs `valsalva check --json` on each deck and checks the exit status, that stdout is exactly one
JSON object, the counts of decks marked "ok" (computed independently, see corpus/manifest.json),
that errors carry a file:line location, and that keyword counts match the manifest for single-file
decks. The decks are the copies in tests/data where their licence allowed vendoring, else those of the
shared folder (skipped, naming them, without it). Usage: corpus_check.py VALSALVA SHARED_DIR
"""
import json
import os
import re
import subprocess
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from test_data import Files, require  # noqa: E402

valsalva, shared = sys.argv[1], sys.argv[2]
expect = json.load(open(require("corpus/expectations.json", shared)))
manifest = json.load(open(require("corpus/manifest.json", shared)))["files"]
files = Files(shared)
located = re.compile(r"^\S+:\d+: error: .+", re.M)
failures = []


def fail(name, why):
    failures.append(f"{name}: {why}")


for name, exp in expect.items():
    if not name.startswith("dyna/"):
        continue
    path = files(f"corpus/{name}")
    if path is None:
        continue
    try:
        p = subprocess.run([valsalva, "check", "--json", path], capture_output=True, text=True, timeout=120,
                           errors="replace")
    except subprocess.TimeoutExpired:
        fail(name, "timed out (a hang)")
        continue
    if p.returncode not in (0, 2):
        fail(name, f"exit status {p.returncode} (crash?): {p.stderr[-500:]}")
        continue
    try:
        out = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        fail(name, f"stdout is not one JSON object: {e}: {p.stdout[:200]!r}")
        continue
    kind = exp["expect"]
    if kind == "ok":
        if p.returncode != 0:
            fail(name, f"expected success, got {p.returncode}: {p.stderr[-800:]}")
            continue
        for key in ("nodes", "parts", "curves"):
            if out[key] != exp[key]:
                fail(name, f"{key}: {out[key]} != {exp[key]}")
        if exp.get("elements") is not None and out["elements"] != exp["elements"]:
            fail(name, f"elements: {out['elements']} != {exp['elements']}")
    elif kind == "error":
        if p.returncode != 2:
            fail(name, f"expected exit 2, got {p.returncode}")
        elif not located.search(p.stderr):
            fail(name, f"no file:line error on stderr: {p.stderr[-500:]}")
    elif kind == "ok-or-error":
        if p.returncode == 2 and not located.search(p.stderr):
            fail(name, f"exit 2 without a file:line error: {p.stderr[-500:]}")
    # Keyword block counts against the independent manifest, for decks read from one file.
    facts = manifest.get(name)
    if facts and not facts.get("includes") and p.returncode == 0:
        want = {k["keyword"]: k["count"] for k in facts["keywords"]}
        if out["keywords"] != want:
            diff = {k: (out["keywords"].get(k), want.get(k)) for k in set(out["keywords"]) | set(want)
                    if out["keywords"].get(k) != want.get(k)}
            fail(name, f"keyword counts differ from the manifest (ours, manifest): {diff}")
    print(f"{'ok ' if not any(f.startswith(name + ':') for f in failures) else 'BAD'} {name} "
          f"(exit {p.returncode}, expect {kind})")

if failures:
    print("\n".join(failures))
    sys.exit(1)
files.skip_unless_complete()
print("all corpus decks behave as expected")
