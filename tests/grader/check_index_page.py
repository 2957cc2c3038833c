#!/usr/bin/env python3
"""Checks grader-output/index.html as a student sees it.

    check_index_page.py OUTPUT_DIR --expect passed|failed [--screenshot FILE.png]

The page names every code exercise, labels each picture (yours, reference,
difference) with the heat map's scale, every picture it shows exists beside
it, and it loads nothing from elsewhere. With --screenshot, headless Chromium
takes a picture of it (a real one: a PNG of at least 1000 x 1000, not blank).
"""
import argparse
import shutil
import struct
import subprocess
import sys
from html.parser import HTMLParser
from pathlib import Path


class Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.text = [], []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs).get("src", ""))

    def handle_data(self, data):
        self.text.append(data)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder", type=Path)
    parser.add_argument("--expect", choices=("passed", "failed"), required=True)
    parser.add_argument("--screenshot", type=Path)
    args = parser.parse_args()
    index = args.folder / "index.html"
    page = Page()
    page.feed(index.read_text(encoding="utf-8"))
    text = " ".join(page.text)
    for n, function in ((2, "Sphere::intersect"), (4, "Sphere::get_normal"), (5, "diffuse_shader"), (7, "Plane::intersect"),
                        (8, "Box::get_normal"), (9, "reflected_direction"), (10, "reflection_shader")):
        assert f"Exercise {n}: {function}" in text, f"the page has no heading for exercise {n}"
    assert page.images, "the page shows no picture"
    for src in page.images:
        assert "/" not in src and (args.folder / src).is_file(), f"the picture {src} is not beside the page"
    for label in ("yours", "reference", "difference", "difference in levels"):
        assert label in text, f"no label '{label}'"
    summary = "Every exercise checked here passes." if args.expect == "passed" else "Not everything passes yet"
    assert summary in text, f"the page does not say '{summary}'"
    print(f"ok: {index} ({len(page.images)} pictures)")
    if args.screenshot:
        browser = shutil.which("chromium") or shutil.which("chromium-browser")
        assert browser, "chromium is not installed (tools/setup.sh installs it)"
        args.screenshot.unlink(missing_ok=True)
        subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1200,1800",
                        f"--screenshot={args.screenshot}", index.resolve().as_uri()],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120, check=False)
        data = args.screenshot.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n", "the screenshot is no PNG"
        width, height = struct.unpack(">II", data[16:24])
        assert width >= 1000 and height >= 1000 and len(data) > 20000, f"the screenshot looks blank ({width} x {height})"
        print(f"ok: screenshot {args.screenshot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
