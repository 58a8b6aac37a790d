#!/usr/bin/python3
"""Our d3plot families read by VTK 9.1's vtkLSDynaReader and by shared/tools/d3plot_raw.py --strict:
counts, times, displacements, stresses, plastic strain and deletion equal what the fixture meant to
write (expected.json holds the writer's input arrays, not what our reader sees). Also the .vtu export
read by vtkXMLUnstructuredGridReader (points, cell types and orientation, stresses).

usage: check_vtk.py FIXTURE SHARED_DIR WORK_DIR
"""

import json
import math
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from output_check_common import Checker, args, close, json_of, open_lsdyna, require_vtk, run  # noqa: E402

PY = "/usr/bin/python3"


def key(p):
    return tuple(round(x, 4) for x in p)


def check_family(C, tools, root, exp, label, pentahedron):
    # --- the independent linter: no compatibility warnings (--strict exits 0), except that a family with
    # an LS-DYNA pentahedron is told VTK 9.1 shows it as a degenerate hexahedron (exit 3) ---
    p = run([PY, os.path.join(tools, "d3plot_raw.py"), root, "--strict", "--json"], ok=(3,) if pentahedron else (0,))
    raw = json_of(p.stdout)
    allowed = [w for w in raw["compat"] if pentahedron and w.startswith("1 LS-DYNA pentahedra")]
    C.expect(raw["compat"] == allowed, "%s: d3plot_raw compatibility warnings %s" % (label, raw["compat"]))
    C.expect(raw["warnings"] == [], "%s: d3plot_raw warnings %s" % (label, raw["warnings"]))
    g = raw["geometry"]
    C.expect(g["nodes"] == exp["nodes"], "%s: raw nodes %d" % (label, g["nodes"]))
    C.expect(g["solids"]["count"] == exp["solids"] and g["shells"]["count"] == exp["shells"]
             and g["beams"]["count"] == exp["beams"], "%s: raw element counts" % label)
    C.expect(g["solids"]["types"] == {"hex": 2 - pentahedron, "tet": 1, "penta": int(pentahedron), "pyramid": 0},
             "%s: raw solid shapes %s" % (label, g["solids"]["types"]))
    C.expect(g["shells"]["triangles"] == 1, "%s: raw triangles" % label)
    times = [s["time"] for s in exp["states"]]
    C.expect(raw["n_states"] == len(times), "%s: raw states %d" % (label, raw["n_states"]))
    C.expect(all(close(a, b) for a, b in zip(raw["times"], times)), "%s: raw times %s" % (label, raw["times"]))
    C.expect(raw["deleted_elements_last"] == {"solids": 1, "shells": 0, "beams": 0},
             "%s: raw deleted %s" % (label, raw["deleted_elements_last"]))
    titles = [r for r in raw["titles"]["records"] if r["type"] == 90001][0]["entries"]
    C.expect(sorted(tuple(t) for t in titles) == sorted((int(k), v) for k, v in exp["parts"].items()),
             "%s: raw part titles %s" % (label, titles))

    # --- d3plot_check: VTK opens it, no failures, and agrees with d3plot_raw (counts, times, max |u|) ---
    out = run([PY, os.path.join(tools, "d3plot_check.py"), root, "--json", "--raw"]).stdout
    vj = json.loads(out[:out.rfind("\nCOUNTS")])
    info = vj["info"]
    C.expect(vj["failures"] == [], "%s: d3plot_check failures %s" % (label, vj["failures"]))
    C.expect(vj["raw_comparison"] == [], "%s: VTK vs raw %s" % (label, vj["raw_comparison"]))
    C.expect(info["points"] == exp["nodes"], "%s: VTK points %d" % (label, info["points"]))
    C.expect(info["cells"]["solid"] == 3 and info["cells"]["shell"] == 3 and info["cells"]["beam"] == 1,
             "%s: VTK cells %s" % (label, info["cells"]))
    C.expect(len(info["times"]) == len(times) and all(close(a, b) for a, b in zip(info["times"], times)),
             "%s: VTK times %s" % (label, info["times"]))
    C.expect(sorted(info["parts"]) == sorted(exp["parts"].values()), "%s: VTK parts %s" % (label, info["parts"]))

    # --- arrays, state by state, straight from vtkLSDynaReader ---
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    r = open_lsdyna(root)  # points = geometry section: identify nodes by their reference position
    r.SetRemoveDeletedCells(1)
    r.SetDeletedCellsAsGhostArray(1)
    node_of = {key(x): nid for nid, x in exp["reference"].items()}
    title_to_id = {v: k for k, v in exp["parts"].items()}
    for step, st in enumerate(exp["states"]):
        r.SetTimeStep(step)
        r.Update()
        mb = r.GetOutput()
        seen = {"solid": 0, "shell": 0, "beam": 0}
        for b in range(mb.GetNumberOfBlocks()):
            ug = mb.GetBlock(b)
            name = mb.GetMetaData(b).Get(vtkMultiBlockDataSet.NAME())
            part = title_to_id.get(name)
            where = "%s state %d block %r" % (label, step, name)
            C.expect(part is not None, where + ": unknown part name")
            pd, cd = ug.GetPointData(), ug.GetCellData()
            defl = pd.GetArray("Deflection")
            for i in range(ug.GetNumberOfPoints()):
                nid = node_of.get(key(ug.GetPoint(i)))
                C.expect(nid is not None, where + ": point %s is no reference node" % (ug.GetPoint(i),))
                if nid is None:
                    continue
                C.expect(all(close(a, b, 1e-5, 1e-6) for a, b in zip(defl.GetTuple3(i), st["u"][nid])),
                         where + ": Deflection of node %s %s != %s" % (nid, defl.GetTuple3(i), st["u"][nid]))
            ids = cd.GetArray("UserIds")
            ghost = cd.GetArray("vtkGhostType")
            for c in range(ug.GetNumberOfCells()):
                eid = str(int(ids.GetTuple1(c)))
                if part == "30":
                    seen["solid"] += 1
                    s = cd.GetArray("Stress").GetTuple(c)
                    C.expect(all(close(a, b, 1e-6, 1e-4) for a, b in zip(s, st["solid_stress"][eid])),
                             where + ": solid %s Stress %s != %s" % (eid, s, st["solid_stress"][eid]))
                    e = cd.GetArray("EffPlastStrn").GetTuple1(c)
                    C.expect(close(e, st["solid_eps"][eid], 1e-6, 1e-9), where + ": solid %s EffPlastStrn %g" % (eid, e))
                    dead = ghost is not None and ghost.GetValue(c) != 0
                    C.expect(dead == (int(eid) in st["deleted_solids"]), where + ": solid %s deleted=%s" % (eid, dead))
                elif part == "10":
                    seen["shell"] += 1
                    for arr, layer in (("Stress", "mid"), ("StressInnerSurf", "inner"), ("StressOuterSurf", "outer")):
                        s = cd.GetArray(arr).GetTuple(c)
                        want = st["shell_stress_" + layer][eid]
                        C.expect(all(close(a, b, 1e-6, 1e-4) for a, b in zip(s, want)),
                                 where + ": shell %s %s %s != %s" % (eid, arr, s, want))
                else:
                    seen["beam"] += 1
        C.expect(seen == {"solid": 3, "shell": 3, "beam": 1}, "%s state %d: cells per family %s" % (label, step, seen))


