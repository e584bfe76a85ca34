#!/usr/bin/env bash
# The trusted base of pbound-check: every file of this repository compiled into it (its sources,
# as CMakeLists.txt lists them, and every project header they include, found by the compiler),
# with its line count. Prints one row per folder and the total; the dependencies outside the
# repository are GMP, nlohmann-json and the C++ standard library.
#   scripts/trusted-base.sh            # table
#   scripts/trusted-base.sh --files    # the files, one per line
set -euo pipefail
cd "$(dirname "$0")/.."
sources=(src/check/*.cpp src/proof/format/*.cpp src/cli/check_main.cpp src/cli/run_budget.cpp)
for f in rational poly linear_algebra mpoly feedback_text; do sources+=("src/exact/$f.cpp"); done
files=$(g++ -std=c++17 -MM -Isrc -DPBOUND_VERSION='""' "${sources[@]}" | tr -d '\\' | tr ' ' '\n' | grep '^src/' | sort -u)
if [ "${1:-}" = "--files" ]; then echo "$files"; exit 0; fi
echo "| folder | files | lines | code lines (no blank, no comment-only) |"
echo "|---|---|---|---|"
total=0 code_total=0 n_total=0
for d in $(echo "$files" | xargs -n1 dirname | sort -u); do
  fs=$(echo "$files" | grep "^$d/[^/]*$")
  n=$(echo "$fs" | wc -l)
  lines=$(cat $fs | wc -l)
  code=$(cat $fs | grep -v '^\s*$' | grep -v '^\s*//' | wc -l)
  echo "| $d | $n | $lines | $code |"
  total=$((total + lines)); code_total=$((code_total + code)); n_total=$((n_total + n))
done
echo "| total | $n_total | $total | $code_total |"
