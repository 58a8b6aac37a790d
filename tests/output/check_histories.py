#!/usr/bin/python3
"""The ASCII histories read the way common third-party parsers read LS-DYNA files: glstat by regex
("dt of cycle N is controlled by TYPE ID of part P", "label.... value") and by fixed columns (label in
columns 1-32, value in 35-46), matsum by "key=value" regexes, nodout / elout by whitespace-split rows.
Every value must equal its CSV twin to the 5-6 significant digits the text carries.

usage: check_histories.py FIXTURE SHARED_DIR WORK_DIR
"""

import csv
import os
import re
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from output_check_common import Checker, args, close, run  # noqa: E402

RE_DT = re.compile(r"dt of cycle\s+(\d+)\s+is controlled by\s+(\w+)\s+(\d+)\s+of part\s+(\d+)")
RE_FIELD = re.compile(r"^\s*([\w\s/().]+?)\.{2,}\s+([\d.E+\-]+|\d+)\s*$")


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def glstat(C, d):
    text = open(os.path.join(d, "glstat")).read().splitlines()
    blocks, columns = [], []
    for line in text:
        m = RE_DT.search(line)
        if m:
            blocks.append({"cycle": int(m.group(1)), "type": m.group(2), "element": int(m.group(3)),
                           "part": int(m.group(4))})
            columns.append({})
            continue
        m = RE_FIELD.match(line)
        if m and blocks:
            blocks[-1][m.group(1).strip()] = float(m.group(2))
        if blocks and len(line) >= 46:
            columns[-1][line[0:32]] = float(line[34:46])
    table = rows(os.path.join(d, "glstat.csv"))
    C.expect(len(blocks) == len(table) == 4, "glstat: %d blocks, %d csv rows" % (len(blocks), len(table)))
    names = {"time": "time", "dt": "time step", "kinetic_energy": "kinetic energy", "internal_energy": "internal energy",
             "hourglass_energy": "hourglass energy", "damping_energy": "system damping energy",
             "external_work": "external work", "total_energy": "total energy",
             "energy_ratio": "total energy / initial energy", "added_mass": "added mass"}
    for k, (b, c, row) in enumerate(zip(blocks, columns, table)):
        C.expect((b["cycle"], b["type"], b["element"], b["part"]) == (100 * k, "solid", 1000 + k, 10), "glstat dt line %s" % b)
        for col, label in names.items():
            v = float(row[col])
            C.expect(close(b.get(label, float("nan")), v, 1e-5, 1e-30), "glstat %d regex %s: %r vs csv %r" % (k, label, b.get(label), v))
            fixed = c.get((" " + label + " ").ljust(32, ".") if label == "hourglass energy" else (" " + label).ljust(32, "."))
            C.expect(fixed is not None and close(fixed, v, 1e-5, 1e-30), "glstat %d columns %s: %r vs %r" % (k, label, fixed, v))
        C.expect(close(b["global x velocity"], 0.1 * k, 1e-5), "glstat vx")


def matsum(C, d):
    text = open(os.path.join(d, "matsum")).read()
    got = []
    for block in re.split(r"\n\s*time =", text)[1:]:
        t = float(block.split()[0])
        for m in re.finditer(r"mat\.#=\s*(\d+)\s+inten=\s*(\S+)\s+kinen=\s*(\S+)\s+x-mom=\s*(\S+)\s+y-mom=\s*(\S+)\s+"
                             r"z-mom=\s*(\S+)\s+x-rbv=\s*(\S+)\s+y-rbv=\s*(\S+)\s+z-rbv=\s*(\S+)\s+hgeng=\s*(\S+)\s+\+mass=\s*(\S+)", block):
            got.append([t, int(m.group(1))] + [float(m.group(i)) for i in range(2, 12)])
    table = rows(os.path.join(d, "matsum.csv"))
    C.expect(len(got) == len(table) == 8, "matsum: %d parsed, %d csv rows" % (len(got), len(table)))
    cols = ["time", "part", "internal_energy", "kinetic_energy", "x_momentum", "y_momentum", "z_momentum", "x_rbvelocity",
            "y_rbvelocity", "z_rbvelocity", "hourglass_energy", "mass"]
    for g, row in zip(got, table):
        for v, col in zip(g, cols):
            C.expect(close(v, float(row[col]), 1e-4, 1e-30), "matsum %s %r vs csv %r" % (col, v, row[col]))
    C.expect("{BEGIN LEGEND" in text and "       20     root" in text, "matsum legend")


def nodout(C, d):
    lines = open(os.path.join(d, "nodout")).read().splitlines()
    got = []
    t = None
    for i, line in enumerate(lines):
        m = re.search(r"\( at time\s*(\S+) \)", line)
        if m:
            t = float(m.group(1))
        if line.startswith(" nodal point"):
            f = lines[i + 1].split()
            got.append([t] + [float(x) for x in f])
    table = rows(os.path.join(d, "nodout.csv"))
    C.expect(len(got) == len(table) == 4, "nodout: %d parsed, %d csv rows" % (len(got), len(table)))
    for g, row in zip(got, table):
        C.expect(len(g) == 14, "nodout row has %d fields" % len(g))
        for v, col in zip(g, ["time", "node", "ux", "uy", "uz", "vx", "vy", "vz", "ax", "ay", "az"]):
            C.expect(close(v, float(row[col]), 1e-4, 1e-30), "nodout %s %r vs csv %r" % (col, v, row[col]))


def elout(C, d):
    lines = open(os.path.join(d, "elout")).read().splitlines()
    got = []
    t, element, kind = None, None, None
    for line in lines:
        m = re.search(r"\( at time\s*(\S+) \)", line)
        if m:
            t = float(m.group(1))
        if line.startswith(" element  materl"):
            kind = "shell" if "(global)" in line else "solid"
        m = re.match(r"^\s*(\d+)-\s*(\d+)$", line)
        if m:
            element = (int(m.group(1)), int(m.group(2)))
            continue
        m = re.match(r"^\s*(\d+)(?:-\s*\d+)?\s+(elastic|plastic)\s+(.*)$", line)
        if m and element:
            v = [float(x) for x in m.group(3).split()]
            eps = v[6] if kind == "shell" else 0.0
            got.append([t, element[0], kind, element[1], int(m.group(1))] + v[:6] + [eps])
    table = rows(os.path.join(d, "elout.csv"))
    C.expect(len(got) == len(table) == 12, "elout: %d parsed, %d csv rows" % (len(got), len(table)))
    cols = ["time", "element", "type", "part", "ipt", "sig_xx", "sig_yy", "sig_zz", "sig_xy", "sig_yz", "sig_zx", "plastic_strain"]
    for g, row in zip(got, table):
        for v, col in zip(g, cols):
            ok = v == row[col] if col == "type" else close(float(v), float(row[col]), 1e-4, 1e-30)
            C.expect(ok, "elout %s %r vs csv %r" % (col, v, row[col]))


def main():
    fixture, shared, tools, work = args(need_tools=False)
    run([fixture, "histories", work])
    C = Checker()
    for f in ("glstat", "matsum", "nodout", "elout"):
        head = open(os.path.join(work, f)).read().splitlines()[:2]
        C.expect(head[0] == " fixture histories" and "ls-dyna (version valsalva)     date 01/02/2025" in head[1], "%s banner %s" % (f, head))
    glstat(C, work)
    matsum(C, work)
    nodout(C, work)
    elout(C, work)
    C.close("check_histories")


if __name__ == "__main__":
    main()
