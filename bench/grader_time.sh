#!/bin/sh
# The time of a full grading run: every exercise, every picture, as a
# student runs `grader`. Measured with the reference build (grader-reference),
# where every check runs and every scene is rendered (a student's grader with
# unfinished exercises renders less), and with the stubs for comparison.
#
#   bench/grader_time.sh [BUILD_DIR] [RUNS]      (default: build, 21 runs)
#
# Uses hyperfine when it is installed (Debian: apt-get install hyperfine),
# otherwise times the runs itself; prints the median of each.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
runs=${2:-21}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

programs="$build/bin/grader-reference $build/bin/grader"
for program in $programs; do
    [ -x "$program" ] || { echo "build first: cmake --build $build" >&2; exit 1; }
done

median() {  # reads numbers, one per line; prints the middle one
    sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}

for program in $programs; do
    name=$(basename "$program")
    command="$PWD/$program --output $work/out-$name"
    if command -v hyperfine >/dev/null 2>&1; then
        hyperfine --style none --warmup 2 --runs "$runs" --ignore-failure \
            --export-json "$work/$name.json" "$command" >/dev/null
        seconds=$(tr ',' '\n' < "$work/$name.json" | grep '"median"' | head -1 | sed 's/.*: *//')
        tool=hyperfine
    else
        "$program" --output "$work/out-$name" >/dev/null 2>&1 || true  # warm-up
        : > "$work/times"
        i=0
        while [ "$i" -lt "$runs" ]; do
            start=$(date +%s.%N)
            "$program" --output "$work/out-$name" >/dev/null 2>&1 || true
            end=$(date +%s.%N)
            echo "$end - $start" | bc >> "$work/times"
            i=$((i + 1))
        done
        seconds=$(median < "$work/times")
        tool="date +%s.%N"
    fi
    printf '%-18s median %.3f s over %s runs (%s)\n' "$name" "$seconds" "$runs" "$tool"
done
