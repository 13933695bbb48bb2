#!/usr/bin/env bash
# The main job: the whole Slope Change workflow on the bundled sample, through qgis_process.
# Installs what it needs first (QGIS 3.40, the venv), then writes every output and report
# into output/sample/ (or the folder given) and prints a summary.
# Usage: scripts/run_sample.sh [output folder]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/install.sh"
export QT_QPA_PLATFORM=offscreen
export PROJ_DATA="${PROJ_DATA:-/usr/share/proj}"
exec "$here/.venv/bin/python" "$here/scripts/sample_job.py" "$@"
