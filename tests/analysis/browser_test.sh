#!/usr/bin/env bash
# The report in a real browser: headless Chromium (Debian's chromium, from scripts/install-deps)
# renders the report of the committed results file to a PNG; the page must log no console
# error, every image must have loaded (the page marks it on <body> once loaded), and the
# screenshot must not be blank. Exits 77 (skipped) without chromium.
set -u
src=$1
source "$(dirname "$0")/../harness/check.sh"
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  echo "SKIP: chromium is not installed (scripts/install-deps installs it)"
  exit 77
fi
$py "$src/analysis/report.py" "$src/tests/analysis/data/small-matrix.json" -o "$tmp/report" >/dev/null
check "report written" "[ -s $tmp/report/index.html ]"
flags=(--headless --no-sandbox --disable-gpu --no-first-run --virtual-time-budget=10000)
timeout 120 "$chromium" "${flags[@]}" --enable-logging=stderr --v=0 --window-size=1200,3000 --screenshot="$tmp/shot.png" \
  "file://$tmp/report/index.html" >/dev/null 2>"$tmp/log"
check "chromium rendered a screenshot" "[ -s $tmp/shot.png ]"
check "no console error" "! grep -E 'CONSOLE|Uncaught' $tmp/log | grep -qiE 'error|uncaught'"
timeout 120 "$chromium" "${flags[@]}" --dump-dom "file://$tmp/report/index.html" 2>/dev/null >"$tmp/dom.html"
loaded=$(grep -o 'data-images-loaded="[0-9]*/[0-9]*"' "$tmp/dom.html" | grep -o '[0-9]*/[0-9]*')
check "no error raised or logged by the page" "grep -q 'data-console-errors=\"0\"' $tmp/dom.html"
check "every image loaded ($loaded)" "[ -n '$loaded' ] && [ '${loaded%/*}' = '${loaded#*/}' ] && [ '${loaded%/*}' -ge 5 ]"
check "the screenshot is not blank" "$py -c '
import matplotlib.image as m, numpy as np, sys
a = m.imread(\"$tmp/shot.png\")[..., :3]
ink = (a.mean(axis=2) < 0.9).mean()
sys.exit(0 if a.std() > 0.05 and ink > 0.02 else 1)'"
finish browser
