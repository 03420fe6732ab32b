#!/usr/bin/env bash
# dsem against YADE on the bonded disc, in one sitting (the cores of a shared
# machine change speed from minute to minute: only a ratio measured in the same
# minutes counts).
#
#   bench/side_by_side.sh [BUILD_DIR] [ROUNDS]
#
# dsem's rate is that of its whole run from first touch to 1.5 kN (the disc
# loading), YADE's that of 5,000 steps of its slab being squeezed: the same
# kind of work (bonded particles, every bond and contact evaluated each
# step), not the same specimen. The order within a round is fixed (dsem 1
# thread, dsem 2 threads, YADE); compare binaries over several rounds.
#
# Each round runs, one after the other and alone:
#   - dsem: the default CCNBD disc (3,185 prisms) loaded explicitly to 1.5 kN,
#     on 1 thread and on 2 threads (`dsem ccnbd --material brisbane-tuff-eq2 --until-load 1.5kN`,
#     the paper's law, that docs/performance.md's figures are of);
#   - YADE, where `yade` is installed (apt-get install yade): the bonded-sphere
#     disc of ../shared/peers/yade-bonded-disc.py, 3,060 spheres, 5,000 steps,
#     on 1 thread, as its README says.
# It prints each rate in particle-steps/s, then per round the ratios dsem (2
# threads) / YADE and dsem 2 threads / 1 thread. Exit 1 when a run fails.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
rounds=${2:-2}
dsem=$build/dsem
[ -x "$dsem" ] || { echo "side_by_side: no dsem binary at $dsem (build first, or pass the build directory)" >&2; exit 1; }
# YADE's script lives beside the repository (../shared/peers/ of the project).
peer=${YADE_PEER:-$here/../shared/peers/yade-bonded-disc.py}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

rate_of_summary() {  # particle_steps_per_s from a run's summary.json
  sed -n 's/.*"particle_steps_per_s": *\([0-9.eE+-]*\).*/\1/p' "$1/summary.json"
}
fail() { echo "side_by_side: $1" >&2; [ -f "$2" ] && tail -5 "$2" >&2; exit 1; }
dsem_rate() {  # threads
  "$dsem" ccnbd --material brisbane-tuff-eq2 --until-load 1.5kN --no-vtk --no-pictures --quiet --threads "$1" --out "$work/dsem$1" > "$work/dsem$1.log" 2>&1 ||
    fail "dsem on $1 thread(s) failed:" "$work/dsem$1.log"
  local r
  r=$(rate_of_summary "$work/dsem$1")
  [ -n "$r" ] || fail "no particle_steps_per_s in dsem's summary.json ($1 thread(s))" "$work/dsem$1.log"
  awk -v r="$r" 'BEGIN { printf "%.3g", r }'
}
yade_rate() {
  (cd "$work" && yade -n -x -j1 "$peer" 0.000635 5000 0.0020 > yade.log 2>&1) || fail "yade failed:" "$work/yade.log"
  local r
  r=$(sed -n 's/.*particle-steps\/s=\([0-9.eE+-]*\).*/\1/p' "$work/yade.log")
  [ -n "$r" ] || fail "no particle-steps/s line in yade's output" "$work/yade.log"
  echo "$r"
}
have_yade=0
if command -v yade > /dev/null && [ -f "$peer" ]; then have_yade=1; fi
if [ $have_yade = 0 ]; then
  if command -v yade > /dev/null; then
    echo "side_by_side: no YADE disc script at $peer (set YADE_PEER): dsem alone"
  else
    echo "side_by_side: yade is not installed (apt-get install yade): dsem alone"
  fi
fi
echo "side_by_side: $(date -u +%FT%TZ), $(nproc) cores; dsem $dsem"
for r in $(seq 1 "$rounds"); do
  d1=$(dsem_rate 1)
  d2=$(dsem_rate 2)
  line="round $r: dsem 1 thread $d1, 2 threads $d2 particle-steps/s"
  ratio_threads=$(awk -v a="$d2" -v b="$d1" 'BEGIN { printf "%.2f", a / b }')
  if [ $have_yade = 1 ]; then
    y=$(yade_rate)
    ratio=$(awk -v a="$d2" -v b="$y" 'BEGIN { printf "%.2f", a / b }')
    echo "$line; YADE 1 thread $y; dsem (2 threads) / YADE = $ratio; dsem 2 / 1 threads = $ratio_threads"
  else
    echo "$line; dsem 2 / 1 threads = $ratio_threads"
  fi
done