def check_vtu(C, fixture, root, exp, work):
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    last = exp["states"][-1]
    types = {"77": 12, "12": 13, "40": 10, "9": 9, "3": 9, "5": 5, "1": 3}
    for enc in ("ascii", "base64"):
        out = os.path.join(work, "last_%s.vtu" % enc)
        run([fixture, "vtu", root, str(len(exp["states"]) - 1), out] + (["base64"] if enc == "base64" else []))
        r = vtkXMLUnstructuredGridReader()
        r.SetFileName(out)
        r.Update()
        ug = r.GetOutput()
        where = "vtu %s" % enc
        C.expect(ug.GetNumberOfPoints() == 16 and ug.GetNumberOfCells() == 7,
                 "%s: %d points %d cells" % (where, ug.GetNumberOfPoints(), ug.GetNumberOfCells()))
        pd, cd = ug.GetPointData(), ug.GetCellData()
        nid = pd.GetArray("node_id")
        for i in range(ug.GetNumberOfPoints()):
            n = str(int(nid.GetTuple1(i)))
            want = [a + b for a, b in zip(exp["reference"][n], last["u"][n])]
            C.expect(all(close(a, b, 1e-6, 1e-6) for a, b in zip(ug.GetPoint(i), want)),
                     "%s: point of node %s %s != %s" % (where, n, ug.GetPoint(i), want))
        eids = cd.GetArray("element_id")
        for c in range(ug.GetNumberOfCells()):
            eid = str(int(eids.GetTuple1(c)))
            C.expect(ug.GetCellType(c) == types[eid], "%s: element %s cell type %d" % (where, eid, ug.GetCellType(c)))
            s = cd.GetArray("stress").GetTuple(c)
            want = last["solid_stress"].get(eid) or last["shell_stress_mid"].get(eid) or [0.0] * 6
            C.expect(all(close(a, b, 1e-6, 1e-4) for a, b in zip(s, want)), "%s: element %s stress %s" % (where, eid, s))
            cell = ug.GetCell(c)
            if cell.GetNumberOfFaces() == 0:
                continue
            # VTK's faces point outward for a correctly ordered cell: check every face normal.
            pts = [ug.GetPoint(cell.GetPointId(k)) for k in range(cell.GetNumberOfPoints())]
            cc = [sum(p[k] for p in pts) / len(pts) for k in range(3)]
            for f in range(cell.GetNumberOfFaces()):
                face = cell.GetFace(f)
                q = [ug.GetPoint(face.GetPointId(k)) for k in range(face.GetNumberOfPoints())]
                u = [q[1][k] - q[0][k] for k in range(3)]
                v = [q[2][k] - q[0][k] for k in range(3)]
                n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
                fc = [sum(p[k] for p in q) / len(q) for k in range(3)]
                C.expect(sum(n[k] * (fc[k] - cc[k]) for k in range(3)) > 0,
                         "%s: element %s face %d points inward" % (where, eid, f))
        vm = cd.GetArray("von_mises").GetTuple1(0)
        s = cd.GetArray("stress").GetTuple(0)
        want = math.sqrt(0.5 * ((s[0] - s[1]) ** 2 + (s[1] - s[2]) ** 2 + (s[2] - s[0]) ** 2)
                         + 3 * (s[3] ** 2 + s[4] ** 2 + s[5] ** 2))
        C.expect(close(vm, want, 1e-6), "%s: von_mises %g != %g" % (where, vm, want))


def main():
    fixture, shared, tools, work = args()
    require_vtk()
    C = Checker()
    for label, member_words, pentahedron in (("single", 0, True), ("split", 2 * 320 + 1, False)):
        d = os.path.join(work, label)
        run([fixture, "write", d, str(member_words)] + ([] if pentahedron else ["hex"]))
        with open(os.path.join(d, "expected.json")) as f:
            exp = json.load(f)
        root = os.path.join(d, "d3plot")
        members = sorted(x for x in os.listdir(d) if x.startswith("d3plot") and x[6:].isdigit())
        C.expect(len(members) == (1 if member_words == 0 else 3), "%s: members %s" % (label, members))
        check_family(C, tools, root, exp, label, pentahedron)
        if label == "single":
            check_vtu(C, fixture, root, exp, work)
    C.close("check_vtk")


if __name__ == "__main__":
    main()
