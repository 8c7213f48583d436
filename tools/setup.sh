#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# Installs what a fresh Debian machine lacks for building and testing drumfmu:
# Debian packages with apt-get, Python packages (pinned) into .venv with pip.
# Idempotent: a second run only checks. Usage: tools/setup.sh [--peers]
# --peers also fetches the Java peers of the tests (tools/setup_java_peers.sh), which the
# main job does not need.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
peers_wanted=0
case "${1:-}" in
  "") ;;
  --peers) peers_wanted=1 ;;
  *) echo "setup: unknown argument '$1'; the only option is --peers" >&2; exit 2 ;;
esac

debs=(valgrind build-essential cmake pkg-config libsundials-dev libxml2-dev libzip-dev zip unzip python3-venv clang clang-format)
missing=()
for p in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}" >&2
  sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

venv="$top/.venv"
req="$top/tools/requirements.txt"
stamp="$venv/.requirements-installed"
if [ ! -x "$venv/bin/python" ]; then
  echo "setup: creating $venv" >&2
  python3 -m venv "$venv"
fi
if [ ! -f "$stamp" ] || ! cmp -s "$req" "$stamp"; then
  echo "setup: installing Python packages from tools/requirements.txt" >&2
  "$venv/bin/pip" install -q --disable-pip-version-check -r "$req"
  cp "$req" "$stamp"
fi

[ "$peers_wanted" = 1 ] || exit 0
# A failed fetch fails only the peer tests that need it (they name what is missing), not
# the build and the rest of the suite.
"$top/tools/setup_java_peers.sh" || echo "setup: the Java peers are missing; peers_maestro and peers_vdmcheck will fail" >&2
