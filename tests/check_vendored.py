#!/usr/bin/env python3
"""The data vendored in tests/data stays true to its source: every file is named in tests/data/SOURCES.md
(itself or the folder it is in), and, where the shared folder exists, is byte-identical to its original there
(skipped without it). Usage: check_vendored.py SHARED_DIR
"""
import filecmp
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from test_data import VENDORED, shared_folder, skip  # noqa: E402

OWN = {"SOURCES.md", ".gitattributes"}  # this folder's own files, not copies

shared = sys.argv[1]
sources = open(os.path.join(VENDORED, "SOURCES.md"), encoding="utf-8").read()
failures, copies = [], []
for d, _, names in os.walk(VENDORED):
    for n in names:
        rel = os.path.relpath(os.path.join(d, n), VENDORED)
        if rel in OWN or rel.startswith("LICENSES" + os.sep):
            continue
        copies.append(rel)
        folder = os.path.dirname(rel) + "/"  # a d3plot family is named by its folder
        if "`%s`" % rel not in sources and "`%s`" % folder not in sources:
            failures.append("%s is not named in tests/data/SOURCES.md" % rel)
for lic in os.listdir(os.path.join(VENDORED, "LICENSES")):
    if "`LICENSES/%s`" % lic not in sources:
        failures.append("LICENSES/%s is not named in tests/data/SOURCES.md" % lic)

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
if not os.path.isdir(shared):
    skip("%d vendored files named in SOURCES.md; comparing them with their originals needs %s"
         % (len(copies), shared_folder(shared)))
for rel in copies:
    original = os.path.join(shared, rel)
    if not os.path.isfile(original):
        failures.append("%s: no original in %s" % (rel, shared))
    elif not filecmp.cmp(os.path.join(VENDORED, rel), original, shallow=False):
        failures.append("%s differs from %s (copy it again)" % (rel, original))
if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("%d vendored files named in SOURCES.md and identical to the shared folder's" % len(copies))
