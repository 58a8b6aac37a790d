#!/usr/bin/python3
"""End to end: `valsalva run` writes d3plot families that VTK's vtkLSDynaReader reads, and the values
VTK sees are the solver's: every state's time, the displacement of every node and the stress of every
solid and shell, against closed forms.

  rigid:   a hex block and a shell plate translating freely at v0: u = v0 t, no stress.
  stretch: every node of a hex block and of a shell plate driven along x = F(t) X (displacement
           curves, F linear in t): u = (F - I) X and the St. Venant-Kirchhoff stress of
           *MAT_ELASTIC (shells in plane stress).

usage: check_run_vtk.py VALSALVA WORK_DIR      (run with Debian's /usr/bin/python3 + python3-vtk9)
Exit 77 (ctest: skipped) when VTK is not importable.
"""

import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "output"))
from output_check_common import open_lsdyna  # noqa: E402

E, NU, RHO = 1000.0, 0.3, 1.0e-9
LAM = E * NU / ((1 + NU) * (1 - 2 * NU))
MU = E / (2 * (1 + NU))


def header(tend, dt_plot):
    return ("*KEYWORD\n*CONTROL_TERMINATION\n%10.4g\n*CONTROL_TIMESTEP\n%10.4g%10.4g\n"
            "*DATABASE_BINARY_D3PLOT\n%10.4g\n*DATABASE_GLSTAT\n%10.4g\n") % (tend, 0.0, 0.8, dt_plot, dt_plot)


def parts():
    return ("*MAT_ELASTIC\n%10d%10.4g%10.4g%10.4g\n" % (1, RHO, E, NU) +
            "*SECTION_SOLID\n%10d%10d\n" % (1, 2) +
            "*SECTION_SHELL\n%10d%10d%10.4g%10d\n%10.4g%10.4g%10.4g%10.4g\n" % (2, 2, 5.0 / 6.0, 3, 0.1, 0.1, 0.1, 0.1) +
            "*PART\nblock\n%10d%10d%10d\n*PART\nplate\n%10d%10d%10d\n" % (1, 1, 1, 2, 2, 1))


def mesh():
    """2x2x2 hexes on [0,2]^3 (nodes 1-27, part 1) and 2x2 shells on [0,2]^2 at z = 5 (nodes 101-109)."""
    nodes, hexes, shells = {}, [], []
    nid = lambda i, j, k: 1 + i + 3 * j + 9 * k
    for k in range(3):
        for j in range(3):
            for i in range(3):
                nodes[nid(i, j, k)] = (float(i), float(j), float(k))
    for k in range(2):
        for j in range(2):
            for i in range(2):
                hexes.append([nid(i, j, k), nid(i + 1, j, k), nid(i + 1, j + 1, k), nid(i, j + 1, k),
                              nid(i, j, k + 1), nid(i + 1, j, k + 1), nid(i + 1, j + 1, k + 1), nid(i, j + 1, k + 1)])
    sid = lambda i, j: 101 + i + 3 * j
    for j in range(3):
        for i in range(3):
            nodes[sid(i, j)] = (float(i), float(j), 5.0)
    for j in range(2):
        for i in range(2):
            shells.append([sid(i, j), sid(i + 1, j), sid(i + 1, j + 1), sid(i, j + 1)])
    text = "*NODE\n" + "".join("%8d%16.9g%16.9g%16.9g\n" % (n, *x) for n, x in nodes.items())
    text += "*ELEMENT_SOLID\n" + "".join("%8d%8d" % (e + 1, 1) + "".join("%8d" % q for q in c) + "\n"
                                         for e, c in enumerate(hexes))
    text += "*ELEMENT_SHELL\n" + "".join("%8d%8d" % (e + 1, 2) + "".join("%8d" % q for q in c) + "\n"
                                         for e, c in enumerate(shells))
    return nodes, text


V0 = (10.0, -5.0, 2.0)
F_SOLID = (1.02, 0.995, 0.99)  # diagonal, reached at T
F_SHELL = (1.02, 0.99)          # in-plane diagonal; the thickness is the law's
T_STRETCH = 0.01


def rigid_deck():
    nodes, text = mesh()
    return (header(0.01, 0.002) + parts() + text +
            "*INITIAL_VELOCITY_NODE\n" + "".join("%10d%10.4g%10.4g%10.4g\n" % (n, *V0) for n in nodes) + "*END\n")


def stretch_deck():
    nodes, text = mesh()
    pm, curves, lc = "*BOUNDARY_PRESCRIBED_MOTION_NODE\n", "", 0
    for n, x in nodes.items():
        shell = n > 100
        f = (F_SHELL[0], F_SHELL[1], 1.0) if shell else F_SOLID
        for c in range(3):
            lc += 1
            pm += "%10d%10d%10d%10d%10.4g\n" % (n, c + 1, 2, lc, 1.0)
            u = (f[c] - 1.0) * x[c]
            # Linear in t to T, then held (one point past the end time).
            curves += "*DEFINE_CURVE\n%10d\n%20.12e%20.12e\n%20.12e%20.12e\n%20.12e%20.12e\n" % (
                lc, 0.0, 0.0, T_STRETCH, u, 1.0, u)
    return header(T_STRETCH, 0.002) + parts() + text + pm + curves + "*END\n"


