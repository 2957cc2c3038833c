"""report.html for tools/grader-class: the teacher's view of a class.

One self-contained page (styles inline, pictures embedded): the class table;
for each exercise its pass rate and the mistakes that were made most often
(which hints the grader gave, how often, to whom), so that the teacher knows
what to explain again; and each student's pictures. Large type, for a
projector. The numbers are those of grades.csv (tests/grader/check_class_report.py
compares them).
"""
import base64
import datetime
import html
import json
import re
from pathlib import Path

SCENES = ("example1", "example2", "example3", "example4", "example5", "main", "cylinder_cone", "affine",
          "glass_sphere", "glass_box", "air_bubble", "grid_chessboard", "grid_random")
TITLES = {2: "Sphere::intersect", 4: "Sphere::get_normal", 5: "diffuse_shader", 7: "Plane::intersect",
          8: "Box::get_normal", 9: "reflected_direction", 10: "reflection_shader", 12: "Cylinder::intersect",
          13: "Cylinder::get_normal", 15: "Cone::intersect", 16: "Cone::get_normal", 18: "Transformed::intersect",
          19: "Transformed::get_normal", 22: "refracted_direction", 23: "reflectance", 24: "refraction_shader",
          27: "cell_of", 28: "fill_grid", 29: "grid_nearest"}

STYLE = """
body { font-family: system-ui, sans-serif; font-size: 20px; margin: 1.5em; color: #222; background: #fff; }
h1 { font-size: 1.8em; margin-bottom: 0.2em; } h2 { margin-top: 1.6em; border-bottom: 2px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: right; }
th { background: #eee; } td.name, th.name, td.status { text-align: left; }
td.full { background: #c8f0c8; } td.part { background: #fde9b6; } td.zero { background: #f6c6c6; }
td.status { font-size: 0.8em; max-width: 22em; }
.meta { color: #555; font-size: 0.85em; }
.mistake { margin: 0.3em 0 0.8em 0; } .count { font-weight: bold; }
.who { color: #555; font-size: 0.85em; }
.student { margin-top: 1.2em; } .strip { margin: 0.3em 0; }
.strip img { max-width: 100%; image-rendering: pixelated; border: 1px solid #999; }
pre { background: #f4f4f4; padding: 0.6em; font-size: 0.75em; overflow-x: auto; }
"""


def version(repo):
    text = (Path(repo) / "CMakeLists.txt").read_text(encoding="utf-8")
    found = re.search(r"project\(\w+ VERSION ([0-9.]+)", text)
    return found.group(1) if found else "?"


def esc(text):
    return html.escape(str(text), quote=True)


def points(x):
    """Points as the class table and grades.csv show them: at most two decimals."""
    return f"{round(x, 2):g}"


def cell_class(value, full):
    return "full" if value >= full - 1e-9 else "zero" if value <= 1e-9 else "part"


def embedded(path):
    data = base64.b64encode(path.read_bytes()).decode("ascii")
    return f"data:image/png;base64,{data}"


def hint_text(output):
    """The hint line of a test's output (what the student read)."""
    for line in output.splitlines():
        line = line.strip()
        if line.startswith("Hint:") or line.startswith("Tipp:"):
            return line.split(":", 1)[1].strip()
    return ""


def exercise_tests(out, rows):
    """(student, exercise number, test) for every exercise's test in the students' results.json, each file read once."""
    found = []
    for row in rows:
        results = out / row["student"] / "results.json"
        if not results.exists():
            continue
        for test in json.loads(results.read_text(encoding="utf-8")).get("tests", []):
            tag = test.get("tags", [""])[0]
            if tag.startswith("ex"):
                found.append((row["student"], int(tag[2:]), test))
    return found


def mistakes(tests, exercises):
    """For each exercise that counts: hint key -> (text, students who got it)."""
    found = {n: {} for n in exercises}
    for student, number, test in tests:
        if test.get("status") != "failed" or number not in found:
            continue  # passed, or an exercise that does not count for this class
        extra = test.get("extra_data", {})
        key = extra.get("hint", "")
        if not key or extra.get("outcome") == "blocked" or extra.get("not_implemented"):
            continue  # a stub is no mistake: counted as "not started" instead
        text, who = found[number].setdefault(key, [hint_text(test.get("output", "")), set()])
        who.add(student)
        if not text:
            found[number][key][0] = hint_text(test.get("output", ""))
    return found


