#!/usr/bin/env bash
# No function in core/, ui/, app/ or python/ longer than 120 lines (docs/CONTRIBUTING.md), counted
# from Universal Ctags' start and end lines. Prints the offenders and fails; run by ctest
# (function_length) in CI.
# usage: tools/check_function_length.sh [MAX_LINES]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
max=${1:-120}
cd "$root"
command -v ctags >/dev/null || { echo "check_function_length: ctags (universal-ctags) is not installed" >&2; exit 1; }
ctags --version | grep -q "Universal Ctags" || { echo "check_function_length: ctags is not Universal Ctags" >&2; exit 1; }
mapfile -t files < <(find core ui app python -name '*.cpp' | sort)
long=$(ctags --fields=+ne --c++-kinds=f -o - "${files[@]}" | awk -F'\t' -v max="$max" '
  { start = ""; end = ""
    for (i = 4; i <= NF; i++) { if ($i ~ /^line:/) start = substr($i, 6); if ($i ~ /^end:/) end = substr($i, 5) }
    if (start != "" && end != "" && end - start + 1 > max) printf "%s:%s: %s is %d lines\n", $2, start, $1, end - start + 1 }')
functions=$(ctags --fields=+ne --c++-kinds=f -o - "${files[@]}" | wc -l)
if [[ -n $long ]]; then
  echo "$long"
  echo "check_function_length: $(wc -l <<<"$long") of $functions functions are longer than $max lines" >&2
  exit 1
fi
echo "check_function_length: all $functions functions in core/, ui/, app/ and python/ are at most $max lines"
