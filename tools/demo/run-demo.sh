#!/usr/bin/env bash
# run-demo.sh [--robot kid|adult] [--out DIR] [--scenario FILE] [--duration S] [--overlay LIST]:
# the demo. --robot adult: the adult torque-controlled biped in config/groups/sim-adult.yaml on the
# steering paper's proposed law (config/scenarios/adult_walk.yaml, overlays adult_walk.yaml +
# adult_walk_start.yaml; see libs/hzd/README.md for what it does today). Otherwise: runs the
# full simulated group (config/groups/sim.yaml, lockstep, isolated network), the closed-loop gait
# on the step plan (config/overlays/closed-loop.yaml over config/processes.yaml), with the demo scenario
# (config/scenarios/demo.yaml; config/scenarios/stand.yaml while that does not exist) into
# runs/<YYYYmmdd-HHMMSS>/ (or DIR), then draws the plots into its plots/ folder and lists what the
# run folder holds. Exit 0 only if the run and the plots succeeded.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
prog="run-demo"

usage() {
    cat >&2 <<'USAGE'
usage: run-demo.sh [--robot kid|adult] [--out DIR] [--scenario FILE] [--duration S] [--overlay LIST]
                   [--fast]
  --robot R        kid (default: config/groups/sim.yaml) or adult (config/groups/sim-adult.yaml,
                   the proposed steering-paper law from a start on the reference gait)
  --fast           the group hosted in one OS process (stride-fast, memq://): the same payloads
                   as the multi-process lockstep, faster; no per-process logs
  --out DIR        run folder (default runs/<YYYYmmdd-HHMMSS>)
  --scenario FILE  scenario (default config/scenarios/demo.yaml, else stand.yaml)
  --duration S     stop the group after S wall seconds even if the scenario has not ended
  --overlay LIST   FILE[:FILE...] merged over config/processes.yaml (default
                   config/overlays/closed-loop.yaml, the fused angle feedback on the step plan;
                   '' for the open-loop gait on the CPG's fixed steps)
Tools are taken from $STRIDE_BUILD_DIR/bin (default <root>/build/bin); $STRIDE_BIN is searched
first for stride-logexport and stride-truth-csv.
USAGE
    exit "${1:-2}"  # --help: 0; a usage error: 2
}

out="" scenario="" duration="" robot="kid" overlay_set=0 fast=0
overlay="$ROOT/config/overlays/closed-loop.yaml"
while [[ $# -gt 0 ]]; do
    case "$1" in
        --robot) [[ $# -ge 2 && ( "$2" == kid || "$2" == adult ) ]] || usage; robot="$2"; shift 2 ;;
        --out) [[ $# -ge 2 ]] || usage; out="$2"; shift 2 ;;
        --scenario) [[ $# -ge 2 ]] || usage; scenario="$2"; shift 2 ;;
        --duration) [[ $# -ge 2 && "$2" =~ ^[0-9]+([.][0-9]+)?$ ]] || usage; duration="$2"; shift 2 ;;
        --overlay) [[ $# -ge 2 ]] || usage; overlay="$2"; overlay_set=1; shift 2 ;;
        --fast) fast=1; shift ;;
        -h|--help) usage 0 ;;
        *) echo "$prog: unknown argument '$1'" >&2; usage ;;
    esac
done

BUILD="${STRIDE_BUILD_DIR:-$ROOT/build}"
BIN="$BUILD/bin"
LAUNCH="$BIN/stride-launch"
for exe in stride-launch stride-sim stride-servo-driver stride-state-estimator stride-step-planner \
    stride-walking-control stride-scenario; do
    if [[ ! -x "$BIN/$exe" ]]; then
        echo "$prog: $BIN/$exe is missing: build first (tools/stride build, or cmake --build $BUILD)" >&2
        exit 1
    fi
done

# stride-logexport (and, in stride-plot.sh, stride-truth-csv): $STRIDE_BIN first, then the build.
LOGEXPORT=""
for d in "${STRIDE_BIN:-}" "$BIN"; do
    if [[ -n "$d" && -x "$d/stride-logexport" ]]; then LOGEXPORT="$d/stride-logexport"; break; fi
done
if [[ -z "$LOGEXPORT" ]]; then
    echo "$prog: stride-logexport is missing in $BIN: build first (tools/stride build)" >&2
    exit 1
fi

group="$ROOT/config/groups/sim.yaml"
if [[ "$robot" == adult ]]; then
    group="$ROOT/config/groups/sim-adult.yaml"
    [[ -n "$scenario" ]] || scenario="$ROOT/config/scenarios/adult_walk.yaml"
    [[ $overlay_set -eq 1 ]] ||
        overlay="$ROOT/config/overlays/adult_walk.yaml:$ROOT/config/overlays/adult_walk_start.yaml"
fi
if [[ -z "$scenario" ]]; then
    scenario="$ROOT/config/scenarios/demo.yaml"
    if [[ ! -f "$scenario" ]]; then
        echo "$prog: config/scenarios/demo.yaml does not exist yet: running config/scenarios/stand.yaml"
        scenario="$ROOT/config/scenarios/stand.yaml"
    fi
fi
if [[ ! -f "$scenario" ]]; then
    echo "$prog: scenario file '$scenario' not found" >&2
    exit 2
fi
scenario="$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")"

if [[ -z "$out" ]]; then
    out="$ROOT/runs/$(date +%Y%m%d-%H%M%S)"
    # Two demos started within the same second: do not mix them.
    [[ -e "$out" ]] && out="$out-$$"
fi
if [[ -e "$out" && -n "$(ls -A "$out" 2>/dev/null)" ]]; then
    echo "$prog: run folder '$out' exists and is not empty: choose another --out" >&2
    exit 2
fi
mkdir -p "$out" || { echo "$prog: cannot create run folder '$out'" >&2; exit 1; }
out="$(cd "$out" && pwd)"

IFS=: read -ra overlay_files <<<"$overlay"
for f in "${overlay_files[@]}"; do
    if [[ -n "$f" && ! -f "$f" ]]; then
        echo "$prog: overlay file '$f' not found" >&2
        exit 2
    fi
done
echo "$prog: group ${group#"$ROOT"/}, scenario ${scenario#"$ROOT"/}, config overlay '${overlay//"$ROOT"\//}', run folder $out"
args=(run "$group" --out "$out" --set "SCENARIO=$scenario" --set "CONFIG_OVERLAY=$overlay")
if ((fast)); then
    LAUNCH="$BIN/stride-fast"
    [[ -x "$LAUNCH" ]] || { echo "$prog: $LAUNCH is missing: build first (tools/stride build)" >&2; exit 1; }
    args=("${args[@]:1}")  # stride-fast GROUP ... (no "run")
fi
[[ -n "$duration" ]] && args+=(--duration "$duration")
t_start=$(date +%s.%N)
# Live: crashes (the first two of each process), failures and the end of the run.
"$LAUNCH" "${args[@]}" 2>&1 | tee "$out/launch.out" |
    awk '/CRASHED/ { if (++n[$3] == 3) print "  (further crashes of " $3 " in launch.out)"; if (n[$3] > 2) next }
         /CRASHED|failed|error|stopping the group/ { print; fflush() }' || true
rc=${PIPESTATUS[0]}
t_end=$(date +%s.%N)
wall_s=$(awk -v a="$t_start" -v b="$t_end" 'BEGIN { printf "%.1f", b - a }')

# runs/latest -> the newest demo (as stride-launch does for its default folders).
if [[ "$(dirname "$out")" == "$ROOT/runs" ]]; then ln -sfn "$(basename "$out")" "$ROOT/runs/latest"; fi

if [[ $rc -ne 0 ]]; then
    echo "$prog: THE RUN FAILED: stride-launch exited with code $rc after $wall_s s." >&2
    echo "  launcher output: $out/launch.out (last lines below); process logs: $out/logs/" >&2
    tail -n 8 "$out/launch.out" >&2
    exit 1
fi
if [[ ! -s "$out/log.lcmlog" ]]; then
    echo "$prog: THE RUN FAILED: no log was written ($out/log.lcmlog); see $out/logs/lcm-logger.log" >&2
    exit 1
fi
crashes=$(grep -c 'CRASHED' "$out/launcher.log" 2>/dev/null)
if [[ "${crashes:-0}" -gt 0 ]]; then
    echo "$prog: THE RUN FAILED: $crashes process crash(es) during the run:" >&2
    grep 'CRASHED' "$out/launcher.log" | sed -E 's/.*\[([^]]+)\] CRASHED: ([^;(]*) after .*/\1: \2/' |
        sort | uniq -c | sed 's/^/    /' >&2
    for f in "$out"/logs/*.log; do
        if grep -q 'CRASHED\|exited with code [1-9]\|killed by signal' "$f" 2>/dev/null; then
            echo "  last lines of $f:" >&2
            grep -v '^=== stride-launch' "$f" | uniq | tail -n 2 | sed 's/^/    /' >&2
        fi
    done
    echo "  run folder: $out" >&2
    exit 1
fi
echo "$prog: run finished in $wall_s s wall"

plot_rc=0
STRIDE_BUILD_DIR="$BUILD" "$ROOT/tools/plot/stride-plot.sh" "$out" >"$out/plot.out" 2>&1 || plot_rc=$?
grep -E '^stride-plot: (skipped|[0-9]+ plots)|^  ' "$out/plot.out" | sed 's/^/  /'

# What the run folder holds.
fallen="$("$LOGEXPORT" "$out/log.lcmlog" --channel SIM_TRUTH 2>/dev/null |
    awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "fallen") c = i; next }
             c && $c == 1 { f = 1 } END { print (f ? "yes" : "no") }')"
echo
echo "Run folder: $out"
printf '  %-22s %s\n' "log.lcmlog" "$(du -h "$out/log.lcmlog" | cut -f1), $("$LOGEXPORT" "$out/log.lcmlog" --stats 2>/dev/null | tail -n 1)"
printf '  %-22s %s\n' "group.yaml" "the resolved group (variables expanded, defaults written out)"
if [[ -d "$out/config" ]]; then
    printf '  %-22s %s\n' "config/" "configuration the processes ran with: $(cd "$out/config" && ls | tr '\n' ' ')"
fi
printf '  %-22s %s\n' "logs/" "per-process output: $(cd "$out/logs" && ls | tr '\n' ' ')"
if [[ -d "$out/plots" ]]; then
    printf '  %-22s %s\n' "plots/" "$(cd "$out/plots" && ls *.png 2>/dev/null | tr '\n' ' ')"
fi
printf '  %-22s %s\n' "launch.out, plot.out" "launcher and plotting output"
echo "  robot fell: $fallen"
[[ "$fallen" == "yes" ]] && echo "$prog: WARNING: the robot fell during the run (SIM_TRUTH fallen); see plots/" >&2
echo "Look at it: tools/stride plot $out --keep-csv (CSV too); tools/stride replay $out/log.lcmlog; tools/stride export $out/log.lcmlog --list"

if [[ $plot_rc -ne 0 ]]; then
    echo "$prog: plotting failed (exit $plot_rc): see $out/plot.out" >&2
    exit 1
fi
exit 0
