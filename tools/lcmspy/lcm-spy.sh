#!/usr/bin/env bash
# lcm-spy with the stride types, without Debian 1.3.1's wrapper (it passes -Xincgc, which
# OpenJDK >= 9 rejects: "Unrecognized option").
#   tools/lcmspy/lcm-spy.sh [lcm-spy options, e.g. -l URL]
#   tools/lcmspy/lcm-spy.sh --print-classpath   the class path it would use
#   tools/lcmspy/lcm-spy.sh --check             check java, the jars and the stride classes
# The types jar: env STRIDE_LCM_JAR, else STRIDE_BUILD_DIR/stride-lcmtypes.jar, else
# <project>/build/stride-lcmtypes.jar, else the newest <project>/build*/stride-lcmtypes.jar.
# Extra JVM options: env LCM_JVM_OPT. Runs lcm-logplayer-gui instead when called as
# lcm-logplayer-gui.sh (or with STRIDE_LCM_JAVA_MAIN=lcm.logging.LogPlayer).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)

find_types_jar() {
  if [[ -n ${STRIDE_LCM_JAR:-} ]]; then echo "$STRIDE_LCM_JAR"; return; fi
  if [[ -n ${STRIDE_BUILD_DIR:-} && -f $STRIDE_BUILD_DIR/stride-lcmtypes.jar ]]; then
    echo "$STRIDE_BUILD_DIR/stride-lcmtypes.jar"; return
  fi
  if [[ -f $root/build/stride-lcmtypes.jar ]]; then echo "$root/build/stride-lcmtypes.jar"; return; fi
  local newest
  newest=$(ls -t "$root"/build*/stride-lcmtypes.jar 2>/dev/null | head -n 1 || true)
  echo "$newest"
}

lcm_jar=${STRIDE_LCM_JAVA_JAR:-/usr/share/java/lcm.jar}
chart_jar=/usr/share/java/jchart2d.jar
types_jar=$(find_types_jar)
main=${STRIDE_LCM_JAVA_MAIN:-lcm.spy.Spy}
[[ $(basename "$0") == lcm-logplayer-gui* ]] && main=lcm.logging.LogPlayer

problems=()
command -v java >/dev/null || problems+=("java not found (apt-get install default-jre-headless)")
[[ -f $lcm_jar ]] || problems+=("$lcm_jar missing (apt-get install liblcm-java)")
if [[ $main == lcm.spy.Spy && ! -f $chart_jar ]]; then
  problems+=("$chart_jar missing (apt-get install libjchart2d-java)")
fi
if [[ -z $types_jar || ! -f $types_jar ]]; then
  problems+=("stride types jar not found (build the target stride_lcmtypes_jar, or set STRIDE_LCM_JAR)")
fi
cp="$lcm_jar:$types_jar"
[[ $main == lcm.spy.Spy ]] && cp="$lcm_jar:$chart_jar:$types_jar"

case "${1:-}" in
  --print-classpath)
    echo "$cp"
    exit 0;;
  --check)
    if ((${#problems[@]})); then printf 'lcm-spy.sh: %s\n' "${problems[@]}" >&2; exit 1; fi
    n=$(java -cp "$lcm_jar:$types_jar" lcm.util.ClassDiscoverer 2>/dev/null | grep -c ' class stride\.' || true)
    if [[ $n -eq 0 ]]; then
      echo "lcm-spy.sh: no stride LCM classes found in $types_jar" >&2; exit 1
    fi
    echo "lcm-spy.sh: ok: $n stride types in $types_jar"
    exit 0;;
esac
if ((${#problems[@]})); then printf 'lcm-spy.sh: %s\n' "${problems[@]}" >&2; exit 1; fi
# shellcheck disable=SC2086 # LCM_JVM_OPT holds several options
exec java -Djava.net.preferIPv4Stack=true -Xmx256m ${LCM_JVM_OPT:-} -cp "$cp" "$main" "$@"
