#!/usr/bin/env python3
"""Checks the sheet checker itself: each broken copy of the sheets must fail,
with a message that names the problem, and the unchanged copy must pass.

    python3 tests/sheets/test_checker.py [--repo DIR]

Works on a copy of the folders the checker reads, in a temporary folder.
"""

import argparse
import contextlib
import importlib.util
import io
import shutil
import sys
import tempfile
from pathlib import Path

COPIED = ["CMakeLists.txt", "core", "student", "reference", "tools", "grader", "exercises", "tests/sheets",
          "tests/grader/stubs"]

# (what is broken, file, text to replace ("" writes the file anew, None deletes it), replacement, expected message)
MUTANTS = [
    ("a German sheet is missing", "exercises/de/06-quader.md", None, None, "sheet 06 is missing in exercises/de/"),
    ("an exercise is renumbered", "exercises/de/04-licht.md", "## Aufgabe 5", "## Aufgabe 6",
     "differ from the English sheet's [3, 4, 5]"),
    ("an exercise is missing", "exercises/en/06-box.md", "## Exercise 8", "## Exercise", "exercise 8 appears 0 times"),
    ("a figure is misspelt", "exercises/en/03-sphere.md", "../figures/sphere.svg", "../figures/spheres.svg",
     "'../figures/spheres.svg' does not exist"),
    ("the grader is asked about a theory exercise", "exercises/en/05-plane.md", "build/bin/grader 7",
     "build/bin/grader 6", "exercise 6 is a pen-and-paper exercise"),
    ("the grader is asked about exercise 31", "exercises/de/07-spiegel.md", "build/bin/grader 10",
     "build/bin/grader 31", "there is no exercise 31 (the exercises are 1-30)"),
    ("the grader is asked about the theory exercise 14", "exercises/en/10-cylinder-cone.md",
     "build/bin/grader 15", "build/bin/grader 14", "exercise 14 is a pen-and-paper exercise"),
    ("a theory exercise of sheet 10 is missing", "exercises/en/10-cylinder-cone.md", "## Exercise 11",
     "## Exercise", "exercise 11 appears 0 times"),
    ("the last code exercise is missing (the stubs still have it)", "exercises/en/10-cylinder-cone.md",
     "## Exercise 16", "## Exercise", "exercise 16 appears 0 times"),
    ("one language numbers an exercise beyond the course", "exercises/de/10-zylinder-kegel.md",
     "## Aufgabe 14", "## Aufgabe 31", "there is no exercise 31 in the course (1-30)"),
    ("the grader is asked about the theory exercise 17", "exercises/en/11-affine-maps.md",
     "build/bin/grader 18", "build/bin/grader 17", "exercise 17 is a pen-and-paper exercise"),
    ("the last theory exercise of sheet 11 is missing", "exercises/de/11-affine-abbildungen.md",
     "## Aufgabe 20", "## Aufgabe", "differ from the English sheet's [17, 18, 19, 20]"),
    ("a file that does not exist", "exercises/en/06-box.md", "`student/box.cpp`, **function:**",
     "`student/boxes.cpp`, **function:**", "'student/boxes.cpp' does not exist"),
    ("a function that does not exist", "exercises/en/08-extensions.md", "`nearest_obstacle` in",
     "`nearest_obstacles(scene)` in", "'nearest_obstacles' is not a function"),
    ("a wrong signature", "exercises/de/03-kugel.md", "double Sphere::intersect(const Vec3& v, const Vec3& w) const\n",
     "double Sphere::intersect(Vec3 v, Vec3 w) const\n", "does not name the exact signature"),
    ("an sz in German", "exercises/de/05-ebene.md", "grosse Ebene", "gro\u00dfe Ebene", "never '\u00df'"),
    ("the scene file changed", "exercises/scenes/my_first_scene.cpp", "{-4.0, -6.0, 8.0}", "{-4.0, -6.0, 9.0}",
     "differs from the file exercises/scenes/my_first_scene.cpp"),
    ("an unknown scene", "exercises/en/04-light.md", "build/bin/render example2", "build/bin/render example22",
     "no scene 'example22'"),
    ("an unknown option", "exercises/en/02-getting-started.md", "build/bin/render --list", "build/bin/render --lsit",
     "unknown option '--lsit'"),
    ("an anchor without heading", "exercises/en/01-introduction.md", "[Index](../README.md)",
     "[Index](../README.md#no-such-heading)", "no heading for the anchor"),
    ("a student sheet links to solutions", "exercises/en/01-introduction.md", "[Index](../README.md)",
     "[Index](solutions/03-sphere-solutions.md)", "links to the solutions"),
    ("a solutions file is missing", "exercises/de/solutions/06-quader-loesungen.md", None, None, "no solutions file"),
    ("the stub's signature changed", "tests/grader/stubs/plane.cpp",
     "double Plane::intersect(const Vec3& v, const Vec3& w) const {",
     "double Plane::intersect(const Vec3& origin, const Vec3& w) const {", "does not name the exact signature"),
    ("the grader folder is gone", "grader", None, None, "there is no grader/ folder"),
    ("the grader's CMake file has no grader", "grader/CMakeLists.txt", "", "add_executable(grader-reference main.cpp)\n",
     "declares no program 'grader'"),
    ("an unknown grader option", "exercises/en/02-getting-started.md", "build/bin/grader 2 -v",
     "build/bin/grader 2 --verbsoe", "unknown grader argument '--verbsoe'"),
    ("a German sheet says Sie", "exercises/de/05-ebene.md", "Verwende deine Bedingungen",
     "Verwenden Sie Ihre Bedingungen", "'Sie' inside a sentence: the German sheets say 'du'"),
    ("a German sheet says Ihnen", "exercises/de/02-erste-schritte.md", "dir deine Lehrperson gibt",
     "Ihnen Ihre Lehrperson gibt", "'Ihnen' inside a sentence"),
    ("a capitalised Deine inside a sentence", "exercises/de/03-kugel.md", "Setze deine Antwort",
     "Setze Deine Antwort", "'Deine' inside a sentence: write it in lower case"),
]


