#!/usr/bin/env bash
# stride-plot.sh RUN_DIR|LOG [--out DIR] [--keep-csv]: PNG plots of a run (fused angles estimate vs truth,
# ZMP/CoP, CoM/DCM, footsteps, gait phase/frequency, leg joint commands vs positions, process
# compute fractions). Channels are exported to CSV with stride-logexport, true
# fused angles come from stride-truth-csv; gnuplot draws. The CSVs and gnuplot scripts are kept in
# OUT/csv/ with --keep-csv (they are large: ~100 MB for a 40 s run), else removed. A plot whose channels are not in the
# log is skipped with a note. Default OUT: RUN_DIR/plots (or the log's folder/plots).
#
# Tools are looked up in $STRIDE_BIN, $STRIDE_BUILD_DIR/bin, <root>/build/bin, then PATH.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
prog="stride-plot"

usage() {
    echo "usage: stride-plot.sh RUN_DIR|LOG [--out DIR] [--keep-csv]" >&2
    exit "${1:-2}"  # --help: 0; a usage error: 2
}

src="" out="" keep_csv=0
while [[ $# -gt 0 ]]; do
    case "$1" in
        --out) [[ $# -ge 2 ]] || usage; out="$2"; shift 2 ;;
        --keep-csv) keep_csv=1; shift ;;
        -h|--help) usage 0 ;;
        -*) echo "$prog: unknown option '$1'" >&2; usage ;;
        *) [[ -z "$src" ]] || usage; src="$1"; shift ;;
    esac
done
[[ -n "$src" ]] || usage

if [[ -d "$src" ]]; then
    log="$src/log.lcmlog"
    [[ -n "$out" ]] || out="$src/plots"
else
    log="$src"
    [[ -n "$out" ]] || out="$(dirname "$src")/plots"
fi
if [[ ! -f "$log" ]]; then
    echo "$prog: no log at '$log' (give a run folder holding log.lcmlog, or an .lcmlog file)" >&2
    exit 1
fi

find_tool() {
    local name="$1" d
    for d in "${STRIDE_BIN:-}" "${STRIDE_BUILD_DIR:+$STRIDE_BUILD_DIR/bin}" "$ROOT/build/bin"; do
        if [[ -n "$d" && -x "$d/$name" ]]; then echo "$d/$name"; return 0; fi
    done
    command -v "$name" 2>/dev/null && return 0
    echo "$prog: '$name' not found (build it: cmake --build build --target $name, or set STRIDE_BIN)" >&2
    return 1
}
LOGEXPORT="$(find_tool stride-logexport)"
TRUTHCSV="$(find_tool stride-truth-csv)"
if ! command -v gnuplot >/dev/null; then
    echo "$prog: gnuplot not found (apt-get install gnuplot-nox)" >&2
    exit 1
fi
# pngcairo where the installed gnuplot has it, else the libgd png terminal.
if gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1; then
    TERM_OPTS="pngcairo font 'Sans,10' noenhanced"
else
    TERM_OPTS="png noenhanced"
fi

