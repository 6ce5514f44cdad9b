#!/usr/bin/env bash
# Puts a report's generated tables into a results page: replaces everything between the page's
# "<!-- tables: begin -->" and "<!-- tables: end -->" lines with REPORT/tables.md, so that the page's
# figures are the report's, never typed by hand.
#
#   scripts/results_page.sh REPORT_DIR PAGE.md
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
report=$1 page=$2
[ -f "$report/tables.md" ] || { echo "results_page: $report/tables.md: no such file" >&2; exit 1; }
grep -q '^<!-- tables: begin -->$' "$page" && grep -q '^<!-- tables: end -->$' "$page" ||
  { echo "results_page: $page: no '<!-- tables: begin -->' and '<!-- tables: end -->' lines" >&2; exit 1; }
tmp=$(mktemp "$page.XXXXXX")
awk -v tables="$report/tables.md" '
  /^<!-- tables: begin -->$/ { print; while ((getline line < tables) > 0) if (line !~ /^# /) print line; skip = 1; next }
  /^<!-- tables: end -->$/ { skip = 0 }
  !skip { print }' "$page" > "$tmp"
mv "$tmp" "$page"
