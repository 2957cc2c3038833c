#!/usr/bin/env python3
"""The teacher's tools with the optional files of sheets 10 to 13.

tools/grader-class and tools/gradescope/write_results.py grade a submission
without cylinder.cpp, cone.cpp or transformed.cpp with the course's stubs,
refuse one without the four files of sheets 3-7, and grader-class's columns
follow the points file (grader/points.json: the seven exercises, 70 points;
grader/points-chapter4.json: thirteen, 130).

    check_optional_files.py REPO
"""
import importlib.machinery
import importlib.util
import io
import json
import sys
import tempfile
from contextlib import redirect_stdout
from pathlib import Path


def load(name, path):
    loader = importlib.machinery.SourceFileLoader(name, str(path))
    spec = importlib.util.spec_from_loader(name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def main(repo):
    failures = []

    def expect(what, condition):
        if not condition:
            failures.append(what)

    sys.path.insert(0, str(repo / "tools"))
    grader_class = load("grader_class", repo / "tools" / "grader-class")
    write_results = load("write_results", repo / "tools" / "gradescope" / "write_results.py")
    four = ("sphere.cpp", "plane.cpp", "box.cpp", "shading.cpp")
    optional = ("cylinder.cpp", "cone.cpp", "transformed.cpp", "glass.cpp", "grid.cpp")

    counted = grader_class.counted_exercises(repo / "grader" / "points.json")
    expect(f"points.json counts {counted}, not 2-10 with 10 points each",
           counted == {n: 10.0 for n in (2, 4, 5, 7, 8, 9, 10)})
    counted = grader_class.counted_exercises(repo / "grader" / "points-chapter4.json")
    expect(f"points-chapter4.json counts {counted}, not all nineteen with 10 points each",
           counted == {n: 10.0 for n in (2, 4, 5, 7, 8, 9, 10, 12, 13, 15, 16, 18, 19, 22, 23, 24, 27, 28, 29)})
    with tempfile.TemporaryDirectory() as temporary:
        # A teacher's file that names only some exercises: the rest keep the course's defaults.
        partial = Path(temporary) / "points.json"
        partial.write_text(json.dumps({"exercises": {"2": {"points": 20}, "12": {"counts": True}, "10": {"counts": False}}}),
                           encoding="utf-8")
        counted = grader_class.counted_exercises(partial)
        expect(f"a partial points file counts {counted}",
               counted == {2: 20.0, 4: 10.0, 5: 10.0, 7: 10.0, 8: 10.0, 9: 10.0, 12: 10.0})

    with tempfile.TemporaryDirectory() as temporary:
        work = Path(temporary)
        student = work / "anna"
        student.mkdir()
        for name in four:
            (student / name).write_text("// " + name + "\n", encoding="utf-8")
        files, reason = grader_class.student_files(student)
        expect(f"grader-class refuses four files: {reason}", files is not None and reason == "")
        if files is not None:
            by_name = {f.name: f for f in files}
            expect("grader-class does not grade all nine files", sorted(by_name) == sorted(four + optional))
            expect("grader-class does not take the student's four files",
                   all(by_name[n].parent == student for n in four))
            expect("grader-class does not take the stubs for the missing files",
                   all(by_name[n].parent == grader_class.STUBS and "TODO(ex" in by_name[n].read_text(encoding="utf-8")
                       for n in optional))
        (student / "box.cpp").unlink()
        files, reason = grader_class.student_files(student)
        expect(f"grader-class grades a student without box.cpp ({reason})", files is None and reason == "missing box.cpp")

        # Gradescope: the stubs in the course's student folder stay where nothing was handed in.
        submission, course, results = work / "submission", work / "course", work / "results.json"
        submission.mkdir(), course.mkdir()
        for name in four + ("cone.cpp",):
            (submission / name).write_text("// handed in: " + name + "\n", encoding="utf-8")
        for name in four + optional:
            (course / name).write_text("// stub: " + name + "\n", encoding="utf-8")
        printed = io.StringIO()
        with redirect_stdout(printed):
            status = write_results.prepare(submission, course, results)
        expect(f"write_results prepare exits {status} for a submission without sheet 10 and 11's files", status == 0)
        expect("write_results does not copy the handed-in files",
               all((course / n).read_text(encoding="utf-8").startswith("// handed in") for n in four + ("cone.cpp",)))
        expect("write_results overwrites a stub that was not handed in",
               all((course / n).read_text(encoding="utf-8").startswith("// stub") for n in ("cylinder.cpp", "transformed.cpp", "glass.cpp", "grid.cpp")))
        expect("write_results does not say which files keep their stubs",
               "cylinder.cpp was not handed in" in printed.getvalue())
        (submission / "plane.cpp").unlink()
        with redirect_stdout(io.StringIO()):
            status = write_results.prepare(submission, course, results)
        data = json.loads(results.read_text(encoding="utf-8"))
        expect("write_results accepts a submission without plane.cpp", status == 1 and "plane.cpp" in data["output"])

    if failures:
        print("\n".join("check_optional_files: " + f for f in failures))
        return 1
    print("check_optional_files: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]).resolve()))
