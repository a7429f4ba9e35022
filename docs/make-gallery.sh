#!/bin/sh
# Renders the style gallery of docs/styles.md: one SVG + PNG per preset on the triceratops,
# from a scene file per preset (the snippet shown in docs/styles.md).
#   docs/make-gallery.sh [path/to/inkline]     (default build/release/inkline)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
inkline=${1:-$root/build/release/inkline}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for preset in ink brush sketchy technical dashed sine; do
  cat > "$tmp/$preset.xml" <<XML
<inkline version="1">
  <mesh file="$root/samples/meshes/triceratops.off" fit="true"/>
  <camera eye="1.6,0.8,1.6" target="0,0,0" up="0,1,0" fov="35"/>
  <style name="$preset" preset="$preset"/>
  <lines style="$preset"/>
  <output size="512x512"/>
</inkline>
XML
  "$inkline" render "$tmp/$preset.xml" -o "$tmp/style-$preset.svg" -o "$root/docs/images/style-$preset.png" -q
done
echo "wrote $root/docs/images/style-{ink,brush,sketchy,technical,dashed,sine}.png"
