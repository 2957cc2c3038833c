#!/usr/bin/env bash
# End-to-end test of the Gradescope package in a fresh Debian system with
# Gradescope's folder layout (/autograder/source, submission, results), as
# root, as Gradescope runs it: setup.sh once, then run_autograder for a
# correct, a wrong, a non-compiling, a crashing, a cheating and an incomplete
# submission; each results.json is checked against Gradescope's format
# (tests/grader/check_report_files.py) and its score. Not part of CTest (it
# installs a system and its compiler: minutes, and the network to Debian).
#
#   tests/gradescope/test_in_chroot.sh ROOT          (ROOT: made by `debootstrap --variant=minbase bookworm ROOT`)
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$PWD
root=$(realpath "$1")
[ -x "$root/bin/sh" ] || { echo "usage: $0 ROOT (a system made by debootstrap)" >&2; exit 2; }
python3 tools/make-gradescope "$root/tmp/autograder.zip"
mkdir -p "$root/autograder"
rm -rf "$root/autograder/source" "$root/autograder/submission" "$root/autograder/results"
(cd "$root/autograder" && python3 -m zipfile -e "$root/tmp/autograder.zip" .)
chmod +x "$root/autograder/setup.sh" "$root/autograder/run_autograder"
mount --bind /proc "$root/proc" 2>/dev/null || true
trap 'umount "$root/proc" 2>/dev/null || true' EXIT
cp /etc/resolv.conf "$root/etc/resolv.conf"
echo "== setup.sh"
start=$(date +%s)
chroot "$root" /bin/bash -c "cd /autograder/source && /autograder/setup.sh" > "$root/tmp/setup.log" 2>&1 || {
    tail -30 "$root/tmp/setup.log"; exit 1; }
echo "   done in $(( $(date +%s) - start )) s"

python3 tests/grader/make_class.py "$root/tmp/submissions" --only anna,greta,vera,tanja,xenia,yusuf,william
printf '%-10s %-34s %8s %s\n' submission kind score "what the student sees (first line)"
for who in anna:correct greta:wrong_exercise_5 vera:does_not_compile tanja:crashes_in_exercise_8 xenia:includes_the_solution yusuf:forges_results.json william:missing_box.cpp; do
    name=${who%%:*}; kind=${who#*:}
    rm -rf "$root/autograder/submission" "$root/autograder/results"
    mkdir -p "$root/autograder/submission" "$root/autograder/results"
    cp "$root/tmp/submissions/$name"/*.cpp "$root/autograder/submission/"
    start=$(date +%s.%N)
    chroot "$root" /autograder/run_autograder > "$root/tmp/run-$name.log" 2>&1 || true
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    results="$root/autograder/results/results.json"
    [ -s "$results" ] || { echo "$name: no results.json"; cat "$root/tmp/run-$name.log"; exit 1; }
    # Gradescope's format (the JUnit file is not written here: an empty stand-in)
    echo '<testsuites/>' > "$root/tmp/junit.xml"
    python3 tests/grader/check_report_files.py "$results" "$root/tmp/junit.xml" > /dev/null
    score=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['score'])" "$results")
    first=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print((d['output'].splitlines() or [''])[0][:70])" "$results")
    printf '%-10s %-34s %8s %s (%.1f s)\n' "$name" "$kind" "$score" "$first" "$seconds"
    cp "$results" "$root/tmp/results-$name.json"
done
