#!/bin/sh
# Renders the linking pictures of docs/pipeline.md ("Overlap correction and linking"): the
# triceratops at the foundation camera, zoomed, each path in its own colour.
#   docs/make-link-pictures.sh [path/to/inkline]     (default build/release/inkline)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
inkline=${1:-$root/build/release/inkline}
mesh=$root/samples/meshes/triceratops.off
view="--fit --eye 2.5,-2.5,1.8 --fov 11 --size 1000x640 --color-paths -q"
"$inkline" render "$mesh" $view --linking naive -o "$root/docs/images/link-triceratops-naive.png"
"$inkline" render "$mesh" $view --absorb 0 -o "$root/docs/images/link-triceratops-paper.png"
"$inkline" render "$mesh" $view -o "$root/docs/images/link-triceratops-hybrid.png"
"$inkline" render "$mesh" $view --smooth 0.5 -o "$root/docs/images/link-triceratops-smooth.png"
echo "wrote $root/docs/images/link-triceratops-{naive,paper,hybrid,smooth}.png"
