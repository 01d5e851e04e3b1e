#!/usr/bin/env bash
# The report page of a sweep with a passed and a crashed task, checked in headless Chromium:
# no script error, console error or failed load; the overall rate, the tables and the failure
# are shown. A screenshot is left in WORK_DIR for a person to look at.
# Usage: sweep_page.sh MINAV SOURCE_DIR WORK_DIR
set -euo pipefail
minav=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
cat > "$work/killer.sh" <<SH
#!/bin/sh
case "\$*" in *lighting=0.6*) kill -9 \$\$ ;; esac
exec "$minav" "\$@"
SH
chmod +x "$work/killer.sh"
code=0
"$minav" sweep tests/tools/data/sweep_short.yaml --out "$work/sweep" --minav "$work/killer.sh" \
  --quiet 2> "$work/sweep.err" || code=$?
[ "$code" = 3 ] || { cat "$work/sweep.err" >&2; echo "sweep_page: the sweep exited $code, expected 3" >&2; exit 1; }
bash tests/tools/page_check.sh "$work/sweep/report.html" --self-contained \
  --expect "Success rate 50.0 %" --expect "1 passed, 0 failed, 1 crashed" \
  --expect "room__repeat.lighting=0.6: signal 9" \
  --expect-selector "#tasks tbody tr:nth-child(2)" --expect-selector "table.heatmap" \
  --expect-selector "#drift-histogram rect" --expect-selector "body[data-ready=yes]" \
  --screenshot "$work/report.png"
