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

# The Java peers of the tests, from Maven Central, each file checked against the digests of
# tools/peers.sha256: INTO-CPS Maestro 2, a co-simulation engine (tests/peers/test_maestro.py),
# and VDMCheck2, the formal static checker of modelDescription.xml (tests/peers/test_vdmcheck.py).
# OMSimulator, the peer the project first meant, cannot be installed here.
peers="$top/.peers"
pins="$top/tools/peers.sha256"
if ! { [ -f "$peers/ready" ] && cmp -s "$pins" "$peers/ready"; }; then
  java_debs=()
  command -v java >/dev/null || java_debs+=(default-jre-headless)
  command -v mvn >/dev/null || java_debs+=(maven)
  if [ ${#java_debs[@]} -gt 0 ]; then
    echo "setup: installing Debian packages: ${java_debs[*]}" >&2
    sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
    $sudo_cmd apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${java_debs[@]}" >/dev/null
  fi
  echo "setup: fetching INTO-CPS Maestro and VDMCheck2 from Maven Central" >&2
  rm -rf "$peers"
  mkdir -p "$peers/jars" "$peers/pom"
  dep=org.apache.maven.plugins:maven-dependency-plugin:3.6.1
  mvn -q -B -Dstyle.color=never "$dep:copy" -Dartifact=org.into-cps.maestro:maestro:2.3.0:jar:jar-with-dependencies \
    -DoutputDirectory="$peers/jars" >&2
  # VDMCheck2 and what it runs (VDMJ, its readers), without Maestro's own dependencies.
  cat >"$peers/pom/pom.xml" <<'POM'
<project xmlns="http://maven.apache.org/POM/4.0.0">
  <modelVersion>4.0.0</modelVersion>
  <groupId>local.drumfmu</groupId><artifactId>peers</artifactId><version>1</version>
  <dependencies>
    <dependency><groupId>org.into-cps.vdmcheck.fmi2</groupId><artifactId>vdmcheck2</artifactId><version>1.1.3</version></dependency>
  </dependencies>
</project>
POM
  (cd "$peers/pom" && mvn -q -B -Dstyle.color=never "$dep:copy-dependencies" -DincludeScope=runtime -DoutputDirectory="$peers/jars" >&2)
  if ! (cd "$peers/jars" && sha256sum -c --quiet "$pins" >&2); then
    echo "setup: the Java peers in $peers/jars do not have the digests of $pins" >&2
    exit 1
  fi
  ln -s jars/maestro-2.3.0-jar-with-dependencies.jar "$peers/maestro.jar"
  # VDMCheck2 finds its parts by fixed names beside its jar, as in its distribution archive.
  v="$peers/vdmcheck2"
  mkdir -p "$v"
  cp "$peers/jars/vdmcheck2-1.1.3.jar" "$v/vdmcheck2.jar"
  cp "$peers/jars/vdmj-4.5.0.jar" "$v/vdmj.jar"
  cp "$peers/jars/annotations-4.5.0.jar" "$v/annotations.jar"
  cp "$peers/jars/xsd2vdm-1.1.3.jar" "$v/xsd2vdm.jar"
  cp "$peers/jars/fmuReader-1.1.3.jar" "$v/fmuReader.jar"
  (cd "$v" && unzip -q -o vdmcheck2.jar 'fmi2schema/*' &&
     unzip -q -o "$peers/jars/static-model-1.1.3.jar" 'fmi2-static-model/*' &&
     unzip -q -o "$peers/jars/rule-model-1.1.3.jar" 'fmi2-rule-model/*')
  cp "$pins" "$peers/ready"
fi
