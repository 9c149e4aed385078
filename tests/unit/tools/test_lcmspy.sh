#!/usr/bin/env bash
# tools/lcmspy/lcm-spy.sh: the JVM starts lcm-spy (no -Xincgc failure), the class path holds
# jchart2d and the stride types jar, and LCM's class discovery finds every stride type with the
# fingerprint our schema computes. Headless: no window is opened (GUI stays out of CI).
#   test_lcmspy.sh SOURCE_DIR TYPES_JAR STRIDE_LOGEXPORT
set -euo pipefail
src=$1
jar=$2
logexport=$3
spy=$src/tools/lcmspy/lcm-spy.sh
export STRIDE_LCM_JAR=$jar
fail() { echo "FAIL: $*" >&2; exit 1; }

cp=$("$spy" --print-classpath)
[[ $cp == *jchart2d.jar* && $cp == *"$jar"* && $cp == *lcm.jar* ]] || fail "class path: $cp"
"$spy" --check || fail "--check"
cp_gui=$("$src/tools/lcmspy/lcm-logplayer-gui.sh" --print-classpath)
[[ $cp_gui == *"$jar"* ]] || fail "logplayer class path: $cp_gui"

# The JVM accepts our options and lcm.spy.Spy runs (its --help exits before opening a window).
out=$(LCM_JVM_OPT=-Djava.awt.headless=true timeout 30 "$spy" --help 2>&1 || true)
[[ $out == *"usage: lcm-spy"* ]] || fail "lcm-spy --help: $out"
[[ $out != *Unrecognized* ]] || fail "JVM option rejected: $out"
out=$(LCM_JVM_OPT=-Djava.awt.headless=true timeout 30 "$src/tools/lcmspy/lcm-logplayer-gui.sh" --help 2>&1 || true)
[[ $out == *"usage: lcm-logplayer-gui"* ]] || fail "lcm-logplayer-gui --help: $out"

# Fingerprints of the jar's classes (as lcm-spy sees them) equal lcm-gen's, i.e. the schema's.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/Fingerprints.java" <<'JAVA'
public class Fingerprints {
    public static void main(String[] args) throws Exception {
        for (String name : args) {
            Class<?> c = Class.forName(name);
            long fp = c.getField("LCM_FINGERPRINT").getLong(null);
            System.out.println(name + " " + Long.toUnsignedString(fp, 16));
        }
    }
}
JAVA
types=()
for f in "$src"/lcmtypes/*.lcm; do types+=("stride.$(basename "$f" .lcm)"); done
java -cp "/usr/share/java/lcm.jar:$jar" "$tmp/Fingerprints.java" "${types[@]}" > "$tmp/java.txt" \
  || fail "cannot load the stride classes from $jar"
discovered=$(java -cp "/usr/share/java/lcm.jar:$jar" lcm.util.ClassDiscoverer 2>/dev/null | grep -c ' class stride\.' || true)
[[ $discovered -eq ${#types[@]} ]] || fail "ClassDiscoverer found $discovered of ${#types[@]} stride types"
STRIDE_LCM_SCHEMA_DIR=$src/lcmtypes "$logexport" --types | sort > "$tmp/schema.txt"
# Java prints without leading zeros.
sed -E 's/ 0*([0-9a-f]+)$/ \1/' "$tmp/schema.txt" > "$tmp/schema_nz.txt"
sort "$tmp/java.txt" > "$tmp/java_sorted.txt"
diff "$tmp/schema_nz.txt" "$tmp/java_sorted.txt" || fail "fingerprints of the jar differ from the schema's"
echo "ok: ${#types[@]} stride types, fingerprints equal"
