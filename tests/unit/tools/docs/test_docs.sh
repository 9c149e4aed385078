#!/usr/bin/env bash
# The docs name only what exists (check_docs.sh). First the checker on fixtures with known
# mistakes: each is reported and nothing else is; then the real README.md, tools/*/README.md,
# docs/*.md and docs/architecture.md's process table against this build and tree.
#   test_docs.sh SOURCE_DIR BIN_DIR
set -euo pipefail
export LC_ALL=C  # sort order
src=$1
bin=$2
here=$src/tests/unit/tools/docs
fx=$here/fixtures
check=$here/check_docs.sh
# Their --help starts a JVM (seconds); lcmspy.ScriptAndTypesJar runs it.
export STRIDE_DOCS_NO_RUN='lcm-spy\.sh$|lcm-logplayer-gui\.sh$'
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
expect_eq() {  # what got expected
    [[ $2 == "$3" ]] || fail "$1:"$'\n'"--- expected"$'\n'"$3"$'\n'"--- got"$'\n'"$2"
}
# The lines of a check's output that name a problem, without the free text after the name.
problems() { grep '^FAIL' | sed -E "s/^(FAIL: '[^']*').*/\1/; s/, but no .*//" | sort || true; }

# --- parsers
expect_eq "commands of fixtures/README.md" "$("$check" commands "$fx/README.md")" "\
build/bin/stride-launch nosuchsub
build/bin/stride-launch stop
build/bin/stride-nosuch
tools/netns/stride-netns
tools/nowhere/missing.sh
tools/stride nosuchcmd
tools/stride spy
tools/stride status
tools/stride stop"

expect_eq "table of fixtures/architecture.md" "$("$check" table "$fx/architecture.md")" "\
sim binary stride-sim
sim reads SERVO_CMD
sim reads NO_SUCH_CHANNEL
sim writes SERVO_STATE
sim writes IMU
sim writes SIM_TRUTH
sim writes SIM_CLOCK
state_estimator binary stride-state-estimatr
state_estimator reads IMU
state_estimator writes EST_STATE
state_estimator writes EST_STATE_BASELINE est_state_t
state_estimator writes JOINT_CMD
scenario binary stride-scenario
scenario writes WALK_CMD
scenario writes EST_STATE_BASELINE
scenario writes NAV_GOAL no_such_t"

published=$("$check" published "$src")
for ch in EST_STATE EST_STATE_BASELINE PROC_STATUS SIM_SYNC GROUP_STATUS; do
    grep -qx "$ch" <<<"$published" || fail "published: $ch missing from: $published"
done

# --- a README naming wrong commands (the real table, which is right)
out=$("$check" check "$src" "$bin" "$src/docs/architecture.md" "$fx/README.md") &&
    fail "check passes a README with wrong commands: $out"
expect_eq "problems of fixtures/README.md" "$(problems <<<"$out")" "\
FAIL: 'build/bin/stride-launch nosuchsub'
FAIL: 'build/bin/stride-nosuch'
FAIL: 'tools/nowhere/missing.sh'
FAIL: 'tools/stride nosuchcmd --help'"

# --- commands whose --help fails, is silent, or writes a file (fixtures/tree is their root)
out=$("$check" check "$fx/tree" "$bin" "$fx/README-scripts.md" "$fx/README-scripts.md") &&
    fail "check passes misbehaving --help: $out"
expect_eq "problems of fixtures/README-scripts.md" "$(problems <<<"$out")" "\
FAIL: 'tools/fake/fails.sh --help'
FAIL: 'tools/fake/silent.sh --help'
FAIL: 'tools/fake/writes-file.sh --help'
FAIL: $fx/README-scripts.md: no table under '## Processes and channels'"

# --- a table with wrong rows: wrong binary, channels nobody reads or writes, missing types; and
# the channels the code publishes that it leaves out (STEP_PLAN among them; not those it lists).
out=$("$check" check "$src" "$bin" "$fx/architecture.md") && fail "check passes a wrong table: $out"
expect_eq "problems of fixtures/architecture.md" "$(problems <<<"$out" | grep -v 'code publishes')" "\
FAIL: table: channel EST_STATE_BASELINE has no LCM type (est_state_baseline_t.lcm not in lcmtypes/; name it: EST_STATE_BASELINE (\`type_t\`))
FAIL: table: channel NAV_GOAL has no LCM type (no_such_t.lcm not in lcmtypes/; name it: NAV_GOAL (\`type_t\`))
FAIL: table: channel NO_SUCH_CHANNEL has no LCM type (no_such_channel_t.lcm not in lcmtypes/; name it: NO_SUCH_CHANNEL (\`type_t\`))
FAIL: table: scenario writes EST_STATE_BASELINE
FAIL: table: sim reads NO_SUCH_CHANNEL
FAIL: table: state_estimator writes JOINT_CMD
FAIL: table: state_estimator's binary 'stride-state-estimatr' is not in $bin"
unlisted=$(grep -oP '^FAIL: code publishes \K[A-Z_]+' <<<"$out" || true)
for ch in STEP_PLAN CALIB_CMD PROC_STATUS; do
    grep -qx "$ch" <<<"$unlisted" || fail "unlisted published channel $ch not reported: $out"
done
for ch in EST_STATE EST_STATE_BASELINE WALK_CMD IMU; do
    ! grep -qx "$ch" <<<"$unlisted" || fail "$ch is in the fixture's table but reported: $out"
done

# --- the real docs
"$check" check "$src" "$bin" "$src/docs/architecture.md" \
    "$src/README.md" "$src"/tools/*/README.md "$src"/docs/*.md || fail "the docs disagree with the tree"

((failures == 0)) || { echo "$failures failure(s)" >&2; exit 1; }
echo "docs: all checks pass"
