#!/usr/bin/env python3
"""How much faster than the brute-force path can a search structure make a scene?

Counts instructions with valgrind's callgrind (repeatable, unlike times on a
shared machine) for `render-reference SCENE --brute-force` and for the fast
path on one thread, and splits them into the intersect() calls and the
rest. The rest (camera rays, shaders, exposure, PNG) is work both paths
must do for the same image. Even a search that cost nothing, on T threads,
could not beat the brute-force path by more than

    bound = T * brute_total / (shared work of the fast path)

Usage: /usr/bin/python3 bench/search_bound.py [--build build] [--threads 2]
"""
import argparse
import os
import re
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
KERNELS = ("Sphere::intersect", "Plane::intersect", "Box::intersect")
SEARCH = ("Accel::", "Bvh::", "DirectionBuffer::", "nearest_obstacle", "is_nearest", "accel_for")


def profile(binary, scene, extra, tmp):
    out = os.path.join(tmp, "callgrind.out")
    subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out, binary, scene, "--width", "640",
                    "--height", "480", "-o", os.path.join(tmp, "x.png")] + extra,
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    text = subprocess.run(["callgrind_annotate", "--inclusive=no", "--threshold=100", out], check=True,
                          capture_output=True, text=True).stdout
    total = int(re.search(r"([\d,]+) \(100\.0%\)\s+PROGRAM TOTALS", text).group(1).replace(",", ""))
    kernels = search = 0
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+) \(\s*[\d.]+%\)\s+(.*)", line)
        if not m or "PROGRAM TOTALS" in line:
            continue
        count, name = int(m.group(1).replace(",", "")), m.group(2)
        if any(k in name for k in KERNELS):
            kernels += count
        elif any(s in name for s in SEARCH):
            search += count
    return total, kernels, search


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    binary = os.path.join(args.build, "bin", "render-reference")
    print("instructions at 640 x 480 (callgrind), millions; shared = total - intersect - search")
    print("| scene | brute total | brute intersect | fast total | fast intersect | fast search | fast shared |"
          " brute / fast (1 thread) | bound with a free search, %d threads |" % args.threads)
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for scene in ("main", "example5"):
            bt, bk, _ = profile(binary, scene, ["--brute-force"], tmp)
            ft, fk, fs = profile(binary, scene, ["--threads", "1"], tmp)
            shared = ft - fk - fs
            print("| %s | %.0f | %.0f | %.0f | %.0f | %.0f | %.0f | %.1f | %.1f |" % (
                scene, bt / 1e6, bk / 1e6, ft / 1e6, fk / 1e6, fs / 1e6, shared / 1e6, bt / ft,
                args.threads * bt / shared))


if __name__ == "__main__":
    main()
