#!/bin/sh
# Measures how far each test fixture's pictures are from the reference
# images, scene by scene: the numbers behind the grader's image tolerance
# (grader/image_compare.cpp). Every fixture renders every graded scene,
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
for program in "$build/bin/grader-reference" "$fixtures"/grader-alternative-* "$fixtures"/grader-mutant-*; do
    name=$(basename "$program")
    for scene in example1 example2 example3 example4 example5 main; do
        if "$program" --internal-child render "$scene" --result "$work/r" --pixels "$work/p" >/dev/null 2>&1 \
            && grep -q '^done' "$work/r"; then
            numbers=$("$diff" "$work/p" "grader/references/$scene.png")
        else
            numbers="(crashed)"
        fi
        # shellcheck disable=SC2086  # the numbers are separate columns
        printf '%-40s %-9s %6s %6s %6s %6s %6s %6s %6s %4s\n' "$name" "$scene" $numbers
    done
done
