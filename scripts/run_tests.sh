#!/usr/bin/env bash
# The whole test suite: lint, the engine, and the algorithms in the real QGIS 3.40
# (processing.run, qgis_process, the model, the dialogs). Installs what it needs first.
# Usage: scripts/run_tests.sh [pytest arguments]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/install.sh" --test
cd "$here"
export QT_QPA_PLATFORM=offscreen
export PROJ_DATA="${PROJ_DATA:-/usr/share/proj}"
.venv/bin/ruff check .
.venv/bin/ruff format --check .
.venv/bin/python -m pytest tests "$@"
