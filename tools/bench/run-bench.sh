#!/usr/bin/env bash
# run-bench.sh: the project's benchmarks.
#  (a) kernels: every Google Benchmark executable bench_* of the build, with repetitions and
#      aggregates (mean, median, stddev, cv);
#  (b) system figures: the full group standing (config/scenarios/stand.yaml) in lockstep —
#      real-time factor (simulated s / wall s, around the run and from SIM_CLOCK) and per-process
#      compute time / period (PROC_STATUS); then config/groups/sim-realtime.yaml (every process on
#      the wall clock) for ~15 s, fixed-rate and event-driven chain (config/overlays/event-driven.yaml),
#      each without and with --realtime — period jitter p50/p99 and the sensor-to-servo-command
#      latency (SERVO_CMD utime - source_utime, and at first appearance of each IMU sample). The
#      figures come from stride-bench-report on each log.
# Timing figures depend on the machine's load: the load average is printed with them.
set -uo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
prog="run-bench"

usage() {
    cat >&2 <<'USAGE'
usage: run-bench.sh [--kernels-only | --system-only] [--repetitions N] [--filter REGEX]
                    [--rt-duration S] [--out DIR] [--mpudpm] [--no-realtime]
  --repetitions N   Google Benchmark repetitions (default 5; aggregates only are printed)
  --filter REGEX    --benchmark_filter for the kernels
  --rt-duration S   length of the real-time run (default 15 s)
  --out DIR         folder for the system runs (default runs/bench-<YYYYmmdd-HHMMSS>)
  --mpudpm          also the multi-process lockstep on LCM's multi-port provider (mpudpm://)
  --no-realtime     skip the real-time (wall clock) run
Tools are taken from $STRIDE_BUILD_DIR/bin (default <root>/build/bin); $STRIDE_BIN is searched
first for stride-bench-report.
USAGE
    exit "${1:-2}"  # --help: 0; a usage error: 2
}

