#!/usr/bin/python3
"""The whole benchmark: writes bench/results/ (tables, CSV files, plots, machine).

    /usr/bin/python3 bench/run.py [--build build] [--quick] [--skip-pov]

Needs the Release build (cmake --build build), hyperfine, povray and
/usr/bin/time (Debian: apt-get install hyperfine povray time) and matplotlib
(python3-matplotlib) for the plots. Run it on a machine that is otherwise
idle: every ratio it prints compares timings taken one after the other in
this one run.
"""
import argparse
import csv
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RESULTS = os.path.join(HERE, "results")
SCENES = ["example1", "example2", "example3", "example4", "example5", "main"]
SIZES = [(640, 480), (1920, 1440)]
THREADS = 2


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw)


def hyperfine(cmd, runs, warmup=1):
    """Median wall time of the whole process, in seconds (runs that failed are left out)."""
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        run(["hyperfine", "-N", "-i", "--warmup", str(warmup), "--runs", str(runs), "--export-json", out.name, cmd])
        result = json.load(open(out.name))["results"][0]
    times = [t for t, code in zip(result["times"], result.get("exit_codes", [0] * len(result["times"]))) if code == 0]
    if not times:
        raise RuntimeError("every run of '%s' failed" % cmd)
    return statistics.median(times)


def peak_memory_mb(cmd):
    """Maximum resident set size of one (successful) run, from /usr/bin/time -v."""
    for _ in range(5):
        proc = subprocess.run(["/usr/bin/time", "-v"] + cmd, capture_output=True, text=True)
        if proc.returncode == 0:
            kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", proc.stderr).group(1))
            return kb / 1024.0
    raise RuntimeError("'%s' keeps failing: %s" % (" ".join(cmd), proc.stderr[-2000:]))


def povray_cmd(pov, out, w, h):
    return ["povray", "+I" + pov, "+O" + out, "+W%d" % w, "+H%d" % h, "-A", "+WT%d" % THREADS, "-D", "+FN"]


def povray_trace_seconds(cmd, runs, warmup=1):
    """Median of POV-Ray's own trace time (from its statistics), after warm-up runs."""
    times, failures = [], 0
    while len(times) < runs:
        proc = subprocess.run(cmd, capture_output=True, text=True)
        m = re.search(r"Trace Time:.*\(([\d.]+) seconds\)", proc.stdout + proc.stderr)
        if proc.returncode != 0 or not m:
            # POV-Ray 3.7 now and then exits with 1 on this machine; try again.
            failures += 1
            if failures > 5:
                raise RuntimeError("POV-Ray keeps failing: " + (proc.stdout + proc.stderr)[-2000:])
            continue
        if warmup > 0:
            warmup -= 1
            continue
        times.append(float(m.group(1)))
    return statistics.median(times)


def machine(build):
    lines = ["date: " + time.strftime("%Y-%m-%d %H:%M:%S %Z"), "platform: " + platform.platform(), ""]
    lines += [run(["lscpu"]).stdout, ""]
    cache = open(os.path.join(build, "CMakeCache.txt")).read()
    compiler = re.search(r"CMAKE_CXX_COMPILER:\w+=(.*)", cache).group(1)
    lines += ["compiler: " + run([compiler, "--version"]).stdout.splitlines()[0]]
    lines += ["build type: " + re.search(r"CMAKE_BUILD_TYPE:\w+=(.*)", cache).group(1) + " (-O3 -ffp-contract=off)"]
    lines += ["povray: " + (run(["povray", "--version"]).stderr + run(["povray", "--version"]).stdout).strip().splitlines()[-1]]
    lines += ["hyperfine: " + run(["hyperfine", "--version"]).stdout.strip()]
    lines += ["load average before the run: %.2f %.2f %.2f" % os.getloadavg()]
    return "\n".join(lines) + "\n"


def scene_table(bin_dir, runs, skip_pov, tmp):
    render = os.path.join(bin_dir, "render-reference")
    rows = []
    for w, h in SIZES:
        for scene in SCENES:
            out = os.path.join(tmp, scene + ".png")
            ours = [render, scene, "--width", str(w), "--height", str(h), "--threads", str(THREADS), "-o", out]
            brute = [render, scene, "--width", str(w), "--height", str(h), "--brute-force", "-o", out]
            row = {"scene": scene, "width": w, "height": h}
            row["ours_s"] = hyperfine(" ".join(ours), runs)
            row["brute_s"] = hyperfine(" ".join(brute), runs)
            row["ours_mb"] = peak_memory_mb(ours)
            row["brute_mb"] = peak_memory_mb(brute)
            if not skip_pov:
                pov = povray_cmd(os.path.join(HERE, "povray", scene + ".pov"), os.path.join(tmp, scene + "-pov.png"), w, h)
                row["pov_trace_s"] = povray_trace_seconds(pov, runs)
                row["pov_process_s"] = hyperfine(" ".join(pov), runs)
                row["pov_mb"] = peak_memory_mb(pov)
            rows.append(row)
            print("  %(scene)s %(width)dx%(height)d: ours %(ours_s).4f s, brute %(brute_s).4f s" % row
                  + ("" if skip_pov else ", POV-Ray trace %.4f s" % row["pov_trace_s"]), flush=True)
    return rows


