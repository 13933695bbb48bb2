#!/usr/bin/env bash
# Screenshots of Slope Change in the real QGIS desktop, under Xvfb, in a throw-away profile
# with the plugin (this working tree) installed and enabled, and a report printed on A4. Runs the sample job first when
# its outputs are missing. Usage:
#   scripts/desktop_screenshots.sh [SCREENSHOT_FOLDER [OUTPUT_FOLDER]]
# defaults docs/screenshots and output/desktop; the log is OUTPUT_FOLDER/desktop_screenshots.log.
# Exit status: 0 all done, 1 a step failed, 3 all steps done but QGIS crashed while exiting.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
screenshots="$(mkdir -p "${1:-$here/docs/screenshots}" && cd "${1:-$here/docs/screenshots}" && pwd)"
output="$(mkdir -p "${2:-$here/output/desktop}" && cd "${2:-$here/output/desktop}" && pwd)"
venv="${SLOPE_CHANGE_VENV:-$here/.venv}"

profiles="$(mktemp -d)"
trap 'rm -rf "$profiles"' EXIT
mkdir -p "$profiles/profiles/default/python/plugins" "$profiles/profiles/default/QGIS"
ln -s "$here" "$profiles/profiles/default/python/plugins/slope_change"
cat >"$profiles/profiles/default/QGIS/QGIS3.ini" <<INI
[PythonPlugins]
slope_change=true
processing=true

[qgis]
checkVersion=false

[fonts]
downloadMissingFonts=false
INI

# QGIS embeds the system Python: give it the venv's packages (laspy, lazrs, numba).
site_packages="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
export PYTHONPATH="$site_packages${PYTHONPATH:+:$PYTHONPATH}"
export SLOPE_CHANGE_REPO="$here" SLOPE_CHANGE_SCREENSHOTS="$screenshots" SLOPE_CHANGE_OUTPUT="$output"
export PROJ_DATA="${PROJ_DATA:-/usr/share/proj}"
unset QT_QPA_PLATFORM QGIS_PLUGINPATH QGIS_CUSTOM_CONFIG_PATH
# Screenshots in logical pixels: no high-DPI scaling from the DPI that Xvfb rounds.
export QT_ENABLE_HIGHDPI_SCALING=0 QT_AUTO_SCREEN_SCALE_FACTOR=0

status=0
timeout 300 xvfb-run -a -s "-screen 0 1600x1000x24 -dpi 96" \
  qgis --nologo --noversioncheck --profiles-path "$profiles" \
  --code "$here/scripts/desktop_screenshots.py" >"$output/qgis.out" 2>&1 || status=$?
log="$output/desktop_screenshots.log"
[ -f "$log" ] && cat "$log"
# A report as printed on A4 (headless Chromium's print to PDF, pages drawn by poppler): the
# second Cluster Zones run's report, its first page and its zone map's page.
report="$output/second_runs/clusterzones_2.html"
chromium="$(command -v chromium || command -v chromium-browser || true)"
if [ -n "$chromium" ] && command -v pdftoppm >/dev/null && [ -f "$report" ]; then
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --no-pdf-header-footer \
    --print-to-pdf="$output/report.pdf" "file://$report" >"$output/chromium.out" 2>&1
  for page in 1 2; do
    pdftoppm -png -r 60 -f "$page" -l "$page" -singlefile "$output/report.pdf" \
      "$screenshots/report_a4_page$page"
  done
  echo "report printed: $output/report.pdf, $(pdfinfo "$output/report.pdf" | grep Pages)"
else
  echo "report not printed: needs chromium, pdftoppm and $report"
fi
if ! grep -qx done "$log" 2>/dev/null; then
  echo "Desktop screenshots failed (QGIS exit status $status): see $log and $output/qgis.out" >&2
  exit 1
fi
if [ "$status" -ne 0 ]; then
  # every step passed, then QGIS itself died while exiting: said apart from a failed step
  echo "QGIS exited with status $status after every step had passed: see $output/qgis.out" >&2
  exit 3
fi
