#!/bin/sh
# Fuzzes the PNG reader and the render program's command line with libFuzzer
# (Clang, with AddressSanitizer and UBSan) for a bounded time each, then merges
# the new inputs it found into fuzz/corpus/, where they stay as regression
# tests (ctest -L fuzz replays them with any compiler). A crash fails the
# script and leaves the crashing input in build-fuzz/.
#
#   tools/fuzz.sh [SECONDS]        (default 60 per target)
set -eu
cd "$(dirname "$0")/.."
seconds="${1:-60}"
command -v clang++ >/dev/null 2>&1 || { echo "fuzz: clang++ is needed (Debian: apt-get install clang)" >&2; exit 1; }

CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRT_FUZZ=ON -DRT_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz --target fuzz-png fuzz-render-args

for target in png render_args; do
    name=$(echo "$target" | tr _ -)
    corpus="fuzz/corpus/$target"
    found="build-fuzz/found-$target"
    rm -rf "$found" && mkdir -p "$found"
    echo "fuzz: $name for $seconds s"
    (cd build-fuzz && "./bin/fuzz-$name" -max_total_time="$seconds" -max_len=4096 -timeout=10 \
        -rss_limit_mb=2048 -print_final_stats=1 "../$found" "../$corpus")
    # Keep only the inputs that add coverage (and stay small).
    "build-fuzz/bin/fuzz-$name" -merge=1 -max_len=4096 "$corpus" "$found" 2>/dev/null
    echo "fuzz: $name done, $(ls "$corpus" | wc -l) inputs in $corpus"
done
