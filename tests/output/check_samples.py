#!/usr/bin/python3
"""Our reader (d3plot_fixture dump) against shared/tools/d3plot_raw.py on the six real LS-DYNA families:
counts, state size, states per member, every time, first/last globals, max |u| at the last state,
deletion counts, user ids, part ids and titles, header title. VTK is not needed (two of the samples are
the ones VTK 9.1 cannot read).

usage: check_samples.py FIXTURE SHARED_DIR WORK_DIR
"""

import json
import os
import sys

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from output_check_common import Checker, args, close, json_of, run  # noqa: E402
from test_data import Files  # noqa: E402

PY = "/usr/bin/python3"
SAMPLES = ["ansys_solid_tets", "ansys_solid_beam_extra64", "lasso_simple_d3plot_shells", "lasso_beamip_beam",
           "lasso_node_temperature_shells", "lasso_solid_int_extra64"]


def main():
    fixture, shared, tools, work = args()
    C = Checker()
    files = Files(shared)
    for name in SAMPLES:
        root = files("reference/d3plot/%s/d3plot" % name)
        if root is None:
            continue
        ours = json.loads(run([fixture, "dump", root]).stdout)
        raw = json_of(run([PY, os.path.join(tools, "d3plot_raw.py"), root, "--json"]).stdout)
        g = raw["geometry"]
        for what in ("nodes",):
            C.expect(ours[what] == g[what], "%s: %s ours %s raw %s" % (name, what, ours[what], g[what]))
        for what in ("solids", "tshells", "beams", "shells"):
            C.expect(ours[what] == g.get(what, {}).get("count", 0), "%s: %s ours %d" % (name, what, ours[what]))
        C.expect(ours["n_states"] == raw["n_states"], "%s: states ours %d raw %d" % (name, ours["n_states"], raw["n_states"]))
        C.expect(ours["state_size_words"] == raw["state_size_words"], "%s: state words" % name)
        raw_files = [f["states"] for f in raw["states_per_file"]]
        ours_files = ours["states_per_file"] if ours["states_per_file"][0] else ours["states_per_file"][1:]
        C.expect(ours_files == raw_files, "%s: states per file ours %s raw %s" % (name, ours_files, raw_files))
        C.expect(len(ours["times"]) == len(raw["times"])
                 and all(close(a, b, 1e-7, 1e-12) for a, b in zip(ours["times"], raw["times"])), "%s: times" % name)
        for which in ("globals_first", "globals_last"):
            for k, v in raw.get(which, {}).items():
                C.expect(close(ours[which][k], v, 1e-7, 1e-30), "%s: %s %s ours %r raw %r" % (name, which, k, ours[which][k], v))
        for k in ("max_abs_displacement_last", "max_abs_displacement_last_element_nodes"):
            if k in raw:
                C.expect(close(ours[k], raw[k], 1e-6, 1e-9), "%s: %s ours %r raw %r" % (name, k, ours[k], raw[k]))
        if "deleted_elements_last" in raw:
            C.expect(ours["deleted_elements_last"] == raw["deleted_elements_last"],
                     "%s: deleted ours %s raw %s" % (name, ours["deleted_elements_last"], raw["deleted_elements_last"]))
        ids = raw.get("user_ids", {}).get("arrays", {}).get("node_ids")
        if ids:
            C.expect(ours["node_ids"][0] == ids["first"][0] and ours["node_ids"][2] == ids["max"],
                     "%s: node ids ours %s raw %s" % (name, ours["node_ids"], ids))
        recs = raw["titles"]["records"]
        parts = [r for r in recs if r["type"] == 90001]
        if parts:
            C.expect([list(e) for e in parts[0]["entries"]] == ours["parts"][:20],
                     "%s: parts ours %s raw %s" % (name, ours["parts"], parts[0]["entries"]))
        head = [r for r in recs if r["type"] == 90000]
        if head:
            C.expect(ours["title"] == head[0]["text"], "%s: title ours %r raw %r" % (name, ours["title"], head[0]["text"]))
    C.close("check_samples", files)


if __name__ == "__main__":
    main()