def copy_repo(repo, target):
    for item in COPIED:
        source = repo / item
        if source.is_dir():
            shutil.copytree(source, target / item, ignore=shutil.ignore_patterns("__pycache__"))
        elif source.exists():
            (target / item).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / item)


def run_checker(copy):
    """Runs the copy's checker in this process (a new interpreter per run would cost more than the check)."""
    spec = importlib.util.spec_from_file_location("check_sheets", copy / "tests" / "sheets" / "check_sheets.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    output = io.StringIO()
    with contextlib.redirect_stdout(output), contextlib.redirect_stderr(output):
        code = module.main(["check_sheets.py", "--repo", str(copy)])
    return code, output.getvalue()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repo", default=Path(__file__).resolve().parents[2], type=Path)
    repo = parser.parse_args(argv[1:]).repo.resolve()
    failures = []
    with tempfile.TemporaryDirectory() as temp:
        pristine = Path(temp) / "pristine"
        copy_repo(repo, pristine)
        code, output = run_checker(pristine)
        if code != 0:
            failures.append(f"the unchanged sheets do not pass:\n{output}")
        for index, (what, file, old, new, expected) in enumerate(MUTANTS):
            copy = Path(temp) / f"mutant{index}"
            shutil.copytree(pristine, copy)
            path = copy / file
            if old is None:
                shutil.rmtree(path) if path.is_dir() else path.unlink()
            elif old == "":
                path.write_text(new, encoding="utf-8")
            else:
                text = path.read_text(encoding="utf-8")
                if old not in text:
                    failures.append(f"{what}: the text to break is no longer in {file}: {old!r}")
                    continue
                path.write_text(text.replace(old, new, 1), encoding="utf-8")
            code, output = run_checker(copy)
            if code == 0:
                failures.append(f"{what}: the checker passed a broken sheet")
            elif expected not in output:
                failures.append(f"{what}: the checker failed, but without saying {expected!r}:\n{output}")
            shutil.rmtree(copy)
    if failures:
        print(f"{len(failures)} of {len(MUTANTS) + 1} checks of the checker failed:")
        for f in failures:
            print(f"  {f}")
        return 1
    print(f"the checker passes the sheets and catches all {len(MUTANTS)} broken copies")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
