#!/bin/sh
# First command of the quick start: installs what is missing, configures and
# builds the project in build/, and renders the main scene to build/main.png.
#
#   tools/setup.sh               (from the project folder)
#
# Needs a C++20 compiler and CMake >= 3.25. The libraries come from the
# system's packages: doctest, stb (stb_image_write.h), libpng and
# nlohmann-json (the grader's report files); python3 runs the sheets' tests.
set -eu
cd "$(dirname "$0")/.."

say() { printf '%s\n' "$*"; }
fail() { printf 'setup: %s\n' "$*" >&2; exit 1; }

command -v cmake >/dev/null 2>&1 || fail "cmake is missing. Install CMake 3.25 or newer (Debian/Ubuntu: apt-get install cmake; macOS: brew install cmake)."
command -v c++ >/dev/null 2>&1 || command -v g++ >/dev/null 2>&1 || command -v clang++ >/dev/null 2>&1 ||
    fail "no C++ compiler found. Install g++ (Debian/Ubuntu: apt-get install g++) or Xcode's command line tools (macOS: xcode-select --install)."

# ---- libraries ----------------------------------------------------------------
if command -v dpkg-query >/dev/null 2>&1; then
    missing=""
    # python3 runs the sheets' tests and tools/grader-class; chromium takes the
    # test screenshots of the pages the grader writes.
    for package in doctest-dev libstb-dev libpng-dev nlohmann-json3-dev python3 python3-yaml chromium; do
        dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing="$missing $package"
    done
    if [ -n "$missing" ]; then
        if [ "$(id -u)" = 0 ]; then as_root=""
        elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then as_root="sudo"
        else fail "these packages are missing:$missing
Install them with:   sudo apt-get install$missing
and run tools/setup.sh again."
        fi
        say "setup: installing$missing"
        $as_root env DEBIAN_FRONTEND=noninteractive apt-get update -qq
        # shellcheck disable=SC2086  # $missing is a list of names
        $as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
    fi
elif command -v brew >/dev/null 2>&1; then
    # stb is header-only; where Homebrew has no package for it, vcpkg does (see README.md).
    for package in doctest libpng nlohmann-json; do
        brew list --versions "$package" >/dev/null 2>&1 || { say "setup: brew install $package"; brew install "$package"; }
    done
else
    say "setup: cannot tell how to install packages on this system; make sure doctest, stb and libpng are installed"
    say "       (see README.md, 'Other systems'). Trying to configure anyway."
fi

# ---- configure, build, render -------------------------------------------------
# The student preset (CMakePresets.json): render, the grader and the exercise
# tests, nothing of the developers' (their build is the README's second command).
generator=""
if [ ! -f build/CMakeCache.txt ] && command -v ninja >/dev/null 2>&1; then generator="-G Ninja"; fi
# shellcheck disable=SC2086  # $generator is empty or two words
cmake --preset student $generator
# The first picture as early as possible: render-reference alone builds in
# about a fifth of the time of the rest, so the picture is there while the
# grader still builds.
if [ -d reference ]; then
    cmake --build --preset student --parallel --target render-reference
    build/bin/render-reference main -o build/main.png
else  # a student edition: no teacher's code, but the teacher's pictures
    cp exercises/pictures/main.png build/main.png
fi
say "setup: your first picture is build/main.png; now building render and the grader"
cmake --build --preset student --parallel
say ""
say "setup: done. build/main.png shows the picture you will be able to render yourself."
say "       Your own code renders with: build/bin/render main   (black until you solve the exercises)"
say "       Check exercise 2 with:      build/bin/grader 2      (all exercises as tests: ctest --preset student)"
say "       The developers' test suite: cmake --preset dev && cmake --build --preset dev && ctest --preset dev"
