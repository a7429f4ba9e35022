#!/usr/bin/env bash
# Brings the real test meshes into samples/meshes/ (git-ignored; never commit them).
# They come from Debian's libcgal-demo, which ships CGAL's data folder as a tarball.
# Idempotent: meshes already present are left alone, so a second run returns at once.
# Works from any current directory.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
dest="$here/meshes"
archive="/usr/share/doc/libcgal-dev/data.tar.gz"
meshes=(triceratops fandisk cow elephant armadillo bunny00 mushroom mech-holes-shark
        ChineseDragon-10kv)

# Which meshes are still missing.
missing=()
for name in "${meshes[@]}"; do
  [[ -s "$dest/$name.off" ]] || missing+=("data/meshes/$name.off")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

if [[ ! -r "$archive" ]]; then
  echo "inkline: install libcgal-demo (apt-get install libcgal-demo)" >&2
  exit 1
fi

# Unpack into a temporary folder first, then move into place, so that an interrupted run
# never leaves a half-written mesh behind.
mkdir -p "$dest"
tmp="$(mktemp -d "$dest/.fetch.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
tar -xzf "$archive" -C "$tmp" "${missing[@]}"
for member in "${missing[@]}"; do
  mv "$tmp/$member" "$dest/$(basename "$member")"
done
echo "inkline: ${#missing[@]} mesh(es) unpacked into $dest"
