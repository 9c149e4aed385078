#!/usr/bin/env bash
# check_docs.sh: the docs name only what exists.
#   check_docs.sh commands FILE...      the commands FILE names, one a line (parser, for the test)
#   check_docs.sh table FILE            the architecture table's rows as "process what NAME [TYPE]"
#   check_docs.sh published ROOT        the channels the code under ROOT publishes
#   check_docs.sh check ROOT BIN ARCH FILE...
#       every `tools/stride CMD` a FILE names prints its help (`tools/stride CMD --help`, exit 0),
#       every `build/bin/X [SUB]` and `tools/DIR/SCRIPT` runs with --help (exit 0), all without
#       writing a file; ARCH's table: every binary exists, every channel a row reads (writes) is
#       subscribed (published) in that process's source, has an LCM type (lcmtypes/<channel>_t.lcm
#       or the type the row names: `CHANNEL (`type_t`)`), and every channel the code publishes is
#       in the table. Prints "FAIL: ..." per problem; exit 1 if any.
# Scripts whose --help starts a JVM are only checked to exist (STRIDE_DOCS_NO_RUN, a regex; their
# --help is run by lcmspy.ScriptAndTypesJar).
set -euo pipefail
export LC_ALL=C  # sort order

# `tools/stride A\|B` (a Markdown table cell) names A and B; `build/bin/X SUB` a subcommand SUB.
commands() {
    local alt='[a-z][a-z-]*(?:\\\|[a-z][a-z-]*)*'
    {
        grep -ohP "tools/stride $alt" "$@" || true
        grep -ohP "build/bin/[A-Za-z0-9_-]+(?: $alt(?=[\s\`]|$))?" "$@" || true
        grep -ohP 'tools/(?!stride\b)[a-z_]+/[A-Za-z0-9_.-]+' "$@" || true
    } | sed 's/\\|/ /g' | while read -r prog subs; do
        if [[ -z $subs ]]; then echo "$prog"; continue; fi
        for s in $subs; do echo "$prog $s"; done
    done | sort -u
}

