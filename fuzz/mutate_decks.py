#!/usr/bin/env python3
"""Line-level mutation campaign over small decks: `valsalva check` then `valsalva run --tend T` on each
mutant, flagging any exit other than 0/2/3 (crash, abort, sanitizer report) and any timeout (hang).

  fuzz/mutate_decks.py build/app/valsalva DECK.k [DECK.k ...] [--count 300] [--seed 1] [--tend 1e-5]
                       [--timeout 20] [--keep DIR]

Flagged mutants are copied to --keep (default fuzz/findings/) with the command and exit status in
the file name; replay them as regressions (tests/solver/regress/).
"""
import argparse
import os
import random
import shutil
import subprocess
import sys
import tempfile

HUGE = ["1e30", "99999999999999999999999", "-1e308", "nan", "inf", "-inf", "1e400", "2147483648", "-2147483649",
        "9223372036854775808", "0", "-1", "1e-300"]


def mutate(lines, rng):
    """One random line-level mutation of the deck (a list of lines, changed in place)."""
    n = len(lines)
    if n == 0:
        return "empty"
    i = rng.randrange(n)
    op = rng.randrange(8)
    if op == 0:
        del lines[i]
        return f"delete {i + 1}"
    if op == 1:
        lines.insert(i, lines[i])
        return f"duplicate {i + 1}"
    if op == 2:
        j = rng.randrange(n)
        lines[i], lines[j] = lines[j], lines[i]
        return f"swap {i + 1} {j + 1}"
    if op == 3:  # damage a keyword line
        kws = [k for k, l in enumerate(lines) if l.startswith("*")]
        k = rng.choice(kws) if kws else i
        lines[k] = rng.choice(["*", "*X" + lines[k][1:], lines[k][: rng.randrange(1, max(2, len(lines[k])))], ""])
        return f"keyword {k + 1}"
    if op in (4, 5):  # a huge / non-finite / negative number in one fixed-width field
        l = lines[i]
        if l.startswith("*") or l.startswith("$"):
            return "noop"
        w = rng.choice([8, 10, 16])
        fields = max(1, (len(l) + w - 1) // w)
        f = rng.randrange(fields)
        v = rng.choice(HUGE).rjust(w)[-w:] if rng.random() < 0.7 else rng.choice(HUGE)
        lines[i] = (l.ljust((f + 1) * w)[: f * w] + v + l[(f + 1) * w:]).rstrip()
        return f"field {i + 1}:{f + 1} = {v.strip()}"
    if op == 6:  # blank a field
        l = lines[i]
        if l.startswith("*"):
            return "noop"
        f = rng.randrange(max(1, len(l) // 8 + 1))
        lines[i] = (l.ljust((f + 1) * 8)[: f * 8] + " " * 8 + l[(f + 1) * 8:]).rstrip()
        return f"blank {i + 1}:{f + 1}"
    lines[i] = lines[i][: rng.randrange(len(lines[i]) + 1)]  # truncate
    return f"truncate {i + 1}"


def run(cmd, timeout):
    try:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, timeout=timeout)
        return p.returncode, p.stderr.decode(errors="replace")[-400:]
    except subprocess.TimeoutExpired:
        return "timeout", ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("valsalva")
    ap.add_argument("decks", nargs="+")
    ap.add_argument("--count", type=int, default=300)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--tend", default="1e-5")
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--keep", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "findings"))
    a = ap.parse_args()
    rng = random.Random(a.seed)
    bases = [open(d).read().splitlines() for d in a.decks]
    work = tempfile.mkdtemp(prefix="mutate_decks_")
    bad = 0
    for k in range(a.count):
        lines = list(rng.choice(bases))
        what = [mutate(lines, rng) for _ in range(rng.choice([1, 1, 2, 3]))]
        deck = os.path.join(work, "m.k")
        with open(deck, "w") as f:
            f.write("\n".join(lines) + "\n")
        for cmd in (["check", deck], ["run", deck, "--tend", a.tend, "--quiet", "--ncpu", "1", "--out",
                                       os.path.join(work, "out")]):
            rc, err = run([a.valsalva] + cmd, a.timeout)
            if rc in (0, 2, 3):
                continue
            bad += 1
            os.makedirs(a.keep, exist_ok=True)
            name = os.path.join(a.keep, f"s{a.seed}_{k}_{cmd[0]}_{rc}.k")
            shutil.copy(deck, name)
            print(f"{name}: {cmd[0]} -> {rc} ({'; '.join(what)})\n{err}", flush=True)
            break
    shutil.rmtree(work, ignore_errors=True)
    print(f"{a.count} mutants, {bad} flagged")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
