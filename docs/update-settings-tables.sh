#!/usr/bin/env bash
# Rewrites the attribute tables of docs/scene-format.md and docs/styles.md (each between
# "<!-- settings:ELEMENT -->" and "<!-- /settings -->") from the settings table, as
# `inkline settings --markdown` prints it. Run after changing src/scene/settings.cpp; the
# test docs.settings_tables_match_the_table fails until the docs are rewritten.
#   docs/update-settings-tables.sh [INKLINE]     (default build/release/inkline)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bin="${1:-build/release/inkline}"
tables="$(mktemp)"
trap 'rm -f "$tables"' EXIT
"$bin" settings --markdown > "$tables"
for doc in docs/scene-format.md docs/styles.md; do
  awk -v tables="$tables" '
    BEGIN {
      while ((getline line < tables) > 0) {
        if (line ~ /^<!-- settings:/) cur = line
        if (cur != "") block[cur] = block[cur] line "\n"
        if (line == "<!-- /settings -->") cur = ""
      }
    }
    /^<!-- settings:/ {
      if (!($0 in block)) { print "no table for " $0 > "/dev/stderr"; exit 1 }
      printf "%s", block[$0]; skip = 1; next
    }
    skip && $0 == "<!-- /settings -->" { skip = 0; next }
    !skip { print }
  ' "$doc" > "$doc.tmp"
  mv "$doc.tmp" "$doc"
done
echo "docs: settings tables rewritten from $bin"
