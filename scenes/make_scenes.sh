#!/usr/bin/env bash
# Regenerates the shipped scenes from the dsem that is built in build/:
#   bash scenes/make_scenes.sh [path/to/dsem]
# The six CCNBD scenes of the paper's notch angles at the defaults (3,164 target
# cells, the default material brisbane-tuff under the rock law) and a small demo
# disc of 60 cells under the paper's law (brisbane-tuff-eq2). Same dsem, same
# bytes: the mesh is seeded and gzip writes no time stamp.
set -euo pipefail
cd "$(dirname "$0")/.."
dsem=${1:-./build/dsem}
for beta in 0 28 30 33 45 70; do
  "$dsem" ccnbd --beta "$beta" -o "scenes/ccnbd_beta${beta}.xml.gz"
done
"$dsem" ccnbd --material brisbane-tuff-eq2 --particles 60 --eps-th 0.001 --strain-rate 10 -o scenes/demo_small_disc.xml
