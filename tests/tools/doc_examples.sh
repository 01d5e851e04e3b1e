#!/usr/bin/env bash
# Every YAML example in README.md and docs/*.md loads as printed.
#
# Each ```yaml block (its fence at the start of a line) is written to a file and checked by its
# kind:
#   - a sweep file (a top-level `scenarios:` key): `minav sweep FILE --dry-run` (loads every task
#     and checks its world file; runs and writes nothing);
#   - a scenario (a top-level `world:` key): `minav validate FILE --check-files` (also loads the
#     world);
#   - a fragment (part of a file, not a whole one): skipped. Mark it with the line
#     `<!-- fragment -->` as the last non-blank line before the block's opening fence.
# An unmarked block that is neither a sweep nor a scenario fails the test: mark it or complete it.
# Every check must exit 0.
#
# Relative paths stay as printed. The examples are written as they would sit in scenarios/ or
# sweeps/: into WORK_DIR/examples/, beside WORK_DIR/worlds and WORK_DIR/scenarios, which are
# symbolic links to the source tree's folders. So `world: ../worlds/room/room.glb` and
# `scenarios: [../scenarios/*.yaml]` name the shipped files, and nothing is written in the source
# tree.
#
# With --run, the README's first scenario example (the one of "Writing a scenario") is run as
# printed, `minav run FILE --no-plots --out DIR`, and must exit 0 with `passed: true` in its
# metrics.json.
#
# Usage: doc_examples.sh [--run] MINAV SOURCE_DIR WORK_DIR
set -euo pipefail
run=0
if [ "${1:-}" = --run ]; then
  run=1
  shift
fi
minav=$1 src=$2 work=$3
fail() { echo "doc_examples: FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work/examples"
ln -s "$src/worlds" "$work/worlds"
ln -s "$src/scenarios" "$work/scenarios"

# Writes each ```yaml block of $1 to $2/<stem>_<n>.yaml and prints one line per block:
# "<file> <opening line number> <fragment 0|1>".
extract() {
  awk -v doc="$1" -v dir="$2" -v stem="$3" '
    /^```yaml[[:space:]]*$/ && !inside {
      n++; inside = 1; file = sprintf("%s/%s_%d.yaml", dir, stem, n)
      printf "" > file
      print file, NR, (last ~ /^[[:space:]]*<!--[[:space:]]*fragment[[:space:]]*-->[[:space:]]*$/)
      next
    }
    inside && /^```/ { inside = 0; last = ""; close(file); next }
    inside { print > file; next }
    /[^[:space:]]/ { last = $0 }
    END { if (inside) { print doc ": a ```yaml block is not closed" > "/dev/stderr"; exit 1 } }
  ' "$1"
}

docs=("$src/README.md")
for doc in "$src"/docs/*.md; do
  docs+=("$doc")
done

if [ "$run" = 1 ]; then
  extract "$src/README.md" "$work/examples" README > "$work/blocks.txt" \
    || fail "README.md: its YAML blocks cannot be read"
  example=""
  while read -r file line fragment; do
    if [ "$fragment" = 0 ] && grep -q '^world:' "$file"; then
      example=$file
      break
    fi
  done < "$work/blocks.txt"
  [ -n "$example" ] || fail "README.md has no scenario example"
  out="$work/run"
  status=0
  "$minav" run "$example" --no-plots --out "$out" > "$work/run.log" 2>&1 || status=$?
  tail -1 "$work/run.log"
  [ "$status" = 0 ] || { tail -5 "$work/run.log" >&2; fail "minav run of README.md's example exited $status"; }
  grep -q '^  "passed": true,$' "$out/metrics.json" \
    || fail "README.md's example ran but $out/metrics.json does not say it passed"
  echo "doc_examples: README.md's scenario example passed"
  exit 0
fi

checked=0 skipped=0
for doc in "${docs[@]}"; do
  name=${doc#"$src/"}
  stem=$(echo "$name" | tr '/.' '__')
  extract "$doc" "$work/examples" "$stem" > "$work/blocks.txt" \
    || fail "$name: its YAML blocks cannot be read"
  while read -r file line fragment; do
    where="$name:$line"
    if [ "$fragment" = 1 ]; then
      echo "doc_examples: $where: fragment, skipped"
      skipped=$((skipped + 1))
      continue
    fi
    status=0
    if grep -q '^scenarios:' "$file"; then
      kind=sweep
      "$minav" sweep "$file" --dry-run --out "$work/sweep_out" > "$file.log" 2>&1 || status=$?
    elif grep -q '^world:' "$file"; then
      kind=scenario
      "$minav" validate "$file" --check-files > "$file.log" 2>&1 || status=$?
    else
      fail "$where: a YAML block that is neither a scenario (world:) nor a sweep file" \
        "(scenarios:); mark a part of a file with <!-- fragment --> on the line before it"
    fi
    if [ "$status" != 0 ]; then
      tail -5 "$file.log" >&2
      fail "$where: the $kind example exited $status ($file)"
    fi
    echo "doc_examples: $where: $kind, loads"
    checked=$((checked + 1))
  done < "$work/blocks.txt"
done
[ "$checked" -gt 0 ] || fail "no YAML example found"
echo "doc_examples: $checked examples load, $skipped fragments skipped"
