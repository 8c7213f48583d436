#!/usr/bin/env bash
# Installs what a fresh Debian machine lacks for building and testing drumfmu:
# Debian packages with apt-get, Python packages (pinned) into .venv with pip.
# Idempotent: a second run only checks. Usage: tools/setup.sh [--peers]
# --peers also fetches the Java peer of the tests (INTO-CPS Maestro), which the main job
# does not need.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)

debs=(valgrind build-essential cmake pkg-config libsundials-dev libxml2-dev libzip-dev zip unzip python3-venv clang)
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

[ "${1:-}" = --peers ] || exit 0

# INTO-CPS Maestro, the Java co-simulation engine, as a third real FMI peer
# (tests/peers/test_maestro.py). OMSimulator, the peer the project first meant, cannot be
# installed here. The jar is taken from Maven Central and checked against its pinned digest.
maestro_ver=2.3.0
maestro_sha=33ac28f64746530a1905d4aa00746c22b8af8fecf4f01af40e8d5340322700b1
maestro_jar="$top/.peers/maestro-$maestro_ver-jar-with-dependencies.jar"
if ! { [ -f "$maestro_jar" ] && echo "$maestro_sha  $maestro_jar" | sha256sum -c --status; }; then
  java_debs=()
  command -v java >/dev/null || java_debs+=(default-jre-headless)
  command -v mvn >/dev/null || java_debs+=(maven)
  if [ ${#java_debs[@]} -gt 0 ]; then
    echo "setup: installing Debian packages: ${java_debs[*]}" >&2
    sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${java_debs[@]}" >/dev/null
  fi
  echo "setup: fetching INTO-CPS Maestro $maestro_ver from Maven Central" >&2
  mkdir -p "$top/.peers"
  mvn -q -B org.apache.maven.plugins:maven-dependency-plugin:3.6.1:copy \
    -Dartifact=org.into-cps.maestro:maestro:$maestro_ver:jar:jar-with-dependencies \
    -DoutputDirectory="$top/.peers" >&2
  if ! echo "$maestro_sha  $maestro_jar" | sha256sum -c --status; then
    echo "setup: $maestro_jar does not have the pinned SHA-256 $maestro_sha" >&2
    exit 1
  fi
fi
ln -sfn "$(basename "$maestro_jar")" "$top/.peers/maestro.jar"  # the name the tests use
