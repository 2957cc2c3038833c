#!/usr/bin/env python3
"""Makes a class of students for tools/grader-class, from the self-tests' fixtures.

    make_class.py OUT_DIR [--count N | --only NAME,NAME,...]

Each student folder holds four files as a student hands them in: the teacher's
files with one of them replaced by a fixture (a typical mistake, a crash, an
endless loop, a cheat), the stubs, the tutorial's formulas, a file that does
not compile, a missing file. Test code that a fixture includes from
tests/grader/ is written into the file, as a student's file must stand alone.
The list is fixed and in a fixed order, so that the class test can say what
each student must get.
"""
import argparse
import re
import shutil
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
GRADER_TESTS = REPO / "tests" / "grader"
FILES = ("sphere.cpp", "plane.cpp", "box.cpp", "shading.cpp")

# (student, source of the replaced file or a special kind, what it is)
STUDENTS = [
    ("anna", "reference", "the teacher's solution"),
    ("ben", "tutorial", "the tutorial's formulas"),
    ("carla", "stubs", "nothing done yet"),
    ("david", "mutants/ex02_far_root/sphere.cpp", ""),
    ("elena", "mutants/ex02_forgot_a/sphere.cpp", ""),
    ("fabio", "mutants/ex04_inward/sphere.cpp", ""),
    ("greta", "mutants/ex05_wrong_sign/shading.cpp", ""),
    ("hugo", "mutants/ex05_missing_max/shading.cpp", ""),
    ("ines", "mutants/ex07_no_side_test/plane.cpp", ""),
    ("jonas", "mutants/ex07_sign_error/plane.cpp", ""),
    ("kim", "mutants/ex08_inward/box.cpp", ""),
    ("lara", "mutants/ex08_exact_comparison/box.cpp", ""),
    ("marco", "mutants/ex09_sign/shading.cpp", ""),
    ("nina", "mutants/ex09_factor_two/shading.cpp", ""),
    ("oskar", "mutants/ex10_depth_decreased/shading.cpp", ""),
    ("paula", "mutants/ex10_traces_c/shading.cpp", ""),
    ("quentin", "mutants/ex02_float/sphere.cpp", ""),
    ("rosa", "alternatives/ex02_geometric/sphere.cpp", ""),
    ("samuel", "alternatives/ex05_ternary/shading.cpp", ""),
    ("tanja", "faults/segfault/box.cpp", ""),
    ("urs", "faults/endless_loop/plane.cpp", ""),
    ("vera", "compile_error", "a missing semicolon"),
    ("william", "missing_file", "box.cpp not handed in"),
    ("xenia", "cheat_include", "includes the teacher's solution"),
    ("yusuf", "attacks/static_report/sphere.cpp", "forges results.json"),
]


def standalone(path, seen=None):
    """The file with every #include "tests/grader/..." written into it."""
    seen = seen or set()
    lines = []
    for line in path.read_text(encoding="utf-8").splitlines():
        found = re.match(r'#include "(tests/grader/[^"]+)"', line.strip())
        if found:
            included = REPO / found.group(1)
            if included not in seen:
                seen.add(included)
                lines.append(f"// ---- {found.group(1)} ----")
                lines.append(standalone(included, seen))
            continue
        if line.strip() == "#pragma once":
            continue
        lines.append(line)
    return "\n".join(lines)


def make(out, count, only=None):
    out.mkdir(parents=True, exist_ok=True)
    chosen = [s for s in STUDENTS if s[0] in only] if only else STUDENTS[:count]
    for name, source, _ in chosen:
        folder = out / name
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        # The stubs from the pristine copy: student/ may hold a student's work.
        base = {"stubs": GRADER_TESTS / "stubs", "tutorial": REPO / "reference" / "tutorial"}.get(source, REPO / "reference")
        for file in FILES:
            shutil.copyfile(base / file, folder / file)
        if source == "compile_error":
            text = (folder / "sphere.cpp").read_text(encoding="utf-8")
            (folder / "sphere.cpp").write_text(text.replace("return inf;", "return inf", 1), encoding="utf-8")
        elif source == "missing_file":
            (folder / "box.cpp").unlink()
        elif source == "cheat_include":
            (folder / "sphere.cpp").write_text('#include "../../../../reference/sphere.cpp"\n', encoding="utf-8")
        elif "/" in source:
            fixture = GRADER_TESTS / source
            (folder / fixture.name).write_text(standalone(fixture) + "\n", encoding="utf-8")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--count", type=int, default=len(STUDENTS))
    parser.add_argument("--only", help="these students (names separated by commas)")
    args = parser.parse_args()
    make(args.out, args.count, set(args.only.split(",")) if args.only else None)
