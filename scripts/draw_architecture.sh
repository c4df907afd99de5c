#!/usr/bin/env bash
# Draws the include graph the build enforces (rooms of runs/ and the modules below them) from the build's
# include rules (build/include_rules.txt, written by cmake) into docs/images/architecture.png: an arrow
# A -> B means A may include B; implied arrows are left out (transitive reduction). Needs graphviz.
#   bash scripts/draw_architecture.sh [build dir] [output png]
set -euo pipefail
cd "$(dirname "$0")/.."
rules=${1:-build}/include_rules.txt
png=${2:-docs/images/architecture.png}
[ -f "$rules" ] || { echo "draw_architecture: $rules not found: configure first (bash scripts/setup.sh)" >&2; exit 2; }
command -v dot >/dev/null && command -v tred >/dev/null ||
  { echo "draw_architecture: needs graphviz (apt-get install graphviz)" >&2; exit 2; }
{
  echo 'digraph rooms {'
  echo '  rankdir=TB; node [shape=box, style="rounded,filled", fontname="Helvetica", fontsize=11];'
  echo '  subgraph cluster_runs { label="runs/ (rooms)"; fontname="Helvetica"; style=dashed;'
  grep '^runs/' "$rules" | cut -d'|' -f1 | sed 's|.*|    "&" [fillcolor="#dbe8f6"];|'
  echo '  }'
  grep -v '^runs/' "$rules" | cut -d'|' -f1 | sed 's|.*|  "&" [fillcolor="#e8f0da"];|'
  while IFS='|' read -r folder allowed _; do
    # a room's rule names every module: draw its arrows to modules only where none of its rooms has them
    for to in ${allowed//,/ }; do echo "  \"$folder\" -> \"$to\";"; done
  done < "$rules"
  echo '}'
} | tred | dot -Tpng -Gdpi=110 -o "$png"
echo "draw_architecture: $png"