def not_implemented(tests, exercises):
    """For each exercise that counts: the students whose function is still the stub."""
    found = {n: set() for n in exercises}
    for student, number, test in tests:
        if test.get("extra_data", {}).get("not_implemented") and number in found:
            found[number].add(student)
    return found


def write_report(out, rows, seed, repo, exercises):
    """exercises: the exercises that count, in order, each with its points (the points file's)."""
    out = Path(out)
    most = sum(exercises.values())
    graded = [r for r in rows if r["status"] == "graded" or not r["status"].startswith(("missing", "compile", "grading"))]
    parts = [f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Class report</title>"
             f"<style>{STYLE}</style></head><body>"]
    parts.append("<h1>Class report: the raytracing course</h1>")
    parts.append(f"<p class=\"meta\">{len(rows)} students, graded {datetime.date.today().isoformat()} with grader "
                 f"{esc(version(repo))}; random checks with seed {seed} for everyone.</p>")

    # ---- the class table ----
    parts.append("<h2>The class</h2><table id=\"grades\"><tr><th class=\"name\">student</th>")
    parts += [f"<th title=\"{esc(TITLES[n])}\">{n}</th>" for n in exercises]
    parts.append("<th>total</th><th class=\"name\">status</th></tr>")
    for row in rows:
        parts.append(f"<tr><td class=\"name\"><a href=\"#student-{esc(row['student'])}\">{esc(row['student'])}</a></td>")
        for n in exercises:
            value = row[f"ex{n:02d}"]
            parts.append(f"<td class=\"{cell_class(value, exercises[n])}\" data-exercise=\"{n}\">{points(value)}</td>")
        parts.append(f"<td class=\"{cell_class(row['total'], most)}\" data-total=\"1\">{points(row['total'])}</td>"
                     f"<td class=\"status\">{esc(row['status'])}</td></tr>")
    parts.append("</table>")

    # ---- per exercise: pass rate and the most frequent mistakes ----
    tests = exercise_tests(out, rows)
    found = mistakes(tests, exercises)
    not_started = not_implemented(tests, exercises)
    parts.append("<h2>What to explain again</h2>")
    for n in exercises:
        full = sum(1 for r in graded if r[f"ex{n:02d}"] >= exercises[n] - 1e-9)
        rate = 100.0 * full / len(graded) if graded else 0.0
        parts.append(f"<h3>Exercise {n}: {esc(TITLES[n])}</h3>"
                     f"<p>Full points: <span class=\"count\">{full} of {len(graded)}</span> ({rate:.0f} %)"
                     + (f"; not started by {len(not_started[n])}: {esc(', '.join(sorted(not_started[n])))}" if not_started[n] else "")
                     + ".</p>")
        common = sorted(found[n].items(), key=lambda item: (-len(item[1][1]), item[0]))[:5]
        if not common:
            parts.append("<p class=\"who\">No hints given.</p>")
        for key, (text, who) in common:
            parts.append(f"<div class=\"mistake\"><span class=\"count\">{len(who)}×</span> {esc(text or key)}"
                         f"<br><span class=\"who\">{esc(', '.join(sorted(who)))} · {esc(key)}</span></div>")

    # ---- each student ----
    parts.append("<h2>The students</h2>")
    for row in rows:
        name = row["student"]
        folder = out / name
        parts.append(f"<div class=\"student\" id=\"student-{esc(name)}\"><h3>{esc(name)}: {points(row['total'])} of {points(most)}</h3>"
                     f"<p class=\"who\">{esc(row['status'])}</p>")
        compiler = folder / "compiler.txt"
        if compiler.exists():
            parts.append(f"<pre>{esc(compiler.read_text(encoding='utf-8', errors='replace'))}</pre>")
        for scene in SCENES:
            strip = folder / "pictures" / f"{scene}-strip.png"
            if strip.exists():
                parts.append(f"<div class=\"strip\"><div class=\"who\">{scene}: theirs | reference | difference</div>"
                             f"<img alt=\"{esc(name)}: {scene}\" src=\"{embedded(strip)}\"></div>")
        parts.append("</div>")
    parts.append("</body></html>\n")
    temporary = out / "report.html.tmp"
    temporary.write_text("".join(parts), encoding="utf-8")
    temporary.replace(out / "report.html")
