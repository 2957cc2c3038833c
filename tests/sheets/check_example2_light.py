#!/usr/bin/env python3
"""Checks what sheet 4 says about example2 against a render of it.

    python3 tests/sheets/check_example2_light.py --render build/bin/render-reference

Sheet 4 (exercises/en/04-light.md, exercises/de/04-licht.md) says that the lit
part of the sphere in example2 reaches below the centre of the disc the camera
sees, and its solutions give the boundary from cos(gamma) = r / |L - m|. This
script renders example1 (the same sphere and camera, flat red: it shows the
whole disc) and example2 (the lit part only; the rest is as black as the
background) with the given program and checks, in the pictures:

  - the lowest lit pixel of example2 lies below the centre of the disc;
  - the lit part reaches the top of the disc;
  - the lowest lit row is where the solutions' formula puts the boundary,
    to within two rows (a pixel whose light rounds to 0 stays black).

Standard library only: the PNG files (8-bit RGB) are read with zlib and struct.
The pictures go into a temporary folder that is removed afterwards. Before it
renders, the script checks itself: its PNG reader must undo all five PNG row
filters, and the judgement must reject a picture lit only down to the centre.
"""

import argparse
import math
import struct
import subprocess
import sys
import tempfile
import zlib
from pathlib import Path

WIDTH, HEIGHT = 640, 480  # the size the course renders and the grader compares

# The numbers of exercises/scenes/example1.cpp and example2.cpp, as sheets 3 and 4 state them.
CAMERA, LOOK_AT, ANGLE = (-1.0, 0.0, 1.0), (0.0, 0.0, 1.0), 0.25 * math.pi
CENTRE, RADIUS = (5.0, 0.0, 1.0), 1.0
LAMP = (0.0, 0.0, 10.0)


def read_png(path):
    """(width, height, rows) of an 8-bit RGB PNG; each row is bytes, 3 per pixel."""
    data = Path(path).read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path} is not a PNG file")
    pos, compressed, header = 8, [], None
    while pos + 8 <= len(data):
        size, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + size]
        pos += 12 + size  # length, type, data, CRC
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            compressed.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError(f"{path}: no IHDR chunk")
    width, height, depth, colour, _, _, interlace = header
    if (depth, colour, interlace) != (8, 2, 0):
        raise ValueError(f"{path}: expected 8-bit RGB without interlacing, got depth {depth}, "
                         f"colour type {colour}, interlace {interlace}")
    raw = zlib.decompress(b"".join(compressed))
    stride, bpp = 3 * width, 3
    if len(raw) != height * (stride + 1):
        raise ValueError(f"{path}: {len(raw)} bytes of pixel data, expected {height * (stride + 1)}")
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - bpp] if i >= bpp else 0
            up = previous[i]
            up_left = previous[i - bpp] if i >= bpp else 0
            if kind == 0:
                continue
            if kind == 1:
                guess = left
            elif kind == 2:
                guess = up
            elif kind == 3:
                guess = (left + up) // 2
            elif kind == 4:  # Paeth
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                guess = left if pa <= pb and pa <= pc else (up if pb <= pc else up_left)
            else:
                raise ValueError(f"{path}: unknown filter {kind} in row {y}")
            line[i] = (line[i] + guess) & 0xFF
        rows.append(bytes(line))
        previous = line
    return width, height, rows


def rows_with(rows, width, test):
    """The rows that hold at least one pixel (r, g, b) for which test is true."""
    return [y for y, row in enumerate(rows)
            if any(test(row[3 * x], row[3 * x + 1], row[3 * x + 2]) for x in range(width))]


def predicted_lowest_row():
    """The image row of the lowest point of the terminator the camera sees.

    The terminator is the circle of points whose tangent plane passes through
    the lamp: at the angle gamma from the direction m -> L, cos(gamma) = r/|L - m|.
    In the plane y = 0 (the camera's, by symmetry its lowest visible point) the
    direction m -> L is tilted from the vertical towards the camera (-x); the
    boundary on the camera's side lies gamma further round. The camera model
    is the one of sheet 1: pixel size s = 2 tan(angle/2) / width, looking along +x."""
    to_lamp = [LAMP[k] - CENTRE[k] for k in range(3)]
    distance = math.sqrt(sum(c * c for c in to_lamp))
    gamma = math.acos(RADIUS / distance)
    tilt = math.atan2(-to_lamp[0], to_lamp[2])  # from +z towards -x
    a = tilt + gamma
    point = (CENTRE[0] - RADIUS * math.sin(a), 0.0, CENTRE[2] + RADIUS * math.cos(a))
    ahead = point[0] - CAMERA[0]
    below = CAMERA[2] - point[2]
    s = 2.0 * math.tan(ANGLE / 2.0) / WIDTH
    return (HEIGHT - 1) / 2.0 + below / ahead / s, math.degrees(gamma), CENTRE[2] - point[2]