def svk_solid(f):
    e = [0.5 * (a * a - 1) for a in f]
    tr = sum(e)
    J = f[0] * f[1] * f[2]
    return [f[i] ** 2 * (LAM * tr + 2 * MU * e[i]) / J for i in range(3)]


def svk_shell(f1, f2):
    e1, e2 = 0.5 * (f1 * f1 - 1), 0.5 * (f2 * f2 - 1)
    e3 = -LAM * (e1 + e2) / (LAM + 2 * MU)
    l3 = math.sqrt(1 + 2 * e3)
    lam_s = 2 * MU * LAM / (LAM + 2 * MU)
    J = f1 * f2 * l3
    s1 = lam_s * (e1 + e2) + 2 * MU * e1
    s2 = lam_s * (e1 + e2) + 2 * MU * e2
    return [f1 * f1 * s1 / J, f2 * f2 * s2 / J, 0.0]


def close(a, b, rel, abs_):
    return abs(a - b) <= max(abs_, rel * max(abs(a), abs(b)))


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    exe, work = sys.argv[1:]
    try:
        from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    except ImportError as exc:
        print("SKIP: VTK is not importable (%s); install python3-vtk9, run with /usr/bin/python3" % exc)
        return 77
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    failures, checks = [], [0]

    def expect(cond, what):
        checks[0] += 1
        if not cond:
            failures.append(what)

    for name, deck, tend in (("rigid", rigid_deck(), 0.01), ("stretch", stretch_deck(), T_STRETCH)):
        path = os.path.join(work, name + ".k")
        open(path, "w").write(deck)
        out = os.path.join(work, name)
        p = subprocess.run([exe, "run", path, "--out", out, "--quiet", "--ncpu", "1"], capture_output=True, text=True)
        if p.returncode != 0:
            print("FAIL: %s: valsalva run exited %d\n%s%s" % (name, p.returncode, p.stdout[-2000:], p.stderr[-2000:]))
            return 1
        r = open_lsdyna(os.path.join(out, "d3plot"))  # reference positions: the expected values follow from them
        n = r.GetNumberOfTimeSteps()
        times = [r.GetTimeValue(k) for k in range(n)]
        # States every 0.002 from 0, written at the first step past each (the step is ~1e-6 here).
        expect(n == 6, "%s: %d states, expected 6" % (name, n))
        expect(all(abs(t - 0.002 * k) < 2e-5 for k, t in enumerate(times)), "%s: times %s" % (name, times))
        expect(r.GetNumberOfNodes() == 27 + 9, "%s: %d nodes" % (name, r.GetNumberOfNodes()))
        for k, t in enumerate(times):
            r.SetTimeStep(k)
            r.Update()
            mb = r.GetOutput()
            a = min(t / T_STRETCH, 1.0)
            for b in range(mb.GetNumberOfBlocks()):
                ug = mb.GetBlock(b)
                part = mb.GetMetaData(b).Get(vtkMultiBlockDataSet.NAME())
                where = "%s state %d (t = %g) part %s" % (name, k, t, part)
                pd, cd = ug.GetPointData(), ug.GetCellData()
                defl = pd.GetArray("Deflection")
                expect(defl is not None, where + ": no Deflection array")
                if defl is None:
                    continue
                for i in range(ug.GetNumberOfPoints()):
                    X = ug.GetPoint(i)
                    if name == "rigid":
                        want = [v * t for v in V0]
                    else:
                        f = (F_SHELL[0], F_SHELL[1], 1.0) if X[2] == 5.0 else F_SOLID
                        want = [a * (f[c] - 1) * X[c] for c in range(3)]
                    got = defl.GetTuple3(i)
                    # d3plot keeps current coordinates in single precision and VTK subtracts the
                    # reference ones: half an ulp of a 5 mm coordinate each, 1e-6 mm.
                    expect(all(close(g, w, 2e-6, 1e-6) for g, w in zip(got, want)),
                           where + ": node at %s: displacement %s != %s" % (X, got, want))
                s = cd.GetArray("Stress")
                expect(s is not None and ug.GetNumberOfCells() == (8 if part == "block" else 4),
                       where + ": %d cells, Stress %s" % (ug.GetNumberOfCells(), s is not None))
                if s is None:
                    continue
                if name == "rigid":
                    want = [0.0] * 6
                elif part == "block":
                    f = [1 + a * (F_SOLID[c] - 1) for c in range(3)]
                    want = svk_solid(f) + [0.0, 0.0, 0.0]
                else:
                    want = svk_shell(1 + a * (F_SHELL[0] - 1), 1 + a * (F_SHELL[1] - 1)) + [0.0, 0.0, 0.0]
                for c in range(ug.GetNumberOfCells()):
                    got = s.GetTuple(c)
                    # single precision of stresses ~20 MPa here: 1e-5 relative, 1e-4 MPa absolute
                    expect(all(close(g, w, 1e-5, 1e-4) for g, w in zip(got, want)),
                           where + ": cell %d stress %s != %s" % (c, got, want))
    for f in failures[:30]:
        print("FAIL:", f)
    print("check_run_vtk: %d of %d checks failed" % (len(failures), checks[0]) if failures
          else "check_run_vtk: %d checks passed" % checks[0])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
