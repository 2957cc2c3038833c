#!/usr/bin/env bash
# CI's check of the student edition (run by .ci/run): it is written from this
# checkout, works with its own README's two commands, its stubs score 0, and
# the teacher's four files dropped into its student/ score full points. So
# the edition cannot drift from the master.
#
#   tests/edition/check_edition.sh [WORK_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-$(mktemp -d)}
edition="$work/edition"
tools/make-student-edition "$edition" --force
for gone in reference exercises/en/solutions exercises/de/solutions tests/grader/mutants bench fuzz grader/checks/extra \
        grader/robustness/stress/naive_kernels.h grader/robustness/stress/robust_kernels.h; do
    [ ! -e "$edition/$gone" ] || { echo "edition: $gone must not be in the student edition" >&2; exit 1; }
done
score() { python3 -c "import json, sys; print(json.load(open(sys.argv[1]))['score'])" "$1"; }
(
    cd "$edition"
    # The README's two commands, as a student runs them.
    tools/setup.sh
    # The second command: the nineteen exercises as tests, all failing on the stubs.
    cmake --build --preset student
    if ctest --preset student > "$work/exercises-stubs.txt" 2>&1; then
        echo "edition: the exercise tests pass on the stubs" >&2; exit 1
    fi
    grep -q "0% tests passed, 19 tests failed out of 19" "$work/exercises-stubs.txt" ||
        { cat "$work/exercises-stubs.txt"; echo "edition: not the nineteen exercise tests" >&2; exit 1; }
    # Its own tests (the dev preset, which a student edition has too).
    cmake --preset dev && cmake --build --preset dev && ctest --preset dev
    build/bin/grader --json "$work/stubs.json" > /dev/null || true
    [ "$(score "$work/stubs.json")" = "0.0" ] || { echo "edition: the stubs score $(score "$work/stubs.json"), not 0" >&2; exit 1; }
    for file in sphere plane box shading cylinder cone transformed glass grid; do cp "$OLDPWD/reference/$file.cpp" student/; done
    cmake --build build
    ctest --preset student > "$work/exercises-reference.txt" 2>&1 ||
        { cat "$work/exercises-reference.txt"; echo "edition: an exercise test fails on the teacher's files" >&2; exit 1; }
    build/bin/grader --json "$work/reference.json" > /dev/null
    [ "$(score "$work/reference.json")" = "70.0" ] || { echo "edition: the teacher's files score $(score "$work/reference.json"), not 70" >&2; exit 1; }
    # With sheets 10 to 13 counting (the points file a teacher switches them on with): 190.
    build/bin/grader --points grader/points-chapter4.json --json "$work/reference-chapter4.json" > /dev/null
    [ "$(score "$work/reference-chapter4.json")" = "190.0" ] ||
        { echo "edition: with sheets 10 to 13 the teacher's files score $(score "$work/reference-chapter4.json"), not 190" >&2; exit 1; }
)
echo "edition: ok (stubs 0, the teacher's files 70 of 70, and 190 of 190 with sheets 10 to 13)"
