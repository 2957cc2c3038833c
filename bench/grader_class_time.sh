#!/bin/sh
# The time tools/grader-class takes for a class of 25 (tests/grader/make_class.py:
# correct, wrong, crashing, looping, cheating, not compiling, incomplete
# submissions), with its own build tree: once from scratch, then again with
# the tree made (what a teacher's second class costs). Also takes the
# screenshot of report.html that docs/class-report.png shows.
#
#   bench/grader_class_time.sh [WORK_DIR]      (default: a temporary folder)
set -eu
cd "$(dirname "$0")/.."
work=${1:-$(mktemp -d)}
python3 tests/grader/make_class.py "$work/class"
for run in "from scratch" "with the build tree made"; do
    [ "$run" = "from scratch" ] && rm -rf "$work/build-class"
    start=$(date +%s.%N)
    tools/grader-class "$work/class" --out "$work/out" --build "$work/build-class" > "$work/log.txt" 2>&1
    end=$(date +%s.%N)
    printf '%-26s %6.1f s   (%s)\n' "$run" "$(echo "$end - $start" | bc)" "$(tail -2 "$work/log.txt" | head -1 | sed 's/^grader-class: //')"
done
python3 tests/grader/check_class_report.py "$work/out" --class-dir "$work/class" --screenshot "$work/class-report.png"
echo "report: $work/out/report.html, screenshot: $work/class-report.png"
