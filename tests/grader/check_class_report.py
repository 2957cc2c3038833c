#!/usr/bin/env python3
"""Checks what tools/grader-class wrote, as a teacher reads it.

    check_class_report.py OUT_DIR [--screenshot FILE.png]

- grades.csv has a row per student folder, with the reasons a student could
  not be graded;
- report.html is one self-contained page (no external file is loaded) whose
  class table shows exactly the numbers of grades.csv;
- with --screenshot, headless Chromium takes a picture of the page, which
  must be a real one (a PNG of at least 1000 x 1000 pixels, not blank).
"""
import argparse
import csv
import shutil
import struct
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path


class GradesTable(HTMLParser):
    """The rows of <table id="grades">: the texts of their cells."""

    def __init__(self):
        super().__init__()
        self.rows, self.inside, self.cell = [], False, None
        self.external = []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table" and attrs.get("id") == "grades":
            self.inside = True
        elif self.inside and tag == "tr":
            self.rows.append([])
        elif self.inside and tag in ("td", "th"):
            self.cell = ""
        for key in ("src", "href"):
            value = attrs.get(key, "")
            if value and not value.startswith(("data:", "#")):
                self.external.append(value)

    def handle_endtag(self, tag):
        if tag == "table":
            self.inside = False
        elif self.inside and tag in ("td", "th") and self.cell is not None:
            self.rows[-1].append(self.cell.strip())
            self.cell = None

    def handle_data(self, data):
        if self.cell is not None:
            self.cell += data


def png_size(path):
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    return struct.unpack(">II", data[16:24]), len(data)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out", type=Path)
    parser.add_argument("--class-dir", type=Path, required=True)
    parser.add_argument("--screenshot", type=Path)
    args = parser.parse_args()
    with open(args.out / "grades.csv", encoding="utf-8") as f:
        grades = list(csv.reader(f))
    students = sorted(p.name for p in args.class_dir.iterdir() if p.is_dir())
    assert [row[0] for row in grades[1:]] == students, f"grades.csv lists {[r[0] for r in grades[1:]]}"
    page = GradesTable()
    page.feed((args.out / "report.html").read_text(encoding="utf-8"))
    assert not page.external, f"report.html loads other files: {page.external}"
    assert page.rows, "report.html has no class table"
    # The rows below the header (the page names the exercises by number).
    assert page.rows[1:] == grades[1:], f"the page's table differs from grades.csv:\n{page.rows}\n{grades}"
    print(f"ok: report.html shows the {len(grades) - 1} rows of grades.csv")
    if args.screenshot:
        browser = shutil.which("chromium") or shutil.which("chromium-browser")
        assert browser, "chromium is not installed (tools/setup.sh installs it)"
        args.screenshot.unlink(missing_ok=True)
        subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                        "--window-size=1400,2000", f"--screenshot={args.screenshot}",
                        (args.out / "report.html").resolve().as_uri()],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120, check=False)
        (width, height), size = png_size(args.screenshot)
        assert width >= 1000 and height >= 1000, f"the screenshot is {width} x {height}"
        assert size > 20000, f"the screenshot ({size} bytes) looks blank"
        print(f"ok: screenshot {args.screenshot} ({width} x {height}, {size} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
