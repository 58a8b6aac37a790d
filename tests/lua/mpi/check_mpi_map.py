#!/usr/bin/env python3
"""valsalva.map over MPI ranks (app/cluster.cpp) gives what one process gives, and shares its cache.

usage: check_mpi_map.py VALSALVA MPIEXEC DECK WORK

Runs map_study.lua in one process, then under `MPIEXEC -n 2 --oversubscribe`, and compares the
numbers (map cases, a run outside the map, a C1 search's evaluated points and answer) bit for bit
(%a); then again under MPI with the one-process run's cache, where every run must
come from that cache. Also checks that the cases ran on both ranks (case i on rank (i-1) mod 2), that
the script's print and io.open file come from rank 0 only.
"""
import json
import os
import shutil
import subprocess
import sys

exe, mpiexec, deck, work = sys.argv[1:5]
study = os.path.join(os.path.dirname(os.path.abspath(__file__)), "map_study.lua")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1",
           # Containers with the default seccomp profile refuse the single-copy path of same-host messages.
           OMPI_MCA_btl_vader_single_copy_mechanism="none")
failures = []


def run(name, cache, mpi):
    out = os.path.join(work, name)
    cmd = [exe, "script", study, deck, out, os.path.join(work, cache)]
    if mpi:
        cmd = [mpiexec, "-n", "2", "--oversubscribe"] + cmd
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stdout}\n{p.stderr}")
    if p.stdout.count("done") != 1:
        failures.append(f"{name}: the script's print should appear once (rank 0), stdout:\n{p.stdout}")
    with open(os.path.join(out, "log.txt")) as f:
        if f.read() != "cases 4\n":
            failures.append(f"{name}: log.txt written by more than rank 0")
    with open(os.path.join(out, "results.json")) as f:
        res = json.load(f)
    with open(os.path.join(out, "ranks.json")) as f:
        ranks = json.load(f)
    return res, ranks


single, _ = run("single", "cache_single", mpi=False)
spread, ranks = run("mpi", "cache_mpi", mpi=True)
if ranks != {"ranks": [0, 1, 0, 1], "world": 2}:
    failures.append(f"cases not spread over the 2 ranks: {ranks}")
if single["search"]["runs"] < 4:  # the start, two batches of two steps, the interpolated C1 at least
    failures.append(f"the C1 search should take several runs: {single['search']}")
for key in ("values", "base", "search"):
    if single[key] != spread[key]:
        failures.append(f"{key}: one process {single[key]} != 2 ranks {spread[key]}")
if any(single["cached"]) or any(spread["cached"]) or single["base_cached"] or spread["base_cached"]:
    failures.append("fresh caches should hold nothing: " + json.dumps([single, spread]))
shared, _ = run("mpi_shared_cache", "cache_single", mpi=True)
if any(shared[k] != single[k] for k in ("values", "base", "search")):
    failures.append("2 ranks on the one-process cache give other numbers")
if not all(shared["cached"]) or not shared["base_cached"]:
    failures.append(f"2 ranks did not reuse the one-process cache: {shared['cached']} {shared['base_cached']}")
if failures:
    sys.exit("\n".join(failures))
print(f"mpi map: 2 ranks = 1 process bit for bit (4 cases, 1 run, a C1 search of {single['search']['runs']} runs), cache shared")