# The table under "## Processes and channels": process (first word), binary, reads, writes.
# One awk run (forks are slow on a loaded machine).
table() {
    awk '
        /^## / { sec = ($0 == "## Processes and channels"); next }
        !sec || !/^\|/ || /^\| *(process|-+) *\|/ { next }
        {
            split($0, c, "|")  # c[2] process, c[3] binary, c[4] reads, c[5] writes
            split(c[2], w, " ")
            bin = c[3]; gsub(/[` ]/, "", bin)
            if (bin != "" && bin != "—") print w[1], "binary", bin
            for (k = 4; k <= 5; k++) {
                col = c[k]
                # `CHANNEL (`type_t`)` names the type: CHANNEL:type_t.
                while (match(col, /[A-Z][A-Z0-9_]+ \(`[a-z0-9_]+_t`\)/)) {
                    t = substr(col, RSTART, RLENGTH); sub(/ \(`/, ":", t); sub(/`\)/, "", t)
                    col = substr(col, 1, RSTART - 1) t substr(col, RSTART + RLENGTH)
                }
                gsub(/`[^`]*`/, "", col)  # other backticked text: options, file names
                while (match(col, /[A-Z][A-Z0-9_]+(:[a-z0-9_]+_t)?/)) {
                    split(substr(col, RSTART, RLENGTH), ct, ":")
                    print w[1], (k == 4 ? "reads" : "writes"), ct[1] (ct[2] == "" ? "" : " " ct[2])
                    col = substr(col, RSTART + RLENGTH)
                }
            }
        }' "$1"
}

# String literals given to publish( / subscribe<T>( in C++ sources (a call may span lines).
calls() {
    local fn=$1; shift
    grep -rhozP --include='*.cpp' --include='*.hpp' "\\b$fn(<[^>]*>)?\\(\\s*\"\\K[A-Z][A-Z0-9_]*(?=\")" \
        "$@" 2>/dev/null | tr '\0' '\n' | sort -u
}
published() { calls publish "$1/processes" "$1/tools"; }

# Where a table row's process lives (into $dirs): processes/<p>, else tools/<p>, else both.
source_dirs() {
    local root=$1 p=$2
    if [[ -d $root/processes/$p ]]; then dirs="$root/processes/$p"
    elif [[ -d $root/tools/$p ]]; then dirs="$root/tools/$p"
    else dirs="$root/processes $root/tools"; fi
}

fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# Runs a named command with --help in the empty folder $work (its runs/ there too) and checks the
# exit code, that it printed something and that it wrote nothing. Its output: $help_out.
run_help() {
    local what=$1; shift
    local out rc=0
    out=$(cd "$work" && STRIDE_RUNS_DIR="$work/runs" timeout 20 "$@" --help 2>&1) || rc=$?
    help_out=$out
    local wrote=("$work"/* "$work"/.[!.]*)
    if ((rc != 0)); then
        fail "'$what --help' exits $rc: ${out:0:300}"
    elif [[ -z $out ]]; then
        fail "'$what --help' prints nothing"
    elif ((${#wrote[@]})); then
        fail "'$what --help' wrote ${wrote[*]#"$work"/}"
        rm -rf "${wrote[@]}"
    fi
}

# In a list of lines (bash only: a fork costs ~50 ms on a loaded machine).
has_line() { [[ $'\n'$1$'\n' == *$'\n'"$2"$'\n'* ]]; }

check() {
    local root=$1 bin=$2 arch=$3; shift 3
    export STRIDE_BUILD_DIR; STRIDE_BUILD_DIR=$(dirname "$bin")  # tools/stride runs this build
    local no_run=${STRIDE_DOCS_NO_RUN:-'^$'}
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    shopt -s nullglob
    local cmd sub
    while read -r cmd sub; do
        case "$cmd" in
            tools/stride) run_help "$cmd $sub" "$root/tools/stride" "$sub" ;;
            build/bin/*)
                local exe=$bin/${cmd#build/bin/}
                if [[ ! -x $exe ]]; then fail "'$cmd' is not in $bin"; continue; fi
                run_help "$cmd${sub:+ $sub}" "$exe" ${sub:+"$sub"}
                # A program's --help after an unknown subcommand is its own: not "PROGRAM SUB".
                [[ -z $sub || $help_out == *"${cmd##*/} $sub"* ]] ||
                    fail "'$cmd $sub': no such subcommand (its --help does not say '${cmd##*/} $sub')" ;;
            tools/*)
                local f=$root/$cmd
                if [[ ! -e $f ]]; then fail "'$cmd' does not exist"
                elif [[ -f $f && -x $f && ! $cmd =~ $no_run ]]; then run_help "$cmd" "$f"; fi ;;
        esac
    done < <(commands "$@")

    local rows
    rows=$(table "$arch")
    [[ -n $rows ]] || fail "$arch: no table under '## Processes and channels'"
    local proc what name type written=""
    declare -A found=()  # "proc reads|writes" -> the channels its source subscribes|publishes
    while read -r proc what name type; do
        case "$what" in
            binary)
                if [[ ! -x $bin/$name ]] && { [[ $name == stride-* ]] || ! command -v "$name" >/dev/null; }; then
                    fail "table: $proc's binary '$name' is not in $bin"
                fi ;;
            reads|writes)
                local fn=subscribe dirs
                [[ $what == writes ]] && fn=publish written+=$'\n'$name
                source_dirs "$root" "$proc"
                # shellcheck disable=SC2086 # a list of folders
                [[ -n ${found["$proc $what"]+x} ]] || found["$proc $what"]=$(calls "$fn" $dirs)
                has_line "${found["$proc $what"]}" "$name" ||
                    fail "table: $proc $what $name, but no $fn(\"$name\") in ${dirs//$root\//}"
                local t=${type:-${name,,}_t}
                [[ -f $root/lcmtypes/$t.lcm ]] ||
                    fail "table: channel $name has no LCM type ($t.lcm not in lcmtypes/; name it: $name (\`type_t\`))" ;;
        esac
    done <<<"$rows"
    local ch
    for ch in $(published "$root"); do
        has_line "$written" "$ch" || fail "code publishes $ch; the table does not list it"
    done
    ((fails == 0)) || { echo "$fails problem(s)"; return 1; }
    echo "ok: docs and tree agree"
}

mode=${1:?usage: check_docs.sh commands|table|published|check ...}
shift
case "$mode" in
    commands) commands "$@" ;;
    table) table "$1" ;;
    published) published "$1" ;;
    check) check "$@" ;;
    *) echo "check_docs.sh: unknown mode '$mode'" >&2; exit 2 ;;
esac