mkdir -p "$out/csv"
csv="$out/csv"
# Fresh exports every time (a log of the same name may have changed).
rm -f "$csv"/*.csv "$csv"/*.gp "$csv"/*.err
[[ $keep_csv -eq 1 ]] || trap 'rm -rf "$csv"' EXIT

# Channels present (count > 0).
declare -A have=()
while read -r ch count _; do
    [[ "$count" =~ ^[0-9]+$ && "$count" -gt 0 ]] && have["$ch"]=1
done < <("$LOGEXPORT" "$log" --list 2>/dev/null | tail -n +2)

export_ch() {  # export_ch CHANNEL -> csv/CHANNEL.csv (once)
    local ch="$1"
    [[ -n "${have[$ch]:-}" ]] || return 1
    [[ -s "$csv/$ch.csv" ]] && return 0
    "$LOGEXPORT" "$log" --channel "$ch" --out "$csv/$ch.csv" >/dev/null 2>"$csv/$ch.err" || {
        echo "$prog: export of $ch failed: $(tail -n 1 "$csv/$ch.err")" >&2
        return 1
    }
    rm -f "$csv/$ch.err"
}

# col FILE NAME -> 1-based column index of NAME in the CSV header (empty if absent).
col() {
    head -n 1 "$1" | tr ',' '\n' | awk -v n="$2" '$0 == n { print NR; exit }'
}

made=() skipped=()
skip() { skipped+=("$1: $2"); echo "$prog: skipped $1 ($2)"; }

# Time origin: the first utime of SIM_TRUTH (else EST_STATE, else GAIT_STATE): plots start at 0 s
# in lockstep (simulated µs) and in real-time mode (wall µs) alike.
t0=""
for ch in SIM_TRUTH EST_STATE GAIT_STATE JOINT_STATE; do
    if export_ch "$ch"; then
        t0="$(awk -F, 'NR == 2 { print $2; exit }' "$csv/$ch.csv")"
        [[ -n "$t0" ]] && break
    fi
done
t0="${t0:-0}"

# Large files are thinned for plotting (every n-th row, n so that at most ~20000 rows are drawn).
every() {
    local rows
    rows=$(($(wc -l <"$1") - 1))
    echo $(((rows + 19999) / 20000 > 0 ? (rows + 19999) / 20000 : 1))
}

run_gnuplot() {  # run_gnuplot NAME [W,H] (script on stdin)
    local name="$1" size="${2:-1200,800}" png="$out/$1.png"
    {
        echo "set terminal $TERM_OPTS size $size"
        echo "set output '$png'"
        echo "set datafile separator ','"
        echo "set grid"
        # Constant signals (standing) would hide on the border of an autoscaled axis.
        echo "set offsets graph 0, graph 0, graph 0.05, graph 0.05"
        echo "t0 = $t0.0"
        cat
    } >"$csv/$name.gp"
    if gnuplot "$csv/$name.gp" 2>"$csv/$name.gp.err" && [[ -s "$png" ]]; then
        made+=("$png")
        rm -f "$csv/$name.gp.err"
    else
        rm -f "$png"
        skip "$name" "gnuplot failed: $(grep -v '^$' "$csv/$name.gp.err" | tail -n 1)"
    fi
}

# An empty panel of a multiplot saying why (gnuplot refuses to plot only undefined points).
placeholder() {
    printf '%s\n' "set label 1 '$1' at graph 0.4,0.5" "set xrange [0:1]" "set yrange [0:1]" \
        "plot 2 notitle" "unset label 1" "set autoscale"
}

# --- 1. fused pitch/roll: estimate vs truth ---------------------------------------------------
if [[ -n "${have[EST_STATE]:-}" || -n "${have[SIM_TRUTH]:-}" ]]; then
    plots_e=() plots_t=()
    if export_ch EST_STATE; then
        f="$csv/EST_STATE.csv"; u=$(col "$f" utime)
        p=$(col "$f" fused_pitch_rad); r=$(col "$f" fused_roll_rad)
        plots_e=("'$f' every $(every "$f")::1 using ((\$$u-t0)/1e6):(\$$p) with lines lw 1.5 title 'estimate (EST_STATE)'"
                 "'$f' every $(every "$f")::1 using ((\$$u-t0)/1e6):(\$$r) with lines lw 1.5 title 'estimate (EST_STATE)'")
    fi
    if [[ -n "${have[SIM_TRUTH]:-}" ]] &&
        "$TRUTHCSV" "$log" --out "$csv/truth_fused.csv" 2>"$csv/truth_fused.err"; then
        rm -f "$csv/truth_fused.err"
        f="$csv/truth_fused.csv"; u=$(col "$f" utime)
        p=$(col "$f" base_fused_pitch_rad); r=$(col "$f" base_fused_roll_rad)
        ip=$(col "$f" imu_fused_pitch_rad); ir=$(col "$f" imu_fused_roll_rad)
        # The IMU frame (mounting offset included) too: tells a mounting error from a filter error.
        plots_t=("'$f' every $(every "$f")::1 using ((\$$u-t0)/1e6):(\$$p) with lines lw 1.5 dt 2 title 'truth (SIM_TRUTH trunk)', '$f' every $(every "$f")::1 using ((\$$u-t0)/1e6):(\$$ip) with lines lw 1 dt 3 title 'truth (SIM_TRUTH IMU frame)'"
                 "'$f' every $(every "$f")::1 using ((\$$u-t0)/1e6):(\$$r) with lines lw 1.5 dt 2 title 'truth (SIM_TRUTH trunk)', '$f' every $(every "$f")::1 using ((\$$u-t0)/1e6):(\$$ir) with lines lw 1 dt 3 title 'truth (SIM_TRUTH IMU frame)'")
    fi
    join_plot() { local IFS=','; echo "$*"; }
    a=() b=()
    [[ ${#plots_e[@]} -gt 0 ]] && a+=("${plots_e[0]}") && b+=("${plots_e[1]}")
    [[ ${#plots_t[@]} -gt 0 ]] && a+=("${plots_t[0]}") && b+=("${plots_t[1]}")
    if [[ ${#a[@]} -gt 0 ]]; then
        note=""
        [[ ${#plots_e[@]} -eq 0 ]] && note=" (no EST_STATE)"
        [[ ${#plots_t[@]} -eq 0 ]] && note=" (no SIM_TRUTH)"
        run_gnuplot fused_angles <<EOF
set multiplot layout 2,1 title 'Fused angles: estimate vs truth$note'
set ylabel 'fused pitch [rad]'
plot $(join_plot "${a[@]}")
set ylabel 'fused roll [rad]'
set xlabel 't [s]'
plot $(join_plot "${b[@]}")
unset multiplot
EOF
    else
        skip fused_angles "no usable EST_STATE or SIM_TRUTH"
    fi
else
    skip fused_angles "channels EST_STATE and SIM_TRUTH absent"
fi

# --- 2. ZMP / CoP per foot (truth) ----------------------------------------------------------
if export_ch SIM_TRUTH; then
    f="$csv/SIM_TRUTH.csv"; u=$(col "$f" utime); n=$(every "$f")
    for k in 0 1; do
        declare "cx$k=$(col "$f" "cop_m[$k][0]")" "cy$k=$(col "$f" "cop_m[$k][1]")"
        declare "fz$k=$(col "$f" "contact_force_n[$k][2]")" "ct$k=$(col "$f" "contact[$k]")"
    done
    # ZMP of both feet: CoPs weighted by the normal forces.
    zmp() { echo "((\$$fz0+\$$fz1) > 1e-6 ? (\$$fz0*\$$1+\$$fz1*\$$2)/(\$$fz0+\$$fz1) : NaN)"; }
    run_gnuplot zmp_cop <<EOF
set multiplot layout 2,1 title 'ZMP and CoP per foot (SIM_TRUTH, world frame; CoP drawn while in contact)'
set ylabel 'x [m]'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):(\$$ct0 > 0 ? \$$cx0 : NaN) with lines title 'CoP left', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):(\$$ct1 > 0 ? \$$cx1 : NaN) with lines title 'CoP right', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(zmp "$cx0" "$cx1") with lines lw 2 title 'ZMP'
set ylabel 'y [m]'
set xlabel 't [s]'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):(\$$ct0 > 0 ? \$$cy0 : NaN) with lines title 'CoP left', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):(\$$ct1 > 0 ? \$$cy1 : NaN) with lines title 'CoP right', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(zmp "$cy0" "$cy1") with lines lw 2 title 'ZMP'
unset multiplot
EOF
else
    skip zmp_cop "channel SIM_TRUTH absent"
fi

# --- 3. CoM and DCM --------------------------------------------------------------------------
if [[ -n "${have[SIM_TRUTH]:-}" || -n "${have[EST_STATE]:-}" ]]; then
    top="set title 'truth (SIM_TRUTH, world): DCM = c + cdot / omega0, omega0 = sqrt(g / c_z)'
set ylabel '[m]'"
    if export_ch SIM_TRUTH; then
        f="$csv/SIM_TRUTH.csv"; u=$(col "$f" utime); n=$(every "$f")
        c0=$(col "$f" "com_pos_m[0]"); c1=$(col "$f" "com_pos_m[1]"); c2=$(col "$f" "com_pos_m[2]")
        v0=$(col "$f" "com_vel_m_s[0]"); v1=$(col "$f" "com_vel_m_s[1]")
        w="(\$$c2 > 0.01 ? sqrt(9.81/\$$c2) : NaN)"
        top="$top
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$c0 with lines title 'CoM x', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):(\$$c0+\$$v0/$w) with lines title 'DCM x', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$c1 with lines title 'CoM y', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):(\$$c1+\$$v1/$w) with lines title 'DCM y'"
    else
        top="$top
$(placeholder 'SIM_TRUTH absent')"
    fi
    bottom="set title 'estimate (EST_STATE, support-foot frame)'
set xlabel 't [s]'
set ylabel '[m]'"
    if export_ch EST_STATE; then
        f="$csv/EST_STATE.csv"; u=$(col "$f" utime); n=$(every "$f")
        bottom="$bottom
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "com_pos_m[0]") with lines title 'CoM x', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "dcm_m[0]") with lines title 'DCM x', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "com_pos_m[1]") with lines title 'CoM y', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "dcm_m[1]") with lines title 'DCM y'"
    else
        bottom="$bottom
$(placeholder 'EST_STATE absent')"
    fi
    run_gnuplot com_dcm <<EOF
set multiplot layout 2,1 title 'CoM and DCM'
$top
$bottom
unset multiplot
EOF
else
    skip com_dcm "channels SIM_TRUTH and EST_STATE absent"
fi

# --- 4. footsteps (top view) -------------------------------------------------------------------
if export_ch SIM_TRUTH; then
    f="$csv/SIM_TRUTH.csv"; n=$(every "$f")
    run_gnuplot footsteps <<EOF
set title 'Footsteps (SIM_TRUTH sole centres while in contact), and CoM path, top view'
set xlabel 'x [m]'
set ylabel 'y [m]'
set size ratio -1
plot '$f' every $n::1 using $(col "$f" "foot_pos_m[0][0]"):(\$$(col "$f" "contact[0]") > 0 ? \$$(col "$f" "foot_pos_m[0][1]") : NaN) with points pt 7 ps 0.6 title 'left foot', \
     '$f' every $n::1 using $(col "$f" "foot_pos_m[1][0]"):(\$$(col "$f" "contact[1]") > 0 ? \$$(col "$f" "foot_pos_m[1][1]") : NaN) with points pt 7 ps 0.6 title 'right foot', \
     '$f' every $n::1 using $(col "$f" "com_pos_m[0]"):$(col "$f" "com_pos_m[1]") with lines lw 2 title 'CoM'
EOF
else
    skip footsteps "channel SIM_TRUTH absent"
fi

# --- 5. gait phase and frequency ---------------------------------------------------------------
if export_ch GAIT_STATE; then
    f="$csv/GAIT_STATE.csv"; u=$(col "$f" utime); n=$(every "$f")
    run_gnuplot gait <<EOF
set multiplot layout 3,1 title 'Gait (GAIT_STATE)'
set ylabel 'phase mu [rad]'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" phase_rad) with lines title 'gait phase'
set ylabel 'frequency [Hz]'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" gait_frequency_hz) with lines title 'gait frequency', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" timing_freq_delta_hz) with lines title 'timing feedback delta'
set ylabel 'support'
set xlabel 't [s]'
set yrange [-0.1:1.1]
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" support_coeff_left) with lines title 'support coeff left', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" support_coeff_right) with lines title 'support coeff right', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" walking) with steps title 'walking'
unset multiplot
EOF
else
    skip gait "channel GAIT_STATE absent"
fi

# --- 5b. fused angle feedback (fused-angle paper Fig. 5 style) ---------------------------------
# Only when the gait ran its feedback pipeline (GAIT_STATE then carries the activations).
if export_ch GAIT_STATE && [[ -n "$(col "$csv/GAIT_STATE.csv" "action_value[0]")" ]]; then
    f="$csv/GAIT_STATE.csv"; u=$(col "$f" utime); n=$(every "$f")
    # "column title" of each corrective action whose activation is ever nonzero.
    act_plot=""
    while read -r c title; do
        act_plot+="${act_plot:+, }'$f' every $n::1 using ((\$$u-t0)/1e6):$c with lines title '$title'"
    done < <(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) {
                          if ($i ~ /^action_value\[/) val[substr($i, 14, length($i) - 14)] = i
                          if ($i ~ /^action_name\[/) nam[substr($i, 13, length($i) - 13)] = i }
                        next }
        NR == 2 { for (k in nam) { t = $(nam[k]); gsub(/"/, "", t); title[k] = t } }
        { for (k in val) if ($(val[k]) != "" && $(val[k]) + 0 != 0) used[k] = 1 }
        END { for (k in used) print val[k], title[k] }' "$f" | sort -n)
    [[ -n "$act_plot" ]] || act_plot="'$f' every $n::1 using ((\$$u-t0)/1e6):(0) with lines title 'no activation (K_a zero or disabled)'"
    run_gnuplot feedback 1200,1000 <<EOF
set multiplot layout 4,1 title 'Fused angle feedback (GAIT_STATE)'
set ylabel 'deviation [rad]'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "fused_dev_rad[1]") with lines title 'd_theta (pitch)', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "fused_dev_rad[0]") with lines title 'd_phi (roll)'
set ylabel 'feedback e'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "p_feed[1]") with lines title 'e_P sag', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "d_feed[1]") with lines title 'e_D sag', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "i_feed[1]") with lines title 'e_I sag', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "p_feed[0]") with lines title 'e_P lat', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "d_feed[0]") with lines title 'e_D lat', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" "i_feed[0]") with lines title 'e_I lat'
set ylabel 'activation u_a'
plot $act_plot
set ylabel 'timing feedback [Hz]'
set y2label 'virtual slope [mm]'
set y2tics
set ytics nomirror
set xlabel 't [s]'
plot '$f' every $n::1 using ((\$$u-t0)/1e6):$(col "$f" timing_freq_delta_hz) with lines title 'timing feedback delta f', \
     '$f' every $n::1 using ((\$$u-t0)/1e6):(1e3*\$$(col "$f" virtual_slope_height_m)) axes x1y2 with lines title 'virtual slope height gradient (right axis)'
unset multiplot
EOF
else
    skip feedback "GAIT_STATE has no feedback activations (walking_control.feedback off)"
fi

# --- 6. leg joints: command vs position --------------------------------------------------------
legs=(left_hip_yaw left_hip_roll left_hip_pitch left_knee_pitch left_ankle_pitch left_ankle_roll
      right_hip_yaw right_hip_roll right_hip_pitch right_knee_pitch right_ankle_pitch right_ankle_roll)
# joint_col FILE JOINT -> column of position_rad[k] where name[k] == JOINT in the first message.
joint_col() {
    local f="$1" j="$2" k
    k=$(awk -F, -v j="$j" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i ~ /^name\[/) { idx[i] = substr($i, 6, length($i) - 6) } }
        NR == 2 { for (i in idx) if ($i == j) { print idx[i]; exit } }' "$f")
    [[ -n "$k" ]] && col "$f" "position_rad[$k]"
}
if export_ch JOINT_CMD && export_ch JOINT_STATE; then
    fc="$csv/JOINT_CMD.csv"; fs="$csv/JOINT_STATE.csv"
    uc=$(col "$fc" utime); us=$(col "$fs" utime); nc=$(every "$fc"); ns=$(every "$fs")
    # (not a pipe: run_gnuplot must run in this shell to record its result)
    run_gnuplot leg_joints 1600,1400 < <(
        echo "set multiplot layout 6,2 columnsfirst title 'Leg joints: JOINT_CMD position (command) vs JOINT_STATE position [rad]'"
        echo "set key top right font ',8'"
        for j in "${legs[@]}"; do
            a=$(joint_col "$fc" "$j" || true); b=$(joint_col "$fs" "$j" || true)
            echo "set title '$j'"
            if [[ -n "$a" && -n "$b" ]]; then
                echo "plot '$fc' every $nc::1 using ((\$$uc-t0)/1e6):$a with lines title 'cmd', '$fs' every $ns::1 using ((\$$us-t0)/1e6):$b with lines title 'pos'"
            else
                echo "plot NaN title 'joint not in the messages'"
            fi
        done
        echo "unset multiplot"
    )
else
    skip leg_joints "channel JOINT_CMD or JOINT_STATE absent"
fi

# --- 7. process compute fractions --------------------------------------------------------------
if export_ch PROC_STATUS; then
    f="$csv/PROC_STATUS.csv"
    u=$(col "$f" utime); pc=$(col "$f" process); fr=$(col "$f" compute_fraction)
    # One file per process: t, compute fraction (the process's utime is on its own clock, so the
    # time axis is relative to each process's first status).
    procs=()
    while read -r p; do
        [[ -n "$p" ]] || continue
        procs+=("$p")
        awk -F, -v pc="$pc" -v u="$u" -v fr="$fr" -v p="$p" \
            'NR > 1 && $pc == p { if (t0 == "") t0 = $u; print ($u - t0) / 1e6 "," $fr }' "$f" \
            >"$csv/proc_$p.csv"
    done < <(awk -F, -v pc="$pc" 'NR > 1 { print $pc }' "$f" | sort -u)
    if [[ ${#procs[@]} -gt 0 ]]; then
        cmd="plot "
        for p in "${procs[@]}"; do
            cmd+="'$csv/proc_$p.csv' using (\$1+1):2 with linespoints title '$p', "
        done
        run_gnuplot compute_fraction <<EOF
set title 'Compute time p99 / period per process (PROC_STATUS, 1 s windows)'
set xlabel 't since first status + 1 [s]'
set ylabel 'compute fraction'
set yrange [0:*]
${cmd%, }
EOF
    else
        skip compute_fraction "PROC_STATUS has no rows"
    fi
else
    skip compute_fraction "channel PROC_STATUS absent"
fi

# --- 8. steering-paper controllers (HZD_STATE: walking_control zmp / classical, issue 15) -------
# Like the paper's Fig. 6-10: the ZMP of the controller's model and ZMP^d in the stance sole (the
# sole box of config/robots/adult/robot.yaml, relative to the point below the ankle), the four
# corner heights of each foot (SIM_TRUTH), and the q2 error (stance ankle roll minus h^d(theta))
# over time with its values at the Poincare section.
if export_ch HZD_STATE; then
    f="$csv/HZD_STATE.csv"
    u=$(col "$f" utime); stat=$(col "$f" status); q2=$(col "$f" q2_error_rad)
    zx=$(col "$f" 'zmp_m[0]'); zy=$(col "$f" 'zmp_m[1]'); dx=$(col "$f" 'zmp_desired_m[0]')
    dy=$(col "$f" 'zmp_desired_m[1]'); th=$(col "$f" theta_rad); ts=$(col "$f" theta_section_rad)
    law=$(awk -F, -v c="$(col "$f" law)" 'NR == 2 { print $c; exit }' "$f")
    run_gnuplot hzd_zmp 1200,900 <<EOF
set multiplot layout 2,1 title 'walking_control $law: ZMP in the stance sole (controller model) and ZMP^d'
set ylabel 'x [m] (sole -0.0835 .. 0.1235)'
set yrange [-0.12:0.15]
plot '$f' using ((\$$u-t0)/1e6):(\$$stat==0 ? \$$zx : NaN) with lines title 'ZMP x', \
     '' using ((\$$u-t0)/1e6):(\$$stat==0 ? \$$dx : NaN) with lines title 'ZMP^d x', \
     -0.0835 with lines lc rgb 'black' dt 2 title 'sole edges', 0.1235 with lines lc rgb 'black' dt 2 notitle
set ylabel 'y [m] (sole -0.04 .. 0.04)'
set yrange [-0.06:0.06]
set xlabel 't [s]'
plot '$f' using ((\$$u-t0)/1e6):(\$$stat==0 ? \$$zy : NaN) with lines title 'ZMP y', \
     '' using ((\$$u-t0)/1e6):(\$$stat==0 ? \$$dy : NaN) with lines title 'ZMP^d y', \
     -0.04 with lines lc rgb 'black' dt 2 title 'sole edges', 0.04 with lines lc rgb 'black' dt 2 notitle
unset multiplot
EOF
    awk -F, -v u="$u" -v q2="$q2" -v th="$th" -v ts="$ts" -v t0="$t0" \
        'NR > 2 && p < $ts && $th >= $ts { print ($u - t0) / 1e6 "," $q2 } NR > 1 { p = $th }' \
        "$f" >"$csv/hzd_sections.csv"
    run_gnuplot hzd_q2_error <<EOF
set title 'walking_control $law: q2 error (stance ankle roll - h^d(theta)); dots: at the Poincare section'
set xlabel 't [s]'
set ylabel 'q2 error [rad]'
set yrange [-0.05:0.05]
plot '$f' using ((\$$u-t0)/1e6):(\$$stat==0 ? \$$q2 : NaN) with lines title 'q2 - h^d_2(theta)', \
     '$csv/hzd_sections.csv' using 1:2 with points pt 7 ps 1.5 title 'at theta = 0.4 theta_i + 0.6 theta_f'
EOF
else
    skip hzd_zmp "channel HZD_STATE absent (not a zmp / classical run)"
fi
if [[ -n "${have[HZD_STATE]:-}" ]] && export_ch SIM_TRUTH; then
    f="$csv/SIM_TRUTH.csv"
    u=$(col "$f" utime)
    cmd=""
    for foot in 0 1; do
        name=$([[ $foot -eq 0 ]] && echo left || echo right)
        cmd+="set ylabel '$name foot corners [m]'"$'\n'"plot "
        for c in 0 1 2 3; do
            k=$(col "$f" "foot_corner_height_m[$foot][$c]")
            cmd+="'$f' using ((\$$u-t0)/1e6):$k with lines title 'corner $c', "
        done
        cmd="${cmd%, }"$'\n'
    done
    run_gnuplot foot_corners 1200,900 <<EOF
set multiplot layout 2,1 title 'Heights of the four sole corners above the ground (SIM_TRUTH; negative: in the soft ground)'
set yrange [-0.005:0.02]
set xlabel 't [s]'
$cmd
unset multiplot
EOF
fi

# --- 9. feet at impact (steering paper Fig. 20-26 style) --------------------------------------
# Top view: the landed sole (SIM_TRUTH pose; kid foot 0.21 x 0.13 m, --foot-size of
# stride-truth-csv for another) at every touchdown, the CoM path, the estimator's stance foot and
# the walking direction q0 = (q_l + q_r)/2 (eq. 39) at each touchdown as an arrow; below, q0
# against time and the planner's turn per step (STEP_PLAN landing_yaw_rad) when the log has it.
if [[ -n "${have[SIM_TRUTH]:-}" ]] &&
    "$TRUTHCSV" "$log" --impacts --out "$csv/impacts.csv" 2>"$csv/impacts.err"; then
    rm -f "$csv/impacts.err"
    f="$csv/impacts.csv"; ft=$(col "$f" foot); q0=$(col "$f" q0_rad)
    x=$(col "$f" x_m); y=$(col "$f" y_m); u=$(col "$f" utime)
    rect=""
    for foot in 0 1; do
        lc=$([[ $foot -eq 0 ]] && echo "rgb '#1f77b4'" || echo "rgb '#d62728'")
        name=$([[ $foot -eq 0 ]] && echo left || echo right)
        for c in 1 2 3 4; do
            n=$((c % 4 + 1))
            ax=$(col "$f" "c${c}x_m"); ay=$(col "$f" "c${c}y_m")
            bx=$(col "$f" "c${n}x_m"); by=$(col "$f" "c${n}y_m")
            t="notitle"; [[ $c -eq 1 ]] && t="title '$name foot at touchdown'"
            rect+="'$f' using $ax:(\$$ft == $foot ? \$$ay : NaN):(\$$bx-\$$ax):(\$$by-\$$ay) with vectors nohead lc $lc $t, "
        done
    done
    com=""
    if export_ch SIM_TRUTH; then
        g="$csv/SIM_TRUTH.csv"
        com=", '$g' every $(every "$g")::1 using $(col "$g" "com_pos_m[0]"):$(col "$g" "com_pos_m[1]") with lines lc rgb 'gray' title 'CoM'"
    fi
    # The estimator's stance foot (EST_STATE, odometry frame: origin below the trunk at start,
    # so shifted by SIM_TRUTH's first trunk position) on the same axes.
    if export_ch EST_STATE && [[ -n "$(col "$csv/EST_STATE.csv" "stance_foot_pos_m[0]")" ]] &&
        export_ch SIM_TRUTH; then
        g="$csv/SIM_TRUTH.csv"; e="$csv/EST_STATE.csv"
        read -r bx by < <(awk -F, -v a="$(col "$g" "base_pos_m[0]")" -v b="$(col "$g" "base_pos_m[1]")" \
            'NR == 2 { print $a, $b; exit }' "$g")
        com+=", '$e' every $(every "$e")::1 using (\$$(col "$e" "stance_foot_pos_m[0]")+$bx):(\$$(col "$e" "stance_foot_pos_m[1]")+$by) with points pt 1 ps 0.8 lc rgb 'dark-green' title 'stance foot (EST_STATE odometry)'"
    fi
    turn="plot '$f' using ((\$$u-t0)/1e6):(\$$q0*180/pi) with linespoints pt 7 ps 0.5 title 'q0 at touchdown (SIM_TRUTH feet) [deg]'"
    if export_ch STEP_PLAN; then
        g="$csv/STEP_PLAN.csv"
        turn+=", '$g' every $(every "$g")::1 using ((\$$(col "$g" utime)-t0)/1e6):(\$$(col "$g" valid) > 0 ? \$$(col "$g" landing_yaw_rad)*1800/pi : NaN) with lines title 'planned turn per step x10 (STEP_PLAN) [deg]'"
    fi
    run_gnuplot feet_at_impact 1200,1200 <<EOF
set multiplot title 'Feet at impact (SIM_TRUTH), top view; walking direction q0 = (q_l + q_r)/2 (eq. 39)'
set size 1,0.66
set origin 0,0.32
set tmargin 3
set size ratio -1
set xlabel 'x [m]'
set ylabel 'y [m]'
plot ${rect%, }$com, '$f' using $x:$y:(0.08*cos(\$$q0)):(0.08*sin(\$$q0)) with vectors lc rgb 'black' title 'q0'
set size noratio
set tmargin 1
set size 1,0.3
set origin 0,0
set xlabel 't [s]'
set ylabel '[deg]'
$turn
unset multiplot
EOF
else
    skip feet_at_impact "no SIM_TRUTH touchdowns"
fi

echo "$prog: ${#made[@]} plots in $out$([[ $keep_csv -eq 1 ]] && echo " (CSV and gnuplot scripts in $csv)")"
for p in "${made[@]}"; do echo "  $p"; done
if [[ ${#skipped[@]} -gt 0 ]]; then
    echo "$prog: skipped:"
    for s in "${skipped[@]}"; do echo "  $s"; done
fi
[[ ${#made[@]} -gt 0 ]] || { echo "$prog: no plot could be made from $log" >&2; exit 1; }
