#!/usr/bin/env bash
# Gradescope: run once when the autograder image is built (as root), in
# /autograder/source (this package's source/ folder). Installs what the
# course needs and builds everything that does not depend on a submission.
set -euo pipefail
cd /autograder/source
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq g++ cmake ninja-build doctest-dev libstb-dev libpng-dev nlohmann-json3-dev python3 python3-pip
# Ubuntu 22.04 has CMake 3.22; the course needs 3.25 or newer.
need="3.25"
have=$(cmake --version | head -1 | sed 's/[^0-9.]*//g')
if [ "$(printf '%s\n%s\n' "$need" "$have" | sort -V | head -1)" != "$need" ]; then
    pip3 install --quiet "cmake>=3.25"
    hash -r
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DRT_BUILD_TESTS=OFF -DRT_BUILD_BENCH=OFF
cmake --build build --target grader grader-worker
# The student's code will run as `nobody`: it may read nothing of the course
# but the programs it runs (the judge copies them for it).
chmod -R o-rwx /autograder/source/reference /autograder/source/grader/references
