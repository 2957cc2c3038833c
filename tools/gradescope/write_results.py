#!/usr/bin/env python3
"""run_autograder's helper: the submission's files, and results.json for what stops the grading.

    write_results.py prepare SUBMISSION STUDENT_DIR RESULTS      copy the files; 1 if one of the four of sheets 3-7 is missing
    write_results.py compile_error BUILD_LOG RESULTS             0 points, the compiler's messages shown
    write_results.py grading_error TEXT RESULTS                  0 points, a grading error

Every results.json written here follows Gradescope's format (score, output,
tests) and is valid JSON whatever the compiler printed.
"""
import json
import shutil
import sys
from pathlib import Path

REQUIRED = ("sphere.cpp", "plane.cpp", "box.cpp", "shading.cpp")
# Sheets 10 to 13 (exercises 12-29): a submission without them keeps the
# stubs of STUDENT_DIR, so those exercises score 0 and the rest is graded as usual.
OPTIONAL = ("cylinder.cpp", "cone.cpp", "transformed.cpp", "glass.cpp", "grid.cpp")
FILES = REQUIRED + OPTIONAL


def write(results, output, extra):
    data = {"score": 0, "output": output, "visibility": "visible", "stdout_visibility": "visible",
            "tests": [], "extra_data": extra}
    Path(results).write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")


def prepare(submission, student, results):
    submitted = {p.name: p for p in Path(submission).rglob("*.cpp")}
    missing = [f for f in REQUIRED if f not in submitted]
    extra = sorted(set(submitted) - set(FILES))
    if missing:
        write(results, "Your submission lacks " + ", ".join(missing) + ". Hand in the four files " + ", ".join(REQUIRED) +
              " (the ones in your student/ folder)." + (" These were not used: " + ", ".join(extra) + "." if extra else ""),
              {"grading_error": {"kind": "submission", "text": "missing " + ", ".join(missing)}})
        return 1
    for name in FILES:
        if name in submitted:
            shutil.copyfile(submitted[name], Path(student) / name)
        else:
            print(f"{name} was not handed in: its exercises (sheets 10 to 13) are graded with the unchanged stub.")
    if extra:
        print("These files were not used (only " + ", ".join(FILES) + " are graded): " + ", ".join(extra))
    return 0


def compile_error(log, results):
    lines = [line for line in Path(log).read_text(encoding="utf-8", errors="replace").splitlines()
             if not line.startswith(("[", "ninja:", "FAILED:")) and not (" -c " in line and " -o " in line)]  # not the command lines
    text = "\n".join(lines[:80])[:8000]
    write(results, "Your files do not compile, so nothing could be graded (0 points). The compiler says:\n\n" + text,
          {"grading_error": {"kind": "compile error", "text": text}})
    return 0


def main():
    command, *rest = sys.argv[1:]
    if command == "prepare":
        return prepare(*rest)
    if command == "compile_error":
        return compile_error(*rest)
    if command == "grading_error":
        write(rest[1], "The grading failed: " + rest[0], {"grading_error": {"kind": "grading", "text": rest[0]}})
        return 0
    return 2


if __name__ == "__main__":
    sys.exit(main())
