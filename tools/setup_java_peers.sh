#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-2-Clause
# The Java peers of the tests, from Maven Central into .peers/, every jar checked against
# the digests of tools/peers.sha256: INTO-CPS Maestro 2, a co-simulation engine
# (tests/peers/test_maestro.py), and VDMCheck2, the formal static checker of
# modelDescription.xml (tests/peers/test_vdmcheck.py). OMSimulator, the peer the project
# first meant, cannot be installed here. Maven gets a repository of its own inside .peers/,
# so a damaged download is fetched again once .peers/ is removed, whatever ~/.m2 holds.
# Idempotent: with the jars in place and intact it only checks. Usage: tools/setup_java_peers.sh
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
peers="$top/.peers"
pins="$top/tools/peers.sha256"
v="$peers/vdmcheck2"

install_debs() {
  [ $# -gt 0 ] || return 0
  echo "setup: installing Debian packages: $*" >&2
  local sudo_cmd=""; [ "$(id -u)" = 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "$@" >/dev/null
}

# The tests run java whether or not the jars are new.
command -v java >/dev/null || install_debs default-jre-headless
command -v java >/dev/null || { echo "setup: no java on PATH after installing default-jre-headless" >&2; exit 1; }

intact() {
  [ -d "$peers/jars" ] && (cd "$peers/jars" && sha256sum -c --quiet --status "$pins") &&
    [ -f "$peers/maestro.jar" ] &&
    cmp -s "$v/vdmcheck2.jar" "$peers/jars/vdmcheck2-1.1.3.jar" && cmp -s "$v/vdmj.jar" "$peers/jars/vdmj-4.5.0.jar" &&
    cmp -s "$v/annotations.jar" "$peers/jars/annotations-4.5.0.jar" &&
    cmp -s "$v/xsd2vdm.jar" "$peers/jars/xsd2vdm-1.1.3.jar" && cmp -s "$v/fmuReader.jar" "$peers/jars/fmuReader-1.1.3.jar" &&
    for f in fmi2schema/fmi2ModelDescription.xsd fmi2-static-model/FMI2Schema.vdmsl fmi2-rule-model/Common.vdmsl; do
      [ -f "$v/$f" ] || return 1
    done
}
intact && exit 0

command -v mvn >/dev/null || install_debs maven
command -v mvn >/dev/null || { echo "setup: no mvn on PATH after installing maven" >&2; exit 1; }
echo "setup: fetching INTO-CPS Maestro and VDMCheck2 from Maven Central into $peers" >&2
rm -rf "$peers"
mkdir -p "$peers/jars" "$peers/pom"
mvn_q() { mvn -q -B -Dmaven.repo.local="$peers/m2" "$@" >&2; }
dep=org.apache.maven.plugins:maven-dependency-plugin:3.6.1
mvn_q "$dep:copy" -Dartifact=org.into-cps.maestro:maestro:2.3.0:jar:jar-with-dependencies \
  -DoutputDirectory="$peers/jars"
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
(cd "$peers/pom" && mvn_q "$dep:copy-dependencies" -DincludeScope=runtime -DoutputDirectory="$peers/jars")
if ! (cd "$peers/jars" && sha256sum -c --quiet "$pins" >&2); then
  echo "setup: the jars in $peers/jars do not have the digests of $pins (remove $peers to fetch them again)" >&2
  exit 1
fi
ln -s jars/maestro-2.3.0-jar-with-dependencies.jar "$peers/maestro.jar"
# VDMCheck2 finds its parts by fixed names beside its jar, as in its distribution archive.
mkdir -p "$v"
cp "$peers/jars/vdmcheck2-1.1.3.jar" "$v/vdmcheck2.jar"
cp "$peers/jars/vdmj-4.5.0.jar" "$v/vdmj.jar"
cp "$peers/jars/annotations-4.5.0.jar" "$v/annotations.jar"
cp "$peers/jars/xsd2vdm-1.1.3.jar" "$v/xsd2vdm.jar"
cp "$peers/jars/fmuReader-1.1.3.jar" "$v/fmuReader.jar"
(cd "$v" && unzip -q -o vdmcheck2.jar 'fmi2schema/*' &&
   unzip -q -o "$peers/jars/static-model-1.1.3.jar" 'fmi2-static-model/*' &&
   unzip -q -o "$peers/jars/rule-model-1.1.3.jar" 'fmi2-rule-model/*')
intact || { echo "setup: $peers is incomplete after the fetch" >&2; exit 1; }
rm -rf "$peers/m2" "$peers/pom"  # Maven's copies; the checked jars are in $peers/jars