def write_table(rows, skip_pov):
    head = "| scene | size | ours (s) | brute force (s) | brute / ours |"
    rule = "|---|---|---:|---:|---:|"
    if not skip_pov:
        head += " POV-Ray trace (s) | POV-Ray process (s) | POV trace / ours |"
        rule += "---:|---:|---:|"
    head += " peak MB ours / brute" + ("" if skip_pov else " / POV") + " |"
    rule += "---:|"
    lines = [head, rule]
    for r in rows:
        line = "| %s | %dx%d | %.4f | %.4f | %.1f |" % (r["scene"], r["width"], r["height"], r["ours_s"], r["brute_s"],
                                                       r["brute_s"] / r["ours_s"])
        if not skip_pov:
            line += " %.4f | %.4f | %.2f |" % (r["pov_trace_s"], r["pov_process_s"], r["pov_trace_s"] / r["ours_s"])
        line += " %.0f / %.0f" % (r["ours_mb"], r["brute_mb"]) + ("" if skip_pov else " / %.0f" % r["pov_mb"]) + " |"
        lines.append(line)
    return "\n".join(lines) + "\n"


def cost_curve(bin_dir, counts, skip_pov, tmp, quick):
    render = os.path.join(bin_dir, "render-reference")
    export = os.path.join(bin_dir, "rt-bench-pov")
    w, h = (640, 480) if quick else (1920, 1440)
    rows = []
    for n in counts:
        out = os.path.join(tmp, "random.png")
        ours = [render, "random", "--count", str(n), "--width", str(w), "--height", str(h), "--threads", str(THREADS), "-o", out]
        row = {"count": n, "width": w, "height": h}
        row["ours_s"] = hyperfine(" ".join(ours), 1 if quick else 3)
        row["ours_mb"] = peak_memory_mb(ours)
        if n <= (30 if quick else 300):
            brute = [render, "random", "--count", str(n), "--width", str(w), "--height", str(h), "--brute-force", "-o", out]
            row["brute_s"] = hyperfine(" ".join(brute), 1, warmup=0)
        if not skip_pov and n <= 100000:
            pov_file = os.path.join(tmp, "random.pov")
            run([export, "random", "--count", str(n), "-o", pov_file])
            pov = povray_cmd(pov_file, os.path.join(tmp, "random-pov.png"), w, h)
            row["pov_trace_s"] = povray_trace_seconds(pov, 1 if quick else 3, warmup=0)
            row["pov_process_s"] = hyperfine(" ".join(pov), 1, warmup=0)
            row["pov_mb"] = peak_memory_mb(pov)
        rows.append(row)
        print("  N = %d: ours %.3f s, %.0f MB" % (n, row["ours_s"], row["ours_mb"]), flush=True)
    return rows


def write_csv(path, rows):
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=keys)
        writer.writeheader()
        writer.writerows(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--quick", action="store_true", help="few runs, small sizes: to try the script")
    parser.add_argument("--skip-pov", action="store_true")
    parser.add_argument("--only", choices=["scenes", "kernels", "tradeoff", "cost", "plots"], action="append")
    args = parser.parse_args()
    bin_dir = os.path.join(args.build, "bin")
    os.makedirs(RESULTS, exist_ok=True)
    runs = 2 if args.quick else 5
    todo = args.only or ["scenes", "kernels", "tradeoff", "cost", "plots"]
    with open(os.path.join(RESULTS, "machine.txt"), "w") as f:
        f.write(machine(args.build))
    with tempfile.TemporaryDirectory() as tmp:
        if "scenes" in todo:
            print("whole scenes (median of %d after a warm-up):" % runs, flush=True)
            rows = scene_table(bin_dir, runs, args.skip_pov, tmp)
            write_csv(os.path.join(RESULTS, "scenes.csv"), rows)
            table = write_table(rows, args.skip_pov)
            open(os.path.join(RESULTS, "scenes.md"), "w").write(table)
            print(table)
        if "kernels" in todo:
            print("kernels (Google Benchmark):", flush=True)
            extra = ["--benchmark_min_time=0.05"] if args.quick else ["--benchmark_repetitions=5",
                                                                       "--benchmark_report_aggregates_only=true"]
            proc = run([os.path.join(bin_dir, "rt-bench-kernels"), "--benchmark_out=" + os.path.join(RESULTS, "kernels.json"),
                        "--benchmark_out_format=json"] + extra)
            open(os.path.join(RESULTS, "kernels.txt"), "w").write(proc.stdout)
            print(proc.stdout)
        if "tradeoff" in todo:
            print("run time against error:", flush=True)
            extra = ["--width", "64", "--truth-spp", "64", "--runs", "1"] if args.quick else []
            subprocess.run([os.path.join(bin_dir, "rt-bench-tradeoff"), "-o", os.path.join(RESULTS, "tradeoff.csv")] + extra,
                           check=True)
        if "cost" in todo:
            print("cost curve:", flush=True)
            counts = [10, 100, 1000] if args.quick else [10, 30, 100, 300, 1000, 3000, 10000, 30000, 100000, 300000, 1000000]
            write_csv(os.path.join(RESULTS, "cost_curve.csv"), cost_curve(bin_dir, counts, args.skip_pov, tmp, args.quick))
    if "plots" in todo:
        subprocess.run([sys.executable, os.path.join(HERE, "plot.py")], check=True)


if __name__ == "__main__":
    main()
