#!/usr/bin/env bash
# Install everything Slope Change needs on Debian 12 (bookworm) or 13 (trixie), as root:
# QGIS 3.40 LTR from Debian, scipy/matplotlib from Debian, and a venv with the pinned PyPI
# packages (ranges in requirements*.txt, versions pinned by constraints.txt) that sees the
# system's PyQGIS and numpy.
# Idempotent: a second run only checks. Usage: scripts/install.sh [--test]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${SLOPE_CHANGE_VENV:-$here/.venv}"
with_test=0
[ "${1:-}" = "--test" ] && with_test=1

need_apt=()
command -v qgis_process >/dev/null 2>&1 || need_apt+=(qgis python3-qgis)
packages=(python3-qgis python3-scipy python3-matplotlib python3-venv xvfb xauth)
# the tests print reports on A4 with headless Chromium and read the PDF with poppler
[ "$with_test" = 1 ] && packages+=(chromium poppler-utils)
for pkg in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need_apt+=("$pkg")
done

if [ "${#need_apt[@]}" -gt 0 ]; then
  [ "$(id -u)" = 0 ] || { echo "Run as root to install: ${need_apt[*]}" >&2; exit 1; }
  . /etc/os-release
  apt_target=()
  if [ "${VERSION_CODENAME:-}" = bookworm ]; then
    # QGIS 3.40 LTR is in bookworm-backports. Reuse the Debian mirror already configured.
    list=/etc/apt/sources.list.d/slope-change-backports.sources
    if [ ! -f "$list" ]; then
      mirror="$(awk '
        /^URIs:/ {uri=$2} /^Suites:/ {if ($0 ~ /bookworm( |$)/) {print uri; exit}}
        /^deb / && $3 == "bookworm" {print $2; exit}' \
        /etc/apt/sources.list.d/*.sources /etc/apt/sources.list 2>/dev/null | head -n1)"
      [ -n "$mirror" ] || { echo "No Debian bookworm mirror found in the apt sources." >&2; exit 1; }
      printf 'Types: deb\nURIs: %s\nSuites: bookworm-backports\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
        "$mirror" >"$list"
    fi
    apt_target=(-t bookworm-backports)
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${apt_target[@]}" "${need_apt[@]}" >/dev/null
fi

if [ ! -x "$venv/bin/python" ]; then
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi
# Pin numpy to the system's version so pip never replaces Debian's numpy (GDAL and SciPy use it).
constraints="$(mktemp)"
trap 'rm -f "$constraints"' EXIT
/usr/bin/python3 -c 'import numpy; print("numpy==" + numpy.__version__)' >"$constraints"
reqs=(-r "$here/requirements.txt")
[ "$with_test" = 1 ] && reqs+=(-r "$here/requirements-test.txt")
stamp="$venv/.installed-$(cat "$here"/requirements*.txt "$here/constraints.txt" "$constraints" | sha1sum | cut -c1-12)-$with_test"
if [ ! -f "$stamp" ]; then
  "$venv/bin/pip" install -q --disable-pip-version-check -c "$here/constraints.txt" -c "$constraints" "${reqs[@]}"
  touch "$stamp"
fi