kernels=1 system=1 reps=5 filter="" rt_s=15 out="" mpudpm=0 realtime=1
MPUDPM_URL="mpudpm://239.255.76.67:7667?ttl=0"
while [[ $# -gt 0 ]]; do
    case "$1" in
        --kernels-only) system=0; shift ;;
        --system-only) kernels=0; shift ;;
        --repetitions) [[ $# -ge 2 && "$2" =~ ^[1-9][0-9]*$ ]] || usage; reps="$2"; shift 2 ;;
        --filter) [[ $# -ge 2 ]] || usage; filter="$2"; shift 2 ;;
        --rt-duration) [[ $# -ge 2 && "$2" =~ ^[0-9]+([.][0-9]+)?$ ]] || usage; rt_s="$2"; shift 2 ;;
        --out) [[ $# -ge 2 ]] || usage; out="$2"; shift 2 ;;
        --mpudpm) mpudpm=1; shift ;;
        --no-realtime) realtime=0; shift ;;
        -h|--help) usage 0 ;;
        *) echo "$prog: unknown argument '$1'" >&2; usage ;;
    esac
done

BUILD="${STRIDE_BUILD_DIR:-$ROOT/build}"
BIN="$BUILD/bin"
find_tool() {
    local name="$1" d
    for d in "${STRIDE_BIN:-}" "$BIN"; do
        if [[ -n "$d" && -x "$d/$name" ]]; then echo "$d/$name"; return 0; fi
    done
    command -v "$name" 2>/dev/null && return 0
    echo "$prog: '$name' not found in ${STRIDE_BIN:+$STRIDE_BIN, }$BIN or PATH (build it: cmake --build $BUILD --target $name)" >&2
    return 1
}

machine() {
    echo "machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) (1/5/15 min)," \
        "$(date '+%Y-%m-%d %H:%M:%S')"
}

status=0

# --- (a) kernels ---------------------------------------------------------------------------------
if [[ $kernels -eq 1 ]]; then
    echo "=================== kernel benchmarks (Google Benchmark, $reps repetitions) ==================="
    machine
    mapfile -t benches < <(find "$BIN" -maxdepth 1 -type f -name 'bench_*' -perm -u+x 2>/dev/null | sort)
    if [[ ${#benches[@]} -eq 0 ]]; then
        echo "$prog: no bench_* executable in $BIN (build them: cmake --build $BUILD)"
    fi
    for b in "${benches[@]}"; do
        echo
        echo "--- $(basename "$b")"
        args=(--benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true)
        [[ -n "$filter" ]] && args+=(--benchmark_filter="$filter")
        if ! "$b" "${args[@]}"; then
            echo "$prog: $(basename "$b") failed" >&2
            status=1
        fi
    done
    echo
fi

# --- (b) system figures ----------------------------------------------------------------------------
if [[ $system -eq 1 ]]; then
    LAUNCH="$BIN/stride-launch"
    if [[ ! -x "$LAUNCH" || ! -x "$BIN/stride-sim" ]]; then
        echo "$prog: the process group is not built in $BIN (need stride-launch, stride-sim, ...): run tools/stride build" >&2
        exit 1
    fi
    REPORT="$(find_tool stride-bench-report)" || exit 1
    [[ -n "$out" ]] || out="$ROOT/runs/bench-$(date +%Y%m%d-%H%M%S)"
    mkdir -p "$out"
    out="$(cd "$out" && pwd)"

    # run_group NAME GROUP SCENARIO [launcher args]: runs the group into $out/NAME with
    # "${RUNNER[@]}" (stride-launch run, or stride-fast), sets $wall_s; 1 on failure.
    RUNNER=("$LAUNCH" run)
    run_group() {
        local name="$1" group="$2" scenario="$3" t_start t_end rc
        shift 3
        echo "running $(basename "${RUNNER[0]}") $group ($scenario) -> $out/$name ..."
        t_start=$(date +%s.%N)
        "${RUNNER[@]}" "$group" --out "$out/$name" --set "SCENARIO=$scenario" "$@" >"$out/$name.launch.log" 2>&1
        rc=$?
        t_end=$(date +%s.%N)
        wall_s=$(awk -v a="$t_start" -v b="$t_end" 'BEGIN { printf "%.3f", b - a }')
        if [[ $rc -ne 0 || ! -s "$out/$name/log.lcmlog" ]]; then
            echo "$prog: the $name run failed (exit $rc); see $out/$name.launch.log and $out/$name/logs/" >&2
            tail -n 5 "$out/$name.launch.log" >&2
            return 1
        fi
        # A process that crashed (e.g. crash-looping on a configuration error) makes the figures
        # meaningless: say so and fail the bench.
        local crashes
        crashes=$(grep -c 'CRASHED' "$out/$name/launcher.log" 2>/dev/null)
        if [[ "${crashes:-0}" -gt 0 ]]; then
            echo "$prog: WARNING: $crashes process crash(es) in the $name run; figures are not valid:" >&2
            grep 'CRASHED' "$out/$name/launcher.log" | sed -E 's/.*\[([^]]+)\] CRASHED: ([^;(]*) after .*/\1: \2/' |
                sort | uniq -c | sed 's/^/    /' >&2
            local f
            for f in "$out/$name"/logs/*.log; do
                if grep -q 'CRASHED\|exited with code [1-9]\|killed by signal' "$f" 2>/dev/null; then
                    echo "  last lines of $f:" >&2
                    grep -v '^=== stride-launch' "$f" | uniq | tail -n 2 | sed 's/^/    /' >&2
                fi
            done
            return 1
        fi
        return 0
    }

    echo "=================== system figures ==================="
    machine
    echo "(the figures are wall-clock measurements: other load on the machine — e.g. parallel"
    echo " compiles — lowers the real-time factor and raises jitter and latency)"
    echo

    # Lockstep: the multi-process group (stride-launch, one OS process each, LCM over UDP) and the
    # fast runner (stride-fast: the same classes in one OS process over memq://), standing
    # (stand.yaml, 10 s) and walking the demo course closed loop (demo.yaml, 40 s).
    FAST="$BIN/stride-fast"
    stand="$ROOT/config/scenarios/stand.yaml" demo="$ROOT/config/scenarios/demo.yaml"
    closed="$ROOT/config/overlays/closed-loop.yaml"
    # lockstep_run NAME stride-launch|stride-fast SCENARIO OVERLAY [--set ...]: runs and reports.
    lockstep_run() {
        local name="$1" runner="$2" scen="$3" overlay="$4"
        shift 4
        local rc=0
        [[ $runner == stride-fast ]] && RUNNER=("$FAST")
        run_group "$name" "$ROOT/config/groups/sim.yaml" "$scen" --set "CONFIG_OVERLAY=$overlay" "$@" || rc=1
        RUNNER=("$LAUNCH" run)
        ((rc == 0)) || { status=1; return 1; }
        "$REPORT" "$out/$name/log.lcmlog" --wall-s "$wall_s" --process-logs "$out/$name/logs" \
            --title "lockstep, $runner: config/groups/sim.yaml, $(basename "$scen")${overlay:+ + $(basename "$overlay")} $*" |
            tee "$out/$name.report.txt"
        echo
    }
    lockstep_run lockstep-stand stride-launch "$stand" ""
    lockstep_run fast-stand stride-fast "$stand" ""
    # The same with every process SCHED_FIFO (--realtime): on a loaded machine each hop of the
    # barrier's chain waits for a time slice; payloads stay byte-identical (stride-logdiff).
    lockstep_run lockstep-stand-rt stride-launch "$stand" "" --set "REALTIME=--realtime"
    # Without the kernel channel filter (every process woken by every datagram): the before.
    lockstep_run lockstep-stand-nofilter stride-launch "$stand" "" --set "CHANNEL_FILTER=--no-channel-filter"
    lockstep_run lockstep-demo stride-launch "$demo" "$closed"
    lockstep_run lockstep-demo-nofilter stride-launch "$demo" "$closed" --set "CHANNEL_FILTER=--no-channel-filter"
    lockstep_run fast-demo stride-fast "$demo" "$closed"
    # What bounds the fast runner: Bullet's step alone (tests/bench/sim), standing and replaying
    # the fast demo run's SERVO_CMD sequence open loop (the walk's physics without the rest).
    if [[ -x "$BIN/bench_sim" ]]; then
        echo "--- bench_sim: sim::World::step of the kid robot (replaying $out/fast-demo/log.lcmlog)"
        STRIDE_BENCH_SERVO_LOG="$out/fast-demo/log.lcmlog" "$BIN/bench_sim" | tee "$out/bench_sim.txt"
        echo
    else
        echo "$prog: bench_sim is not built ($BIN/bench_sim): no physics-alone figure" >&2
    fi
    if [[ $mpudpm -eq 1 ]]; then
        lockstep_run mpudpm-stand stride-launch "$stand" "" --set "env.LCM_DEFAULT_URL=$MPUDPM_URL"
        lockstep_run mpudpm-demo stride-launch "$demo" "$closed" --set "env.LCM_DEFAULT_URL=$MPUDPM_URL"
    fi
    # The summary: one figure per line, from the reports above.
    figure() {  # figure REPORT PATTERN FIELD
        [[ -s "$out/$1.report.txt" ]] || { echo "-"; return; }
        awk -v p="$2" -v f="$3" 'index($0, p) { print $f; exit }' "$out/$1.report.txt"
    }
    servo() {  # servo REPORT: "mean/p99 us"
        [[ -s "$out/$1.report.txt" ]] || { echo "-"; return; }
        # The per-process PROC_STATUS row (its second column is the clock), not the cost table's.
        awk '$1 == "servo_driver" && ($2 == "sim" || $2 == "wall") { printf "%s / %s us (%.1f %%)", $5, $6, 100 * $6 / 1000; exit }' "$out/$1.report.txt"
    }
    if [[ $realtime -eq 1 ]]; then
        # The real-time runs: stand for rt_s seconds (a generated scenario, same as stand.yaml but
        # longer), config/groups/sim-realtime.yaml: the fixed-rate chain and the event-driven one
        # (config/overlays/event-driven.yaml), each without and with --realtime (SCHED_FIFO + mlockall).
        scen="$out/stand-realtime.yaml"
        printf '# generated by tools/bench/run-bench.sh: stand still for %s s\nname: stand-realtime\nduration_s: %s\nevents: []\n' \
            "$rt_s" "$rt_s" >"$scen"
        event="$ROOT/config/overlays/event-driven.yaml"
        # realtime_run NAME TITLE [--set ...]: runs sim-realtime.yaml and reports.
        realtime_run() {
            local name="$1" title="$2"
            shift 2
            if run_group "$name" "$ROOT/config/groups/sim-realtime.yaml" "$scen" "$@"; then
                "$REPORT" "$out/$name/log.lcmlog" --wall-s "$wall_s" \
                    --title "real time, $title: config/groups/sim-realtime.yaml, standing $rt_s s" |
                    tee "$out/$name.report.txt"
            else
                status=1
                [[ -s "$out/$name/log.lcmlog" ]] && "$REPORT" "$out/$name/log.lcmlog" --wall-s "$wall_s" \
                    --title "real-time run $name WITH CRASHES (not valid)" >"$out/$name.crashed.txt"
            fi
            # What the kernel said to SCHED_FIFO / mlockall (a refusal is a warning in each log).
            grep -h 'refused' "$out/$name"/logs/*.log 2>/dev/null | sort | uniq -c | sed 's/^/  /'
            echo
        }
        realtime_run realtime "fixed-rate chain"
        realtime_run realtime-event "event-driven chain" --set "CONFIG_OVERLAY=$event"
        realtime_run realtime-rt "fixed-rate chain, --realtime" --set "REALTIME=--realtime"
        realtime_run realtime-event-rt "event-driven chain, --realtime" --set "CONFIG_OVERLAY=$event" --set "REALTIME=--realtime"
        lat() {  # lat REPORT: "p50 / p99 us" of the first-appearance sensor-to-servo latency
            [[ -s "$out/$1.report.txt" ]] || { echo "-"; return; }
            awk '/IMU -> SERVO_CMD, first/ { printf "%s / %s", $(NF-4), $(NF-3); exit }' "$out/$1.report.txt"
        }
        jit() {  # jit REPORT: the worst process's median jitter p50 / p99 (us)
            [[ -s "$out/$1.report.txt" ]] || { echo "-"; return; }
            awk '$2 == "wall" && NF == 13 { if ($10 > p50) p50 = $10; if ($11 > p99) p99 = $11 }
                 END { printf "%.0f / %.0f", p50, p99 }' "$out/$1.report.txt"
        }
    fi  # realtime

    # --- one table: everything issue 17's "What must be shown" lists ---------------------------
    cost() {  # cost REPORT COLUMN: the "sum" row of the per-process cost (2: CPU us, 4: vol. switches per simulated ms)
        [[ -s "$out/$1.report.txt" ]] || { echo "-"; return; }
        awk -v c="$2" '$1 == "sum" { print $c; exit }' "$out/$1.report.txt"
    }
    bullet() {  # bullet NAME: a bench_sim row's CPU time per step in us
        [[ -s "$out/bench_sim.txt" ]] || { echo "-"; return; }
        case "$1" in
            replay) awk '/^BM_WorldStepKidReplaying/ { for (i = 1; i <= NF; ++i) if ($i ~ /^per_step=/) {
                        v = substr($i, 10); sub(/s$/, "", v); u = substr(v, length(v)); n = v + 0;
                        if (u == "m") n *= 1000; else if (u == "n") n /= 1000; else if (u != "u") n *= 1e6
                        printf "%.1f us", n } exit }' "$out/bench_sim.txt" ;;
            *) awk -v b="$1" '$1 == b { printf "%s %s", $4, $5; exit }' "$out/bench_sim.txt" ;;  # CPU time
        esac
    }
    echo "=================== summary (issue 17; $(cut -d' ' -f1-3 /proc/loadavg) load, $(nproc) cores) ==================="
    echo "--- lockstep"
    printf '%-44s %14s %14s\n' "real-time factor (SIM_CLOCK span of the log)" "stand 10 s" "demo walk 40 s"
    printf '%-44s %14s %14s\n' "  multi-process (stride-launch, udpm)" "$(figure lockstep-stand 'RTF, SIM_CLOCK span' 7)" "$(figure lockstep-demo 'RTF, SIM_CLOCK span' 7)"
    if [[ $mpudpm -eq 1 ]]; then
        printf '%-44s %14s %14s\n' "  multi-process (stride-launch, mpudpm)" "$(figure mpudpm-stand 'RTF, SIM_CLOCK span' 7)" "$(figure mpudpm-demo 'RTF, SIM_CLOCK span' 7)"
    fi
    printf '%-44s %14s %14s\n' "  multi-process, --no-channel-filter" "$(figure lockstep-stand-nofilter 'RTF, SIM_CLOCK span' 7)" "$(figure lockstep-demo-nofilter 'RTF, SIM_CLOCK span' 7)"
    printf '%-44s %14s %14s\n' "  multi-process, --realtime (SCHED_FIFO)" "$(figure lockstep-stand-rt 'RTF, SIM_CLOCK span' 7)" "-"
    printf '%-44s %14s %14s\n' "  fast runner (stride-fast, memq)" "$(figure fast-stand 'RTF, SIM_CLOCK span' 7)" "$(figure fast-demo 'RTF, SIM_CLOCK span' 7)"
    printf '%-44s %14s %14s\n' "  compute-only bound, multi-process compute" "$(figure lockstep-stand 'compute-only bound' 3)" "$(figure lockstep-demo 'compute-only bound' 3)"
    printf '%-44s %14s %14s\n' "  compute-only bound, fast-runner compute" "$(figure fast-stand 'compute-only bound' 3)" "$(figure fast-demo 'compute-only bound' 3)"
    printf '%-44s %14s %14s\n' "servo driver compute mean / p99 per tick" "" ""
    printf '%-44s %s | %s\n' "  multi-process (stand | demo)" "$(servo lockstep-stand)" "$(servo lockstep-demo)"
    printf '%-44s %s | %s\n' "  fast runner (stand | demo)" "$(servo fast-stand)" "$(servo fast-demo)"
    printf '%-44s %14s %14s\n' "load-independent, per simulated ms" "" ""
    printf '%-44s %14s %14s\n' "  CPU us, sum of the processes (getrusage)" "$(cost lockstep-stand 2)" "$(cost lockstep-demo 2)"
    printf '%-44s %14s %14s\n' "  CPU us, fast runner (one process)" "$(cost fast-stand 2)" "$(cost fast-demo 2)"
    printf '%-44s %14s %14s\n' "  CPU us, processes, --no-channel-filter" "$(cost lockstep-stand-nofilter 2)" "$(cost lockstep-demo-nofilter 2)"
    printf '%-44s %14s %14s\n' "  vol. context switches, processes" "$(cost lockstep-stand 4)" "$(cost lockstep-demo 4)"
    printf '%-44s %14s %14s\n' "  vol. context switches, --no-channel-filter" "$(cost lockstep-stand-nofilter 4)" "$(cost lockstep-demo-nofilter 4)"
    printf '%-44s %14s %14s\n' "  datagrams (multi-process)" "$(figure lockstep-stand 'datagrams per simulated ms' 5)" "$(figure lockstep-demo 'datagrams per simulated ms' 5)"
    printf '%-44s %14s %14s\n' "  barrier round trips (multi-process)" "$(figure lockstep-stand 'barrier round trips' 7)" "$(figure lockstep-demo 'barrier round trips' 7)"
    printf '%-44s %14s %14s\n' "Bullet alone, CPU per World::step (bench_sim)" "$(bullet BM_WorldStepKidStanding)" "$(bullet replay)"
    echo "(targets: fast >= 10x walking, within 25 % of its compute-only bound; multi-process >= 1.5x;"
    echo " servo driver p99 <= 2 % of its 1 ms period; 10x needs <= 100 us of CPU per simulated ms)"
    if [[ $realtime -eq 1 ]]; then
        echo "--- real time (config/groups/sim-realtime.yaml, standing $rt_s s)"
        printf '%-44s %18s %18s\n' "" "default" "--realtime"
        printf '%-44s %18s %18s\n' "IMU -> SERVO_CMD first appearance p50 / p99 us" "" ""
        printf '%-44s %18s %18s\n' "  fixed-rate chain" "$(lat realtime)" "$(lat realtime-rt)"
        printf '%-44s %18s %18s\n' "  event-driven chain" "$(lat realtime-event)" "$(lat realtime-event-rt)"
        printf '%-44s %18s %18s\n' "period jitter p50 / p99 us (worst process)" "" ""
        printf '%-44s %18s %18s\n' "  fixed-rate chain" "$(jit realtime)" "$(jit realtime-rt)"
        printf '%-44s %18s %18s\n' "  event-driven chain" "$(jit realtime-event)" "$(jit realtime-event-rt)"
        printf '%-44s %s | %s\n' "servo driver compute, fixed | event" "$(servo realtime)" "$(servo realtime-event)"
        echo "(targets: first-appearance latency p99 <= 1500 us; servo driver <= 2 % of its 1 ms period;"
        echo " event-driven loops: jitter = start - trigger message (the reaction), fixed: start - deadline)"
    fi
    echo
    echo "runs and reports in $out"
fi
exit $status
