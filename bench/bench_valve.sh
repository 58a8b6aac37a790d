#!/usr/bin/env bash
# Wall time of the valve model and of a C1 search, to compare over time (issue #7/#8 benchmarks).
#
#   bench/bench_valve.sh [--case NAME] [--tend T] [--ncpu N] [--search]
#   bench/bench_valve.sh --all [--tend T] [--ncpu N]
#
# Runs the case's hexahedral (default) and shell decks for T seconds (default 0.02: the time step
# and the cost per cycle are those of the whole beat, which takes 60/70 s) and prints, per model,
# elements, step, cycles, wall, ns per element-cycle and the projected wall time of one beat
# (ns per element-cycle x elements x beat / step: start-up excluded).
# --all runs every committed deck (decks/valve/*.k, as committed: their own DT2MS) for T seconds
# instead and prints the same figures per deck, with where mass scaling put its mass (issue #16's
# benchmark: one beat < 5 min on 2 cores for every deck, so give --ncpu 2 on an idle machine).
# The projection takes the step of the first T seconds: the scaled decks hold TSSFAC x DT2MS from
# the first cycles on (mass is only added), so it is the step of the whole beat; --tend beat runs
# one whole beat (60/70 s), and the wall column is then the measured beat.
# --search also times scripts/c1_search.lua on the default (hexahedral) deck, with the deck's own
# mass scaling: the target is the GOA that the case's own C1 gives (one run to 0.32 s, not timed),
# searched from 0.6 MPa to the default 1 %; it prints the runs, the C1 found and the wall time of
# the search (issue #8's benchmark: < 10 min on 2 cores, so give --ncpu 2).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="$root/build/valsalva"
case_name=invivo_patient1 tend=0.02 ncpu=1 search=0 all=0
while (($#)); do
  case "$1" in
    --case) case_name="$2"; shift 2 ;;
    --tend) tend="$2"; shift 2 ;;
    --ncpu) ncpu="$2"; shift 2 ;;
    --search) search=1; shift ;;
    --all) all=1; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "bench_valve.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x "$bin" ] || { echo "bench_valve.sh: build first (no $bin)" >&2; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
beat=$(awk 'BEGIN { print 60 / 70 }')
[ "$tend" = beat ] && tend=$beat

run_deck() {  # label, deck: runs it and prints its figures
  local label="$1" deck="$2"
  local t0 t1
  t0=$(date +%s.%N)
  "$bin" run "$deck" --out "$work/$label" --tend "$tend" --ncpu "$ncpu" --quiet
  t1=$(date +%s.%N)
  # "done: t = ..., N cycles, wall W s, ... (X ns per element-cycle) ..." in the run's messages.
  local line
  line=$(grep '^done:' "$work/$label/messages" | tail -1)
  local cycles ns elems dt
  cycles=$(sed -E 's/.* ([0-9]+) cycles.*/\1/' <<<"$line")
  ns=$(sed -E 's/.*\(([0-9.e+-]+) ns per element-cycle\).*/\1/' <<<"$line")
  elems=$(grep -E '^model:' "$work/$label/messages" | sed -E 's/.* ([0-9]+) solids, ([0-9]+) shells.*/\1 \2/' |
          awk '{ print $1 + $2 }')
  awk -v l="$label" -v e="$elems" -v c="$cycles" -v ns="$ns" -v t0="$t0" -v t1="$t1" -v tend="$tend" \
      -v beat="$beat" -v ncpu="$ncpu" 'BEGIN {
    w = t1 - t0; dt = tend / c
    printf "%-19s %6d elements  dt %.3g s  %7d cycles  wall %7.1f s  %6.0f ns/element-cycle  one beat ~ %6.0f s (%d thread%s)\n",
           l, e, dt, c, w, ns, ns * 1e-9 * e * beat / dt, ncpu, (ncpu > 1 ? "s" : "") }'
}

run_model() {  # label, extra deck options
  local label="$1"; shift
  "$bin" valve deck --case "$case_name" "$@" -o "$work/$label.k" --waveforms "$root/decks/valve/waveforms" >/dev/null
  run_deck "$label" "$work/$label.k"
}

if ((all)); then
  echo "committed decks, $tend s simulated each, $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ)"
  for deck in "$root"/decks/valve/*.k; do
    label=$(basename "$deck" .k)
    run_deck "$label" "$deck"
    # "added mass by part: ..." (mass scaling), one line per deck.
    grep '^added mass by part:' "$work/$label/messages" | sed 's/^/    /' || true
  done
  exit 0
fi

echo "case $case_name, $tend s simulated per model, $(nproc) cores, $(date -u +%Y-%m-%dT%H:%MZ)"
run_model hex
run_model shells --shells

if ((search)); then
  "$bin" valve deck --case "$case_name" -o "$work/s.k" --waveforms "$root/decks/valve/waveforms" >/dev/null
  "$bin" run "$work/s.k" --out "$work/target" --tend 0.32 --ncpu "$ncpu" --quiet
  goa=$(sed -E 's/.*"goa_max_cm2": *([0-9.e+-]+).*/\1/;t;d' "$work/target/valve_metrics.json" | head -1)
  c1=$(grep -E '^R C1 ' "$work/s.k" | awk '{ print $3 }')
  t0=$(date +%s.%N)
  "$bin" script "$root/scripts/c1_search.lua" --deck "$work/s.k" --goa "$goa" --c1-start 0.6 \
    --tend 0.32 --ncpu "$ncpu" --quiet --out "$work/search" | head -1
  t1=$(date +%s.%N)
  awk -v t0="$t0" -v t1="$t1" -v c1="$c1" -v goa="$goa" -v ncpu="$ncpu" 'BEGIN {
    printf "C1 search (hexahedra, to 0.32 s, from 0.6 MPa, tol 1 %%, %d thread%s) for the GOA %.4g cm2 of C1 = %s: wall %.0f s\n",
           ncpu, (ncpu > 1 ? "s" : ""), goa, c1, t1 - t0 }'
fi
