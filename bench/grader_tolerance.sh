#!/bin/sh
# Measures how far each test fixture's pictures are from the reference
# images, scene by scene: the numbers behind the grader's image tolerance
# (grader/images/image_compare.cpp). Every fixture renders every graded scene,
# also those its exercise is not compared on, so that the table shows what
# a wrong solution does to a picture even where the unit checks catch it.
#
#   bench/grader_tolerance.sh [BUILD_DIR]      (default: build)
#
# Columns: pixels differing by more than 0, 1, 2, 4, 8, 16, 64 levels, and the
# largest difference (of 255); 76 800 pixels per picture.
set -eu
cd "$(dirname "$0")/.."
build=${1:-build}
fixtures="$build/grader-fixtures"
diff="$build/bin/grader-image-diff"
[ -x "$diff" ] || diff="$build/tests/grader/grader-image-diff"
[ -x "$diff" ] || { echo "build the tests first: cmake --build $build" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

printf '%-40s %-9s %6s %6s %6s %6s %6s %6s %6s %4s\n' fixture scene ">0" ">1" ">2" ">4" ">8" ">16" ">64" max
# The workers render as they do for the grader: the answer on descriptor 4
# is a frame (4 bytes of length, then grader/worker/render_answer.cpp's 89
# bytes of counts, then the raw pixels).
for program in "$build/bin/grader-worker-reference" "$fixtures"/worker-alternative-* "$fixtures"/worker-mutant-*; do
    case "$program" in *-swap-*) continue ;; esac
    name=$(basename "$program")
    for scene in example1 example2 example3 example4 example5 main; do
        if "$program" render "$scene" 3</dev/null 4>"$work/answer" >/dev/null 2>&1 \
            && [ "$(od -An -tu1 -j4 -N1 "$work/answer" | tr -d ' ')" = 0 ]; then
            tail -c +94 "$work/answer" > "$work/p"
            numbers=$("$diff" "$work/p" "grader/references/$scene.png")
        else
            numbers="(crashed)"
        fi
        # shellcheck disable=SC2086  # the numbers are separate columns
        printf '%-40s %-9s %6s %6s %6s %6s %6s %6s %6s %4s\n' "$name" "$scene" $numbers
    done
done
