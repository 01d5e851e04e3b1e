#!/usr/bin/env bash
# The generated world family family-ci: built twice from its seeds, the same bytes; every world
# loads as its scenario declares it (minav validate --check-files, no warning), and the family's
# sweep file lists its eight tasks.
# Usage: family_generate.sh MINAV SOURCE_DIR WORK_DIR
set -euo pipefail
minav=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
fail() { echo "family_generate: FAIL: $*" >&2; exit 1; }
# Both builds into one folder (its path is in the files' comments), the first moved aside.
/usr/bin/python3 tools/worldgen/family.py family-ci --out "$work/a" > "$work/first.log"
mv "$work/a" "$work/first"
/usr/bin/python3 tools/worldgen/family.py family-ci --out "$work/a" > "$work/second.log"
diff -r -q "$work/first" "$work/a" > /dev/null || fail "two builds of family-ci differ"
count=0
for scenario in "$work"/a/scenarios/*.yaml; do
  "$minav" validate "$scenario" --check-files > /dev/null 2> "$work/validate.err" \
    || { cat "$work/validate.err" >&2; fail "$scenario does not load"; }
  ! grep -q warning "$work/validate.err" || { cat "$work/validate.err" >&2; fail "$scenario: a warning"; }
  count=$((count + 1))
done
[ "$count" = 8 ] || fail "family-ci has $count scenarios, expected 8"
tasks=$("$minav" sweep "$work/a/sweep.yaml" --dry-run 2>/dev/null | wc -l)
[ "$tasks" = 8 ] || fail "the family's sweep lists $tasks tasks, expected 8"
echo "family_generate: all checks passed"
