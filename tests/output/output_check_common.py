"""Helpers shared by the output layer's script checks (run with Debian's /usr/bin/python3)."""

import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from test_data import SKIP, require  # noqa: E402


def args(need_tools=True):
    """FIXTURE SHARED_DIR WORK_DIR, and the folder of the shared d3plot tools (d3plot_raw.py,
    d3plot_check.py; not vendored: their authors gave them no licence), skipping without them."""
    if len(sys.argv) != 4:
        print("usage: %s FIXTURE SHARED_DIR WORK_DIR" % sys.argv[0], file=sys.stderr)
        sys.exit(2)
    fixture, shared, work = sys.argv[1:]
    tools = os.path.dirname(require("tools/d3plot_raw.py", shared)) if need_tools else None
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return fixture, shared, tools, work


def require_vtk():
    try:
        import vtkmodules.vtkIOLSDyna  # noqa: F401
    except ImportError as exc:
        print("SKIP: VTK is not importable (%s); install python3-vtk9, run with /usr/bin/python3" % exc)
        sys.exit(SKIP)


def open_lsdyna(path):
    """vtkLSDynaReader on a d3plot family with every point and cell array switched on, points at
    their reference positions (the geometry section), so nodes are identified by where they were."""
    from vtkmodules.vtkIOLSDyna import vtkLSDynaReader
    r = vtkLSDynaReader()
    r.SetFileName(path)
    r.UpdateInformation()
    for i in range(r.GetNumberOfPointArrays()):
        r.SetPointArrayStatus(i, 1)
    for ct in range(7):
        for i in range(r.GetNumberOfCellArrays(ct)):
            r.SetCellArrayStatus(ct, i, 1)
    r.SetDeformedMesh(0)
    return r


def run(cmd, ok=(0,)):
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode not in ok:
        print("FAIL: %s exited %d\n%s\n%s" % (" ".join(cmd), p.returncode, p.stdout[-3000:], p.stderr[-3000:]))
        sys.exit(1)
    return p


def json_of(text):
    """JSON printed by a tool, without the COUNTS line d3plot_raw appends."""
    i = text.rfind("\nCOUNTS")
    return json.loads(text if i < 0 else text[:i])


class Checker:
    def __init__(self):
        self.failures = []
        self.checks = 0

    def expect(self, cond, what):
        self.checks += 1
        if not cond:
            self.failures.append(what)

    def close(self, name, files=None):
        """Exit 1 on a failure, else skipped when some of `files` (test_data.Files) were missing."""
        for f in self.failures[:40]:
            print("FAIL:", f)
        if self.failures:
            print("%s: %d of %d checks failed" % (name, len(self.failures), self.checks))
            sys.exit(1)
        print("%s: %d checks passed" % (name, self.checks))
        if files is not None:
            files.skip_unless_complete()
        sys.exit(0)


def close(a, b, rel=1e-6, abs_=1e-6):
    return abs(a - b) <= max(abs_, rel * max(abs(a), abs(b)))