def write_png(path, width, height, pixel):
    """An 8-bit RGB PNG of pixel(x, y) -> (r, g, b); row y uses the filter y % 5,
    so that reading it back exercises every filter of the format."""
    raw, previous = bytearray(), bytes(3 * width)
    for y in range(height):
        line = bytes(c for x in range(width) for c in pixel(x, y))
        kind = y % 5
        out = bytearray([kind])
        for i, value in enumerate(line):
            left = line[i - 3] if i >= 3 else 0
            up, up_left = previous[i], (previous[i - 3] if i >= 3 else 0)
            if kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                guess = left if pa <= pb and pa <= pc else (up if pb <= pc else up_left)
            else:
                guess = (0, left, up, (left + up) // 2)[kind]
            out.append((value - guess) & 0xFF)
        raw += out
        previous = line

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw)))
                           + chunk(b"IEND", b""))


def judge(disc_rows, lit_rows, width):
    """(problems, lines of the report) for the rows of example1 and example2."""
    disc = rows_with(disc_rows, width, lambda r, g, b: r > 0)
    lit = rows_with(lit_rows, width, lambda r, g, b: r > 0 or g > 0 or b > 0)
    if not disc or not lit:
        return [f"no disc in {'example1' if not disc else 'example2'}: is the render program the reference?"], []
    top, bottom = disc[0], disc[-1]
    centre = (top + bottom) / 2.0
    radius = (bottom - top + 1) / 2.0
    lowest, highest = lit[-1], lit[0]
    predicted, gamma, drop = predicted_lowest_row()
    report = [
        f"example1: the disc covers rows {top} to {bottom}: centre row {centre:g}, radius {radius:g} pixels",
        f"example2: lit rows {highest} to {lowest}: the lowest lit pixel is {lowest - centre:g} rows "
        f"({100.0 * (lowest - centre) / radius:.0f} % of the radius) below the centre",
        f"formula: gamma = {gamma:.1f} degrees; the boundary's lowest visible point is {drop:.2f} r below "
        f"the sphere's centre, in row {predicted:.1f}"]
    problems = []
    if not lowest > centre:
        problems.append(f"the lowest lit pixel (row {lowest}) is not below the centre of the disc (row {centre:g}), "
                        "but sheet 4 says the lit part reaches below it")
    if highest != top:
        problems.append(f"the lit part starts at row {highest}, not at the top of the disc (row {top})")
    if abs(lowest - predicted) > 2.0:
        problems.append(f"the lowest lit row {lowest} is not where the solutions' formula puts it "
                        f"(row {predicted:.1f}, to within 2 rows)")
    return problems, report


def self_test(folder):
    """Problems of this script itself: the PNG reader, and a judgement that passes a wrong picture."""
    problems = []
    colour = lambda x, y: ((7 * x + 3 * y) % 256, (x * y) % 256, (255 - 5 * x) % 256)
    path = Path(folder) / "filters.png"
    write_png(path, 13, 10, colour)
    width, height, rows = read_png(path)
    if (width, height) != (13, 10) or any(tuple(rows[y][3 * x:3 * x + 3]) != colour(x, y)
                                          for y in range(10) for x in range(13)):
        problems.append("the PNG reader does not give back the pixels of a PNG that uses all five filters")
    # A disc around the centre of the picture, lit only down to its centre (the old, wrong statement).
    cx, cy, r = (WIDTH - 1) / 2.0, (HEIGHT - 1) / 2.0, 131.0
    inside = lambda x, y: (x - cx) ** 2 + (y - cy) ** 2 <= r * r
    disc = [bytes(c for x in range(WIDTH) for c in ((255, 0, 0) if inside(x, y) else (0, 0, 0)))
            for y in range(HEIGHT)]
    upper = [row if y < cy else bytes(3 * WIDTH) for y, row in enumerate(disc)]
    found, _ = judge(disc, upper, WIDTH)
    if not any("not below the centre" in p for p in found):
        problems.append("the judgement passes a disc that is lit only down to its centre")
    return problems


def render(program, scene, folder):
    out = Path(folder) / f"{scene}.png"
    run = subprocess.run([program, scene, "-o", str(out), "--width", str(WIDTH), "--height", str(HEIGHT)],
                         capture_output=True, text=True, timeout=60)
    if run.returncode != 0:
        raise RuntimeError(f"{program} {scene} exited with {run.returncode}:\n{run.stdout}{run.stderr}")
    return read_png(out)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--render", required=True, metavar="PROGRAM",
                        help="the program that renders a scene with the reference code (render-reference)")
    program = parser.parse_args(argv[1:]).render
    if not Path(program).is_file():
        print(f"the render program '{program}' does not exist (build the target render-reference first)")
        return 1
    with tempfile.TemporaryDirectory(prefix="sheet4-") as folder:
        broken = self_test(folder)
        if broken:
            print("this check is broken itself:")
            for p in broken:
                print(f"  {p}")
            return 1
        width, height, disc_rows = render(program, "example1", folder)
        _, _, lit_rows = render(program, "example2", folder)
    problems, report = judge(disc_rows, lit_rows, width)
    for line in report:
        print(line)
    if problems:
        print("sheet 4's statement about example2 does not match the render:")
        for p in problems:
            print(f"  {p}")
        return 1
    print("sheet 4's statement about example2 matches the render")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
