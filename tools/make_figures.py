#!/usr/bin/env python3
"""Draws the figures of the exercise sheets as SVG files in exercises/figures/.

    python3 tools/make_figures.py           write every figure
    python3 tools/make_figures.py --check   only compare; exit 1 if a file is stale

Standard library only. Every position is computed from the same formulas the
sheets teach (the two roots of the sphere equation, the slab parameters, the
mirror formula, the roots of the cylinder equation), so the labels and the drawing cannot disagree. Figures with
words come in two languages (NAME-en.svg, NAME-de.svg); figures with only
mathematical labels exist once.

Coordinates: each figure is drawn in a "math" frame with y pointing up and
converted to SVG pixels (y down) by the Figure class.
"""

import math
import sys
from pathlib import Path

OUT = Path(__file__).resolve().parent.parent / "exercises" / "figures"

# One colour per role, the same in every figure.
INK = "#222222"        # outlines, axes, text
RAY = "#d9480f"        # rays v + t w and their directions
NORMAL = "#1864ab"     # normal vectors
LIGHT = "#e67700"      # light source and light direction
MIRROR = "#2b8a3e"     # reflected direction c'
FILL = "#e7f0fa"       # inside of objects
FILL_RED = "#f8d7d3"
SHADE = "#f1f3f5"      # the forbidden half-space
MUTED = "#868e96"      # helper lines

FONT = "DejaVu Serif, Cambria, 'Times New Roman', serif"
SANS = "DejaVu Sans, Segoe UI, Helvetica, Arial, sans-serif"


def fmt(x):
    """A coordinate with at most two decimals, so the files are stable and small."""
    s = f"{x:.2f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


# ---- vectors in the plane --------------------------------------------------------
def add(a, b):
    return (a[0] + b[0], a[1] + b[1])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def mul(s, a):
    return (s * a[0], s * a[1])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def length(a):
    return math.sqrt(dot(a, a))


def unit(a):
    return mul(1.0 / length(a), a)


def perp(a):
    return (-a[1], a[0])


# ---- labels: italic letters, arrows over vectors, subscripts ----------------------
# A label is a string in a tiny markup:
#   ^v      the vector v (an arrow is drawn over the letter; ^P' works too)
#   _x      the next character (or {...}) as a subscript
#   {...}   a group, for subscripts of several characters: t_{max}
#   \cos    a word set upright (function names)
# Latin letters are set in italics (as in formulas), everything else upright.
WIDTH = {" ": 0.28, "(": 0.38, ")": 0.38, ",": 0.28, ".": 0.28, "′": 0.22, "'": 0.22,
         "=": 0.72, "+": 0.72, "−": 0.72, "·": 0.32, "<": 0.72, ">": 0.72, "≤": 0.72,
         "⊘": 0.8, "∞": 0.8, "½": 0.75, "[": 0.38, "]": 0.38, "|": 0.3, "²": 0.4,
         "⁻": 0.36, "¹": 0.36, "ᵀ": 0.42}


def char_width(ch):
    if ch in WIDTH:
        return WIDTH[ch]
    if ch.isdigit():
        return 0.58
    if ch in "mw":
        return 0.75
    if ch in "il":
        return 0.3
    if ch in "tfr":
        return 0.38
    if ch.isupper():
        return 0.68
    return 0.52


def parse_label(text):
    """Splits the markup into runs: (chars, is_vector, is_subscript, is_upright)."""
    runs, i = [], 0
    while i < len(text):
        ch = text[i]
        if ch == "\\":  # \cos: a word set upright
            j = i + 1
            while j < len(text) and (text[j].isalpha() or text[j] == ":"):
                j += 1
            runs.append((text[i + 1:j], False, False, True))
            i = j
        elif ch == "^":
            letter = text[i + 1]
            i += 2
            while i < len(text) and text[i] in "′'":
                letter += "′"
                i += 1
            runs.append((letter, True, False, False))
        elif ch == "_":
            if text[i + 1] == "{":
                end = text.index("}", i)
                runs.append((text[i + 2:end], False, True, False))
                i = end + 1
            else:
                runs.append((text[i + 1], False, True, False))
                i += 2
        else:
            runs.append((ch, False, False, False))
            i += 1
    return runs


def label_width(text, size):
    return sum(run_width(run, size) for run in parse_label(text))


def run_width(run, size):
    chars, _, is_sub, upright = run
    factor = 0.7 if is_sub else (1.15 if upright else 1.0)  # upright serif letters are wider
    return sum(char_width(c) for c in chars) * size * factor


class Figure:
    def __init__(self, width, height, scale, origin, title):
        self.width, self.height = width, height
        self.scale, self.origin = scale, origin  # pixels per unit; pixel position of (0, 0)
        self.title = title
        self.items = []
        self.markers = set()

    # math frame -> SVG pixels
    def px(self, p):
        return (self.origin[0] + self.scale * p[0], self.origin[1] - self.scale * p[1])

    def pts(self, points):
        return " ".join(f"{fmt(x)},{fmt(y)}" for x, y in (self.px(p) for p in points))

    def marker(self, colour):
        self.markers.add(colour)
        return f"url(#arrow-{colour.lstrip('#')})"

    # ---- shapes ----
    def line(self, a, b, colour=INK, width=1.5, dash=None, arrow=False):
        (x1, y1), (x2, y2) = self.px(a), self.px(b)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        if arrow:
            extra += f' marker-end="{self.marker(colour)}"'
        self.items.append(f'<line x1="{fmt(x1)}" y1="{fmt(y1)}" x2="{fmt(x2)}" y2="{fmt(y2)}" '
                          f'stroke="{colour}" stroke-width="{width}"{extra}/>')

    def arrow(self, a, b, colour, width=2.2):
        self.line(a, b, colour, width, arrow=True)

    def polyline(self, points, colour=INK, width=1.5, fill="none", dash=None, closed=False):
        tag = "polygon" if closed else "polyline"
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<{tag} points="{self.pts(points)}" fill="{fill}" stroke="{colour}" '
                          f'stroke-width="{width}"{extra}/>')

    def circle(self, c, r, colour=INK, fill="none", width=1.5, dash=None):
        x, y = self.px(c)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<circle cx="{fmt(x)}" cy="{fmt(y)}" r="{fmt(r * self.scale)}" '
                          f'fill="{fill}" stroke="{colour}" stroke-width="{width}"{extra}/>')

    def dot(self, c, colour=INK, radius=3.5):
        x, y = self.px(c)
        self.items.append(f'<circle cx="{fmt(x)}" cy="{fmt(y)}" r="{radius}" fill="{colour}"/>')

    def rect(self, lower, upper, colour=INK, fill="none", width=1.5, dash=None):
        a, b = self.px((lower[0], upper[1])), self.px((upper[0], lower[1]))
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.items.append(f'<rect x="{fmt(a[0])}" y="{fmt(a[1])}" width="{fmt(b[0] - a[0])}" '
                          f'height="{fmt(b[1] - a[1])}" fill="{fill}" stroke="{colour}" '
                          f'stroke-width="{width}"{extra}/>')

    def arc(self, centre, radius, angle_from, angle_to, colour=INK, width=1.2):
        """A circular arc (angles in radians, counter-clockwise in the math frame)."""
        a = self.px(add(centre, mul(radius, (math.cos(angle_from), math.sin(angle_from)))))
        b = self.px(add(centre, mul(radius, (math.cos(angle_to), math.sin(angle_to)))))
        large = 1 if abs(angle_to - angle_from) > math.pi else 0
        sweep = 0 if angle_to > angle_from else 1  # SVG's y axis points down
        r = fmt(radius * self.scale)
        self.items.append(f'<path d="M {fmt(a[0])} {fmt(a[1])} A {r} {r} 0 {large} {sweep} '
                          f'{fmt(b[0])} {fmt(b[1])}" fill="none" stroke="{colour}" stroke-width="{width}"/>')

    def raw(self, svg):
        self.items.append(svg)

    # ---- text ----
    def text(self, p, text, colour=INK, size=18, anchor="start", dx=0.0, dy=0.0, sans=False):
        """Places a label at the math point p, shifted by (dx, dy) pixels (dy down)."""
        x, y = self.px(p)
        x += dx
        y += dy
        if sans:  # words: one plain text element
            a = {"start": "start", "middle": "middle", "end": "end"}[anchor]
            self.items.append(f'<text x="{fmt(x)}" y="{fmt(y)}" font-family="{SANS}" '
                              f'font-size="{size}" fill="{colour}" text-anchor="{a}">{escape(text)}</text>')
            return
        w = label_width(text, size)
        if anchor == "middle":
            x -= w / 2
        elif anchor == "end":
            x -= w
        for run in parse_label(text):
            chars, is_vector, is_sub, upright = run
            s = size * 0.7 if is_sub else size
            yy = y + (0.3 * size if is_sub else 0.0)
            italic = not upright and any(c.isalpha() and c.isascii() for c in chars)
            style = ' font-style="italic"' if italic else ""
            self.items.append(f'<text x="{fmt(x)}" y="{fmt(yy)}" font-family="{FONT}" '
                              f'font-size="{fmt(s)}"{style} fill="{colour}">{escape(chars)}</text>')
            cw = run_width(run, size)
            if is_vector:  # a small arrow over the letter
                base = chars[0]
                top = yy - (0.78 if base.isupper() or base in "bdfhklt" else 0.6) * s
                x1, x2 = x + 0.12 * s, x + cw * 0.95 + 0.1 * s
                self.items.append(f'<path d="M {fmt(x1)} {fmt(top)} H {fmt(x2)} m -3.5 -2.5 l 3.5 2.5 '
                                  f'l -3.5 2.5" fill="none" stroke="{colour}" stroke-width="1"/>')
            x += cw

    def svg(self):
        defs = "".join(
            f'<marker id="arrow-{c.lstrip("#")}" viewBox="0 0 10 10" refX="9" refY="5" '
            f'markerWidth="7" markerHeight="7" orient="auto-start-reverse">'
            f'<path d="M 0 0 L 10 5 L 0 10 z" fill="{c}"/></marker>'
            for c in sorted(self.markers))
        body = "\n".join(self.items)
        return (f'<svg xmlns="http://www.w3.org/2000/svg" width="{self.width}" height="{self.height}" '
                f'viewBox="0 0 {self.width} {self.height}" role="img">\n'
                f'<title>{escape(self.title)}</title>\n'
                f'<defs>{defs}</defs>\n'
                f'<rect width="100%" height="100%" fill="#ffffff"/>\n'
                f'{body}\n</svg>\n')


def escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


# ---- the figures --------------------------------------------------------------------
def raytracing(lang):
    """The idea: a camera, the image plane in front of it, one ray per pixel."""
    words = {
        "en": ("camera", "image plane", "pixel", "object", "ray", "nearest hit"),
        "de": ("Kamera", "Bildebene", "Pixel", "Objekt", "Strahl", "nächster Treffer"),
    }[lang]
    title = {"en": "Ray tracing: a ray from the camera through every pixel of the image plane",
             "de": "Raytracing: ein Strahl von der Kamera durch jedes Pixel der Bildebene"}[lang]
    f = Figure(640, 330, 1.0, (0, 330), title)
    cam = (60, 150)
    # The image plane as a slanted grid of 6 x 4 pixels (an oblique view):
    # `across` is one pixel to the right in the image, `up` one pixel up.
    corner, across, up = (235, 62), (26, 18), (0, 30)
    cols, rows = 6, 4
    hit_col, hit_row = 3, 1
    grid = [add(add(corner, mul(c, across)), mul(r, up)) for c in (0, cols) for r in (0, rows)]
    for c in range(cols + 1):
        f.line(add(corner, mul(c, across)), add(add(corner, mul(c, across)), mul(rows, up)), MUTED, 1)
    for r in range(rows + 1):
        f.line(add(corner, mul(r, up)), add(add(corner, mul(r, up)), mul(cols, across)), MUTED, 1)
    f.polyline([grid[0], grid[2], grid[3], grid[1]], INK, 1.5, closed=True)
    cell = [add(add(corner, mul(hit_col + a, across)), mul(hit_row + b, up))
            for a, b in ((0, 0), (1, 0), (1, 1), (0, 1))]
    f.polyline(cell, INK, 1, fill="#e03131", closed=True)
    # The object: a sphere behind the image plane, on the ray through the red pixel.
    centre = add(add(corner, mul(hit_col + 0.5, across)), mul(hit_row + 0.5, up))
    d = unit(sub(centre, cam))
    ball, radius = add(add(cam, mul(470, d)), mul(25, perp(d))), 58
    f.circle(ball, radius, INK, fill="#ffc9c9")
    # Rays: one through the red pixel to the sphere, two that miss.
    oc = sub(cam, ball)
    b = dot(d, oc)
    t_hit = -b - math.sqrt(b * b - (dot(oc, oc) - radius ** 2))
    hit = add(cam, mul(t_hit, d))
    f.line(cam, hit, RAY, 2)
    f.dot(hit, RAY)
    for c, r in ((0.5, 3.5), (1.5, 0.5)):
        p = add(add(corner, mul(c, across)), mul(r, up))
        f.line(cam, add(cam, mul(2.1, sub(p, cam))), RAY, 1.2, dash="5 4")
    f.dot(cam, INK, 5)
    f.text(cam, words[0], anchor="middle", dy=28, sans=True, size=16)
    f.text(grid[3], words[1], anchor="middle", dy=-14, sans=True, size=16)
    f.text(add(centre, (60, -100)), words[2], anchor="middle", dy=16, sans=True, size=16)
    f.line(add(centre, (55, -86)), add(centre, (3, -6)), INK, 1)
    f.text(ball, words[3], anchor="middle", dx=0, dy=radius + 26, sans=True, size=16)
    f.text(hit, words[5], anchor="middle", dx=-10, dy=30, sans=True, size=15, colour=RAY)
    word = words[4] + ":"
    f.text(cam, word, dx=40, dy=-22, sans=True, size=15, colour=RAY)
    f.text(cam, "^v + t^w", dx=40 + 0.62 * 15 * len(word) + 6, dy=-22, colour=RAY)
    return f


def sphere():
    """A ray v + t w meets the sphere (m, r) at the two roots t0 < t1; another ray misses."""
    f = Figure(640, 340, 60.0, (60, 300), "A ray meets a sphere: the two roots t0 and t1")
    m, r = (6.2, 2.0), 1.5
    v, w = (0.3, 0.3), (1.5, 0.3)
    # The quadratic a t^2 + b t + c = 0 of the sheet, solved for the drawing.
    a = dot(w, w)
    mv = sub(v, m)
    b = 2 * dot(w, mv)
    c = dot(mv, mv) - r * r
    disc = b * b - 4 * a * c
    t0 = (-b - math.sqrt(disc)) / (2 * a)
    t1 = (-b + math.sqrt(disc)) / (2 * a)
    x0, x1 = add(v, mul(t0, w)), add(v, mul(t1, w))
    f.circle(m, r, INK, fill=FILL)
    f.dot(m)
    f.text(m, "^m", dx=-24, dy=-4)
    # radius towards the top
    top = add(m, mul(r, unit((0.45, 1))))
    f.line(m, top, INK, 1.3, dash="4 3")
    f.text(add(m, mul(0.5, sub(top, m))), "r", dx=8, dy=0)
    # the ray: the line through v, solid where t > 0
    f.line(v, add(v, mul(t1 + 1.2, w)), RAY, 1.8)
    f.line(add(v, mul(-0.2, w)), v, RAY, 1.2, dash="4 3")
    f.arrow(v, add(v, w), RAY, 2.6)
    f.dot(v)
    f.text(v, "^v", dx=-8, dy=24)
    f.text(add(v, mul(0.5, w)), "^w", colour=RAY, dx=-6, dy=-12)
    f.dot(x0, RAY)
    f.dot(x1, RAY)
    f.text(x0, "^v + t_0^w", colour=RAY, anchor="end", dx=-4, dy=-12)
    f.text(x1, "^v + t_1^w", colour=RAY, dx=8, dy=24)
    # the ray direction at the entry point points inwards, against x0 - m
    f.arrow(x0, add(x0, mul(0.9, unit(sub(x0, m)))), NORMAL, 1.8)
    f.text(add(x0, mul(0.9, unit(sub(x0, m)))), "^v + t_0^w − ^m", colour=NORMAL, size=15, anchor="end", dx=-2, dy=18)
    # a ray that misses: the discriminant is negative
    v2, w2 = (0.3, 3.75), (1.5, 0.04)
    f.line(v2, add(v2, mul(5.9, w2)), RAY, 1.2, dash="6 4")
    f.dot(v2)
    f.text(v2, "b² − 4ac < 0", colour=RAY, size=15, dx=20, dy=-10)
    return f


def light():
    """Lambert's law: the normal n and the direction l to the light at a point P."""
    f = Figure(560, 340, 55.0, (40, 330), "Diffuse light: the normal n and the light direction l at P")
    m, r = (4.0, 1.8), 1.7
    L = (7.4, 4.2)
    f.circle(m, r, INK, fill=FILL)
    # The dark part: the points where n·l < 0. The lamp is at a finite
    # distance, so its light reaches less than half the sphere: the boundary
    # (the terminator) is where the lines from L touch the circle, at the
    # angle gamma from the direction m -> L with cos(gamma) = r / |L - m|
    # (the solution of exercise 3; here gamma is about 66 degrees).
    to_light = unit(sub(L, m))
    ang = math.atan2(to_light[1], to_light[0])
    gamma = math.acos(r / length(sub(L, m)))
    steps = 48
    dark = 2 * math.pi - 2 * gamma
    pts = [add(m, mul(r, (math.cos(ang + gamma + dark * k / steps),
                          math.sin(ang + gamma + dark * k / steps)))) for k in range(steps + 1)]
    f.polyline(pts, "none", 0, fill="#c5ced8", closed=True)
    # the two lines from the lamp that touch the sphere on the terminator
    for side in (1, -1):
        touch = add(m, mul(r, (math.cos(ang + side * gamma), math.sin(ang + side * gamma))))
        f.line(L, touch, MUTED, 1, dash="3 4")
    f.circle(m, r, INK)
    f.dot(m, MUTED, 2.5)
    f.text(m, "^m", colour=MUTED, dx=-18, dy=6, size=16)
    # the light
    for k in range(8):
        a = k * math.pi / 4
        f.line(add(L, mul(0.18, (math.cos(a), math.sin(a)))), add(L, mul(0.32, (math.cos(a), math.sin(a)))), LIGHT, 2)
    f.dot(L, LIGHT, 7)
    f.text(L, "^L", colour=LIGHT, dx=20, dy=-12)
    # the point P, its normal and the light direction
    phi = math.radians(62)
    n = (math.cos(phi), math.sin(phi))
    P = add(m, mul(r, n))
    l = unit(sub(L, P))
    f.line(P, L, LIGHT, 1, dash="5 4")
    f.arrow(P, add(P, mul(1.3, n)), NORMAL)
    f.arrow(P, add(P, mul(1.3, l)), LIGHT)
    f.dot(P)
    f.text(P, "^P", dx=-26, dy=4)
    f.text(add(P, mul(1.3, n)), "^n", colour=NORMAL, dx=-8, dy=-10)
    f.text(add(P, mul(1.3, l)), "^l", colour=LIGHT, dx=4, dy=-8)
    a_n, a_l = math.atan2(n[1], n[0]), math.atan2(l[1], l[0])
    f.arc(P, 0.55, a_l, a_n, INK)
    mid = (a_l + a_n) / 2
    f.text(add(P, mul(0.75, (math.cos(mid), math.sin(mid)))), "α", dx=-4, dy=8, size=17)
    # a point on the dark side: n·l < 0
    psi = math.radians(215)
    nq = (math.cos(psi), math.sin(psi))
    Q = add(m, mul(r, nq))
    lq = unit(sub(L, Q))
    f.arrow(Q, add(Q, mul(1.1, nq)), NORMAL)
    f.line(Q, add(Q, mul(0.8, lq)), LIGHT, 1.6, dash="5 4", arrow=True)
    f.dot(Q)
    f.text(Q, "^Q", dx=-4, dy=28)
    f.text(add(Q, mul(1.1, nq)), "^n", colour=NORMAL, dx=-22, dy=6)
    f.text(add(Q, mul(0.8, lq)), "^l", colour=LIGHT, dx=6, dy=10)
    f.text(Q, "^n · ^l < 0", anchor="end", dx=-30, dy=-16, size=16)
    f.text(P, "^n · ^l = \\cos α > 0", anchor="end", dx=-50, dy=-40, size=16)
    return f


def plane(lang):
    """The plane n·x + d = 0 seen edge-on; a ray from outside hits it at v + s w."""
    outside, inside = {"en": ("outside", "inside"), "de": ("aussen", "innen")}[lang]
    title = {"en": "A ray hits the plane from outside at v + s w",
             "de": "Ein Strahl trifft die Ebene von aussen in v + s w"}[lang]
    f = Figure(620, 340, 60.0, (40, 250), title)
    f.raw(f'<rect x="0" y="{fmt(f.px((0, 0))[1])}" width="620" height="{fmt(340 - f.px((0, 0))[1])}" fill="{SHADE}"/>')
    f.line((-0.7, 0), (9.7, 0), INK, 2.2)
    f.text((6.85, 0), "^n · ^x + d = 0", dy=-10, size=17)
    f.text((0.0, 3.2), "\\" + outside + ":  ^n · ^x + d > 0", dx=0, dy=0, size=16)
    f.text((0.0, -1.25), "\\" + inside + ":  ^n · ^x + d < 0", dx=0, dy=0, size=16, colour=MUTED)
    n = (0, 1)
    base = (6.6, 0)
    f.arrow(base, add(base, mul(1.3, n)), NORMAL)
    f.text(add(base, mul(1.3, n)), "^n", colour=NORMAL, dx=8, dy=6)
    # a ray from outside, running against n: n·w < 0
    v, w = (1.2, 2.5), (1.1, -0.8)
    s = -(0 + dot(n, v)) / dot(n, w)
    hit = add(v, mul(s, w))
    f.line(v, hit, RAY, 1.8)
    f.line(hit, add(v, mul(s + 0.7, w)), RAY, 1.2, dash="4 3")
    f.arrow(v, add(v, w), RAY, 2.6)
    f.dot(v)
    f.text(v, "^v", dx=-24, dy=0)
    f.text(add(v, w), "^w", colour=RAY, dx=8, dy=-2)
    f.dot(hit, RAY)
    f.text(hit, "^v + s^w", colour=RAY, dx=10, dy=-10)
    f.text(add(v, mul(1.6, w)), "^n · ^w < 0", colour=RAY, dx=14, dy=4, size=15)
    # a ray from inside: never a hit
    v2, w2 = (8.9, -1.0), (0.25, 1.2)
    f.line(v2, add(v2, mul(2.2, w2)), MUTED, 1.5, dash="6 4")
    f.arrow(v2, add(v2, mul(0.6, w2)), MUTED, 2)
    f.dot(v2, MUTED)
    f.text(add(v2, mul(2.2, w2)), "^n · ^w > 0", colour=MUTED, anchor="end", dx=-8, dy=4, size=15)
    return f


def slab_panel(f, dx_shift, v, w, lower, upper, caption, offsets):
    """One panel of the slab test: the box (a rectangle), its four lines and the ray."""
    shift = lambda p: (p[0] + dx_shift, p[1])
    lo, up = shift(lower), shift(upper)
    # the slab lines, dashed, across the panel
    for x in (lo[0], up[0]):
        f.line((x, -0.4), (x, 5.0), MUTED, 1, dash="5 4")
    for y in (lo[1], up[1]):
        f.line((dx_shift - 0.2, y), (dx_shift + 4.9, y), MUTED, 1, dash="5 4")
    f.rect(lo, up, INK, fill=FILL, width=1.8)
    f.dot(lo)
    f.dot(up)
    f.text(lo, "^p", dx=-22, dy=-6)
    f.text(up, "^q", dx=6, dy=-8)
    vv = shift(v)
    ts = {}
    for i, name in ((0, "x"), (1, "y")):
        tp = (lower[i] - v[i]) / w[i]
        tq = (upper[i] - v[i]) / w[i]
        ts[name] = (tp, tq)
    tmin = max(min(ts["x"]), min(ts["y"]))
    tmax = min(max(ts["x"]), max(ts["y"]))
    t_end = max(max(ts["x"]), max(ts["y"])) + 0.3
    f.line(vv, add(vv, mul(t_end, w)), RAY, 1.6)
    if tmin <= tmax:
        f.line(add(vv, mul(tmin, w)), add(vv, mul(tmax, w)), RAY, 4.5)
    f.arrow(vv, add(vv, mul(0.35, w)), RAY, 2.4)
    f.dot(vv)
    f.text(vv, "^v", dx=-8, dy=24)
    f.text(add(vv, mul(0.35, w)), "^w", colour=RAY, dx=-26, dy=-2)
    for name in ("x", "y"):
        for k, t in enumerate(ts[name]):
            p = add(vv, mul(t, w))
            f.dot(p, RAY, 3)
            label = ("t_{p,%s}" if k == 0 else "t_{q,%s}") % name
            ox, oy = offsets[label]
            f.text(p, label, colour=RAY, dx=ox, dy=oy, size=16)
    # the two parameter intervals on a t axis below the drawing
    scale = 4.2 / (t_end + 0.2)
    tx = lambda t: dx_shift + 0.35 + scale * t
    f.line((tx(0), -1.45), (tx(t_end + 0.2), -1.45), INK, 1.2, arrow=True)
    f.text((tx(t_end + 0.2), -1.45), "t", dx=-4, dy=20, size=16)
    f.line((tx(0), -1.38), (tx(0), -1.52), INK, 1.2)
    f.text((tx(0), -1.45), "0", anchor="middle", dy=20, size=14)
    for row, name in ((-0.75, "x"), (-1.1, "y")):
        a, b = sorted(ts[name])
        f.line((tx(a), row), (tx(b), row), NORMAL if name == "x" else LIGHT, 5)
        f.text((tx(0), row), name, anchor="end", dx=-6, dy=5, size=15)
    if tmin <= tmax:
        f.rect((tx(tmin), -1.2), (tx(tmax), -0.65), INK, width=1, dash="3 2")
    f.text((dx_shift + 2.45, -2.1), caption, anchor="middle", size=16)
    return tmin, tmax


def slab():
    """The slab test in 2D: a hit (the t intervals overlap) and a miss (they do not)."""
    f = Figure(700, 440, 62.0, (30, 300), "The slab test in 2D: entry and exit parameters of the ray")
    below_right, above_left = (6, 22), (-52, -6)
    slab_panel(f, 0.0, (0.3, 0.2), (1.0, 0.62), (1.5, 1.3), (3.6, 2.8), "t_{min} ≤ t_{max}",
               {"t_{p,x}": below_right, "t_{q,x}": below_right, "t_{p,y}": below_right, "t_{q,y}": below_right})
    slab_panel(f, 5.5, (0.2, 0.2), (1.0, 1.05), (2.2, 0.9), (4.2, 2.1), "t_{min} > t_{max}",
               {"t_{p,x}": (8, 2), "t_{q,x}": above_left, "t_{p,y}": below_right, "t_{q,y}": above_left})
    f.line((5.15, -2.3), (5.15, 4.9), MUTED, 1)
    return f


def box_normal():
    """The box normal: move P into the cube [-1/2, 1/2]^3 and read off the largest component."""
    f = Figure(620, 330, 42.0, (20, 240), "The box normal: P mapped to the unit cube gives P'")
    lower, upper = (0.6, 0.6), (6.2, 3.6)
    c = mul(0.5, add(lower, upper))
    f.rect(lower, upper, INK, fill=FILL, width=1.8)
    f.dot(lower)
    f.dot(upper)
    f.text(lower, "^p", dx=-20, dy=18)
    f.text(upper, "^q", dx=6, dy=-8)
    f.dot(c)
    f.text(c, "^c", dx=-18, dy=20)
    P = (upper[0], 2.6)
    f.line(c, P, MUTED, 1.2, dash="4 3")
    f.dot(P, RAY)
    f.text(P, "^P", dx=-28, dy=-8, colour=RAY)
    f.arrow(P, add(P, (1.2, 0)), NORMAL)
    f.text(add(P, (1.2, 0)), "^n", colour=NORMAL, dx=4, dy=-8)
    # the map
    f.text((7.0, -1.3), "^P′ = (^P − ^c) ⊘ (^q − ^p)", anchor="middle", size=17)
    f.arrow((7.7, 2.1), (8.9, 2.1), INK, 1.6)
    # the unit square around its own centre
    u0 = (11.2, 2.1)
    half = 1.3  # 1/2 drawn as 1.3 units
    f.rect(add(u0, (-half, -half)), add(u0, (half, half)), INK, fill=FILL, width=1.8)
    f.line(add(u0, (-half - 0.5, 0)), add(u0, (half + 0.5, 0)), MUTED, 1)
    f.line(add(u0, (0, -half - 0.5)), add(u0, (0, half + 0.5)), MUTED, 1)
    f.text(add(u0, (half, 0)), "½", dx=4, dy=20, size=15)
    f.text(add(u0, (-half, 0)), "−½", dx=-30, dy=20, size=15)
    f.text(add(u0, (0, half)), "½", dx=6, dy=-4, size=15)
    f.text(add(u0, (0, -half)), "−½", dx=6, dy=18, size=15)
    rel = ((P[0] - c[0]) / (upper[0] - lower[0]), (P[1] - c[1]) / (upper[1] - lower[1]))
    Pp = add(u0, mul(2 * half, rel))
    f.line(u0, Pp, MUTED, 1.2, dash="4 3")
    f.dot(Pp, RAY)
    f.text(Pp, "^P′", dx=-34, dy=-8, colour=RAY)
    f.arrow(Pp, add(Pp, (1.1, 0)), NORMAL)
    f.text(add(Pp, (1.1, 0)), "^n", colour=NORMAL, dx=4, dy=-8)
    f.text(u0, "|P′_x| = ½ > |P′_y|", anchor="middle", dx=0, dy=94, size=15)
    return f


def mirror():
    """Perfect reflection: c' is the mirror image of c about the normal n."""
    f = Figure(620, 330, 70.0, (310, 270), "Mirror reflection: c' = 2 (n·c) n - c")
    f.raw(f'<rect x="0" y="270" width="620" height="60" fill="{SHADE}"/>')
    f.line((-4.2, 0), (4.2, 0), INK, 2.2)
    for k in range(-20, 21):
        x = 0.2 * k
        f.line((x, 0), (x - 0.15, -0.15), MUTED, 1)
    P = (0, 0)
    n = (0, 1)
    c = unit((-1.2, 1.0))
    L = 2.6
    cp = sub(mul(2 * dot(n, c), n), c)
    proj = mul(dot(n, c), n)
    # the incoming ray from the camera
    cam = mul(L * 1.45, c)
    f.line(cam, P, RAY, 1.6)
    f.dot(cam, INK, 4.5)
    f.text(cam, "^v", dx=-22, dy=0)
    f.arrow(P, mul(L, c), RAY)
    f.text(mul(L, c), "^c", colour=RAY, dx=-22, dy=18)
    f.arrow(P, mul(L, n), NORMAL)
    f.text(mul(L, n), "^n", colour=NORMAL, dx=8, dy=-2)
    f.arrow(P, mul(L, cp), MIRROR)
    f.text(mul(L, cp), "^c′", colour=MIRROR, dx=8, dy=16)
    f.line(mul(L, cp), add(mul(L, cp), mul(1.1, cp)), MIRROR, 1.6, dash="5 4")
    # the construction: c and c' share the part along n
    f.line(mul(L, c), mul(L, proj), MUTED, 1.2, dash="4 3")
    f.line(mul(L, proj), mul(L, cp), MUTED, 1.2, dash="4 3")
    f.dot(mul(L, proj), NORMAL, 3.5)
    f.text(mul(L, proj), "(^n · ^c) ^n", colour=NORMAL, dx=10, dy=20, size=16)
    a_n = math.pi / 2
    a_c = math.atan2(c[1], c[0])
    a_cp = math.atan2(cp[1], cp[0])
    f.arc(P, 0.7, a_n, a_c)
    f.arc(P, 0.85, a_cp, a_n)
    f.text(mul(1.0, (math.cos((a_n + a_c) / 2), math.sin((a_n + a_c) / 2))), "α", dx=-6, dy=4, size=17)
    f.text(mul(1.15, (math.cos((a_n + a_cp) / 2), math.sin((a_n + a_cp) / 2))), "α", dx=-2, dy=4, size=17)
    f.dot(P)
    f.text(P, "^P", dx=-8, dy=26)
    return f


def cylinder():
    """The cylinder seen from the side: axis c + h a, radius r, lids at the heights
    h0 and h1, and a ray v + t w entering through the side, with the parts d⊥ and
    w⊥ of d = v - c and w across the axis."""
    f = Figure(640, 380, 52.0, (20, 350), "A ray enters a cylinder through its side: the parts across the axis")
    c, a, r, h0, h1 = (7.6, 0.4), (0.0, 1.0), 1.6, 1.1, 4.8
    v, w = (0.9, 2.1), (1.8, 0.55)
    # The quadratic of exercise 11, in the drawing plane (the axis lies in it).
    d = sub(v, c)
    d_perp = sub(d, mul(dot(d, a), a))
    w_perp = sub(w, mul(dot(w, a), a))
    qa, qb = dot(w_perp, w_perp), 2 * dot(d_perp, w_perp)
    qc = dot(d_perp, d_perp) - r * r
    root = math.sqrt(qb * qb - 4 * qa * qc)
    t0, t1 = (-qb - root) / (2 * qa), (-qb + root) / (2 * qa)
    x0, x1 = add(v, mul(t0, w)), add(v, mul(t1, w))
    assert h0 <= dot(sub(x0, c), a) <= h1 and h0 <= dot(sub(x1, c), a) <= h1
    bottom, top = add(c, mul(h0, a)), add(c, mul(h1, a))
    ry = 0.28  # the lids, seen a little from above, are ellipses

    def ellipse(centre, dash=None, fill="none"):
        x, y = f.px(centre)
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        f.raw(f'<ellipse cx="{fmt(x)}" cy="{fmt(y)}" rx="{fmt(r * f.scale)}" ry="{fmt(ry * f.scale)}" '
              f'fill="{fill}" stroke="{INK}" stroke-width="1.5"{extra}/>')

    # the body: the side between the lids, the bottom lid's back half hidden
    f.polyline([add(bottom, (-r, 0)), add(top, (-r, 0)), add(top, (r, 0)), add(bottom, (r, 0))],
               "none", 0, fill=FILL, closed=True)
    ellipse(bottom, fill=FILL)
    f.raw(f'<rect x="{fmt(f.px(add(bottom, (-r, 0)))[0])}" y="{fmt(f.px(bottom)[1] - ry * f.scale - 1)}" '
          f'width="{fmt(2 * r * f.scale)}" height="{fmt(ry * f.scale + 1)}" fill="{FILL}"/>')
    ellipse(bottom, dash="4 3")
    steps = 24
    front = [add(bottom, (r * math.cos(math.pi + math.pi * k / steps), ry * math.sin(math.pi + math.pi * k / steps)))
             for k in range(steps + 1)]
    f.polyline(front, INK, 1.5)
    f.line(add(bottom, (-r, 0)), add(top, (-r, 0)), INK, 1.5)
    f.line(add(bottom, (r, 0)), add(top, (r, 0)), INK, 1.5)
    ellipse(top, fill="#d6e4f5")
    # the axis and its direction a
    f.line(add(c, mul(-0.5, a)), add(c, mul(h1 + 1.2, a)), MUTED, 1, dash="8 3 2 3")
    f.dot(c)
    f.text(c, "^c", dx=-22, dy=6)
    f.arrow(c, add(c, mul(0.7, a)), INK, 2)
    f.text(add(c, mul(0.7, a)), "^a", dx=8, dy=14)
    # the heights h0 and h1, measured from c along a
    f.line(c, add(c, (3.3, 0)), MUTED, 1, dash="3 3")
    f.line(add(bottom, (r, 0)), add(bottom, (2.1, 0)), MUTED, 1, dash="3 3")
    f.line(add(top, (r, 0)), add(top, (3.3, 0)), MUTED, 1, dash="3 3")
    for x, h, name in ((c[0] + 2.0, h0, "h_0"), (c[0] + 3.1, h1, "h_1")):
        f.line((x, c[1]), (x, c[1] + h), INK, 1.1, arrow=True)
        f.line((x, c[1] + h), (x, c[1]), INK, 1.1, arrow=True)
        f.text((x, c[1] + h / 2), name, dx=6, dy=6, size=16)
    # the radius on the top lid
    f.line(top, add(top, (r, 0)), INK, 1.2, dash="4 3")
    f.text(add(top, (r / 2, 0)), "r", dx=-4, dy=-8, size=17)
    # d = v - c and its part d⊥ across the axis, from the foot of v on the axis
    foot = add(c, mul(dot(d, a), a))
    f.line(c, v, MUTED, 1.2, dash="5 4")
    f.text(add(c, mul(0.62, sub(v, c))), "^d", colour=MUTED, dx=-4, dy=22)
    f.arrow(foot, v, NORMAL, 1.8)
    f.polyline([add(foot, (-0.22, 0)), add(foot, (-0.22, 0.22)), add(foot, (0, 0.22))], NORMAL, 1)
    f.text(add(foot, mul(0.3, sub(v, foot))), "^d_⊥", colour=NORMAL, dx=-10, dy=-8)
    # the ray: solid up to where it enters, hidden (dashed) inside, then out again
    f.line(v, x0, RAY, 1.8)
    f.line(x0, x1, RAY, 1.2, dash="4 3")
    f.line(x1, add(v, mul(t1 + 0.6, w)), RAY, 1.8)
    f.arrow(v, add(v, w), RAY, 2.6)
    f.dot(v)
    f.text(v, "^v", dx=-24, dy=4)
    f.text(add(v, w), "^w", colour=RAY, dx=2, dy=20)
    # w and its part w⊥ across the axis: the right triangle over w
    corner = add(v, mul(dot(w, a), a))
    f.line(v, corner, MUTED, 1, dash="2 3")
    f.arrow(corner, add(corner, w_perp), NORMAL, 1.8)
    f.text(corner, "^w_⊥", colour=NORMAL, dx=14, dy=-8)
    # where it enters: at the distance r from the axis
    across = add(c, mul(dot(sub(x0, c), a), a))
    f.line(x0, across, MUTED, 1.2, dash="4 3")
    f.text(mul(0.5, add(x0, across)), "r", colour=MUTED, dx=-4, dy=18, size=16)
    f.dot(x0, RAY)
    f.text(x0, "^v + t^w", colour=RAY, anchor="end", dx=-12, dy=-20)
    return f


def affine():
    """An affine map x -> A x + b with A = diag(2, 1) (the x-z plane of exercise 17's
    example): the unit circle in its own coordinates (left) and the ellipse in the
    scene (right); the ray v + t w and its image v' + t w' reach the surface at the
    same t; at a point P the tangent A d, the correct normal (A⁻¹)ᵀ n (perpendicular
    to it) and the wrong A n."""
    f = Figure(720, 300, 44.0, (0, 290), "An affine map: the ray is mapped with the inverse map, "
                                       "the normal with the transpose of the inverse, not with A")
    WRONG = "#c2255c"
    A = ((2.0, 0.0), (0.0, 1.0))
    A_inv = ((0.5, 0.0), (0.0, 1.0))

    def apply(M, x):
        return (M[0][0] * x[0] + M[0][1] * x[1], M[1][0] * x[0] + M[1][1] * x[1])

    def transposed(M):
        return ((M[0][0], M[1][0]), (M[0][1], M[1][1]))

    L, R = (3.6, 3.0), (12.6, 3.0)  # where the origin of the shape and the point b are drawn
    v, w = (-6.0, 0.0), (1.0, 0.0)  # the ray of exercise 17, relative to b
    vp, wp = apply(A_inv, v), apply(A_inv, w)  # v' = A⁻¹ (v - b), w' = A⁻¹ w
    # |v' + t w'|^2 = 1: the roots t0 < t1 on the unit circle, the same t on both rays
    qa, qb, qc = dot(wp, wp), 2 * dot(vp, wp), dot(vp, vp) - 1.0
    root = math.sqrt(qb * qb - 4 * qa * qc)
    t0, t1 = (-qb - root) / (2 * qa), (-qb + root) / (2 * qa)
    assert abs(t0 - 4.0) < 1e-12 and abs(t1 - 8.0) < 1e-12
    x0 = add(v, mul(t0, w))
    assert abs((x0[0] / 2) ** 2 + x0[1] ** 2 - 1.0) < 1e-12  # on the ellipse

    # the shapes: the unit circle and its image, the ellipse A x' + b
    f.circle(L, 1.0, INK, fill=FILL, width=1.8)
    steps = 72
    f.polyline([add(R, apply(A, (math.cos(2 * math.pi * k / steps), math.sin(2 * math.pi * k / steps))))
                for k in range(steps)], INK, 1.8, fill=FILL, closed=True)
    f.dot(L)
    f.text(L, "^0", dx=-8, dy=22, size=16)
    f.dot(R)
    f.text(R, "^b", dx=-6, dy=22, size=16)

    # the two rays: solid up to the entry at t0, dashed inside, solid after t1
    for origin, start, step, names in ((L, vp, wp, ("^v′", "^w′")), (R, v, w, ("^v", "^w"))):
        a, b_ = add(origin, start), add(origin, add(start, mul(t0, step)))
        c_ = add(origin, add(start, mul(t1, step)))
        f.line(a, b_, RAY, 1.8)
        f.line(b_, c_, RAY, 1.2, dash="4 3")
        f.line(c_, add(c_, mul(0.6 / length(step), step)), RAY, 1.8)
        f.arrow(a, add(a, step), RAY, 2.6)
        for k in range(2, int(t0)):
            f.dot(add(a, mul(k, step)), RAY, 2.5)
        f.dot(a)
        f.text(a, names[0], dx=-8, dy=26, size=17)
        f.text(add(a, step), names[1], colour=RAY, dx=-6, dy=-10, size=17)
        f.dot(b_, RAY)
        f.text(b_, "t = 4", colour=RAY, anchor="end", dx=-4, dy=24, size=15)

    # the map between the two pictures, there and back
    f.arrow((4.9, 1.55), (6.4, 1.55), INK, 1.6)
    f.text((5.65, 1.55), "^x = A^x′ + ^b", anchor="middle", dy=-8, size=15)
    f.arrow((6.4, 0.55), (4.9, 0.55), INK, 1.6)
    f.text((5.65, 0.55), "^x′ = A⁻¹(^x − ^b)", anchor="middle", dy=-8, size=15)
    f.text((5.65, 0.55), "A = \\diag(2, 1)", anchor="middle", dy=20, size=15)

    def right_angle(p, u, v_, size=0.2):
        f.polyline([add(p, mul(size, u)), add(add(p, mul(size, u)), mul(size, v_)), add(p, mul(size, v_))],
                   INK, 1)

    # at the point P' of the circle: the normal n and the tangent d
    theta = math.radians(50)
    n = (math.cos(theta), math.sin(theta))
    d = (-math.sin(theta), math.cos(theta))
    Pp = add(L, n)
    f.line(add(Pp, mul(-0.7, d)), add(Pp, mul(1.2, d)), INK, 1.6, arrow=True)
    f.text(add(Pp, mul(1.2, d)), "^d", dx=-20, dy=-2, size=17)
    f.arrow(Pp, add(Pp, mul(1.1, n)), NORMAL)
    f.text(add(Pp, mul(1.1, n)), "^n", colour=NORMAL, dx=4, dy=-4, size=17)
    right_angle(Pp, n, d)
    f.dot(Pp)
    f.text(Pp, "^P′", dx=14, dy=20, size=16)

    # at its image P on the ellipse: the tangent A d, the right normal (A⁻¹)ᵀ n and the wrong A n
    P = add(R, apply(A, n))
    Ad, good, bad = apply(A, d), apply(transposed(A_inv), n), apply(A, n)
    assert abs(dot(good, Ad)) < 1e-12 and dot(bad, Ad) < -0.5  # perpendicular, and visibly not
    f.line(add(P, mul(-0.7, unit(Ad))), add(P, mul(1.4, unit(Ad))), INK, 1.6, arrow=True)
    f.text(add(P, mul(1.4, unit(Ad))), "A^d", dx=-10, dy=-10, size=17)
    f.line(P, add(P, mul(1.3, unit(bad))), WRONG, 2.2, dash="6 4", arrow=True)
    f.text(add(P, mul(1.3, unit(bad))), "A^n", colour=WRONG, dx=6, dy=8, size=17)
    f.arrow(P, add(P, mul(1.3, unit(good))), NORMAL)
    f.text(add(P, mul(1.3, unit(good))), "(A⁻¹)ᵀ^n", colour=NORMAL, anchor="end", dx=-6, dy=4, size=17)
    right_angle(P, unit(good), unit(Ad))
    f.dot(P)
    f.text(P, "^P", dx=6, dy=20, size=16)
    return f


def refraction():
    """Refraction (sheet 12), in the plane of c and n. Left: light from the medium
    n1 (air, above) enters n2 (glass, below) at P. c points back to where the light
    came from, n is the normal on c's side; c = cos_i n + (c - cos_i n), and the
    refracted direction d = -eta (c - cos_i n) - cos_t n with sin_t = eta sin_i
    (exercise 21). Right: from inside the glass at a steeper angle, eta sin_i > 1:
    there is no refracted ray, all of the light is reflected."""
    f = Figure(720, 340, 50.0, (230, 170), "Refraction: d = -eta (c - cos_i n) - cos_t n with sin_t = eta sin_i; "
                                         "beyond the critical angle all the light is reflected")
    REFRACTED = "#7048e8"
    L = 2.4  # the unit vectors are drawn L units long

    def angle_of(u):
        return math.atan2(u[1], u[0])

    def medium(x0, x1, dense_below):
        """The surface y = 0 from x0 to x1, the glass shaded (below, in both panels)."""
        a, b = f.px((x0, 0.0)), f.px((x1, -3.2))
        f.raw(f'<rect x="{fmt(a[0])}" y="{fmt(a[1])}" width="{fmt(b[0] - a[0])}" height="{fmt(b[1] - a[1])}" '
              f'fill="{FILL}"/>')
        f.line((x0, 0.0), (x1, 0.0), INK, 2.2)
        top, bottom = ("n_2", "n_1") if dense_below else ("n_1", "n_2")
        f.text((x0, 0.0), top, dx=10, dy=-14, size=17)
        f.text((x0, 0.0), bottom, dx=10, dy=28, size=17)

    # ---- left: air (n1) above, glass (n2) below; eta = n1 / n2 = 1 / 1.5 ----
    eta = 1.0 / 1.5
    sin_i = 0.8
    n = (0.0, 1.0)
    c = (-sin_i, math.sqrt(1.0 - sin_i * sin_i))
    cos_i = dot(n, c)
    across = sub(c, mul(cos_i, n))  # c - cos_i n, of length sin_i
    cos_t = math.sqrt(1.0 - eta * eta * (1.0 - cos_i * cos_i))
    d = sub(mul(-eta, across), mul(cos_t, n))  # the formula of exercise 21
    assert abs(length(d) - 1.0) < 1e-12 and abs(length(sub(d, mul(dot(d, n), n))) - eta * sin_i) < 1e-12
    P = (0.0, 0.0)
    medium(-4.0, 3.6, False)
    f.text((-4.0, 0.0), "n_1 < n_2", dx=10, dy=-132, size=15)
    f.line((0.0, -3.0), (0.0, 3.0), MUTED, 1, dash="8 3 2 3")  # the normal's line through P
    # the incoming light, and where it would go unbent (dashed)
    source = mul(1.25 * L, c)
    f.line(source, P, RAY, 1.6)
    f.line(P, mul(-0.9 * L, c), MUTED, 1.2, dash="5 4")
    f.arrow(P, mul(L, c), RAY)
    f.text(mul(L, c), "^c", colour=RAY, dx=-24, dy=14)
    f.arrow(P, mul(L, n), NORMAL)
    f.text(mul(L, n), "^n", colour=NORMAL, dx=8, dy=4)
    # c's two parts: cos_i n along the normal, c - cos_i n across it
    foot_c = mul(L * cos_i, n)
    f.line(foot_c, mul(L, c), MUTED, 1.2, dash="4 3")
    f.dot(foot_c, NORMAL, 3.5)
    f.text(foot_c, "\\cos θ_i ^n", colour=NORMAL, dx=8, dy=18, size=15)
    f.text(mul(0.5, add(foot_c, mul(L, c))), "^c − \\cos θ_i ^n", anchor="middle", dy=-8, size=15)
    # the refracted direction d and its two parts
    f.arrow(P, mul(L, d), REFRACTED)
    f.text(mul(L, d), "^d", colour=REFRACTED, dx=12, dy=2)
    foot_d = mul(-L * cos_t, n)
    f.line(foot_d, mul(L, d), MUTED, 1.2, dash="4 3")
    f.dot(foot_d, NORMAL, 3.5)
    f.text(foot_d, "−\\cos θ_t ^n", colour=NORMAL, anchor="end", dx=-8, dy=6, size=15)
    f.text(foot_d, "−η(^c − \\cos θ_i ^n)", dx=8, dy=30, size=15)
    # the angles: theta_i between n and c, theta_t between -n and d
    f.arc(P, 0.8, angle_of(n), angle_of(c))
    mid = 0.5 * (angle_of(n) + angle_of(c))
    f.text(mul(1.05, (math.cos(mid), math.sin(mid))), "θ_i", dx=-10, dy=2, size=16)
    f.arc(P, 0.95, -0.5 * math.pi, angle_of(d))
    mid = 0.5 * (-0.5 * math.pi + angle_of(d))
    f.text(mul(1.2, (math.cos(mid), math.sin(mid))), "θ_t", dx=-2, dy=8, size=16)
    f.dot(P)
    f.text(P, "^P", dx=8, dy=-8)

    # ---- right: inside the glass (n1, below) towards the air (n2, above), eta = 1.5 ----
    eta = 1.5
    sin_i = 0.8
    assert eta * sin_i > 1.0  # beyond the critical angle: no refracted ray
    Q = (7.2, 0.0)
    m = (0.0, -1.0)  # the normal on c's side: into the glass
    c2 = (-sin_i, -math.sqrt(1.0 - sin_i * sin_i))
    reflected = sub(mul(2 * dot(m, c2), m), c2)  # exercise 9
    medium(4.8, 9.6, True)
    f.text((4.8, 0.0), "n_1 > n_2", dx=10, dy=150, size=15)
    f.line(add(Q, (0.0, -3.0)), add(Q, (0.0, 2.2)), MUTED, 1, dash="8 3 2 3")
    f.line(add(Q, mul(1.25 * L, c2)), Q, RAY, 1.6)
    f.arrow(Q, add(Q, mul(L, c2)), RAY)
    f.text(add(Q, mul(L, c2)), "^c", colour=RAY, dx=-22, dy=-4)
    f.arrow(Q, add(Q, mul(0.75 * L, m)), NORMAL)
    f.text(add(Q, mul(0.75 * L, m)), "^n", colour=NORMAL, dx=8, dy=10)
    f.arrow(Q, add(Q, mul(L, reflected)), MIRROR)
    f.text(add(Q, mul(L, reflected)), "^c′", colour=MIRROR, dx=6, dy=-4)
    f.arc(Q, 0.8, angle_of(c2), angle_of(m))
    mid = 0.5 * (angle_of(c2) + angle_of(m))
    f.text(add(Q, mul(1.05, (math.cos(mid), math.sin(mid)))), "θ_i", dx=-12, dy=12, size=16)
    f.text(add(Q, (1.3, 1.6)), "η \\sin θ_i > 1", anchor="middle", size=15)
    f.text(add(Q, (1.3, 1.6)), "^d = ^0", anchor="middle", dy=24, size=15)
    f.dot(Q)
    f.text(Q, "^P", dx=8, dy=-8)
    return f


def grid():
    """Sheet 13's walk through a grid (the 3D-DDA of exercises 29 and 30) in 2D:
    6 x 4 cells of side 1 from (0, 0), the ray v + t w with v = (-1, 0.25),
    w = (1, 0.5). The ray enters at t = 1; it crosses the walls x = 1, 2, ...
    at t = 2, 3, ... (Delta t_x = 1) and the walls y = 1, 2, 3 at t = 1.5, 3.5,
    5.5 (Delta t_y = 2). The long box A is asked in the walk's second cell,
    but the ray meets it only at t = 3.1, beyond that cell; the small box B of
    the third cell is met at t = 2.3, inside the third cell, and ends the walk.
    C is never asked. Below, the same on the t axis."""
    f = Figure(760, 540, 80.0, (130, 330), "The walk of a ray through a grid: the cells in the order the ray "
                                           "passes them, the wall crossings t_next, their spacing Delta t, and "
                                           "the stop at the first hit that lies inside the current cell")
    nx, ny, size = 6, 4, 1.0
    v, w = (-1.0, 0.25), (1.0, 0.5)
    A = ((0.2, 1.8), (5.8, 1.95))  # the long thin box
    B = ((1.3, 1.2), (1.8, 1.7))   # the small box
    C, radius = (5.4, 3.4), 0.3    # a ball the walk never reaches
    at = lambda t: add(v, mul(t, w))

    def slab(box):
        """Where the ray enters the box (sheet 6's slab test in 2D), or None."""
        t_min, t_max = -math.inf, math.inf
        for i in range(2):
            t0, t1 = sorted(((box[0][i] - v[i]) / w[i], (box[1][i] - v[i]) / w[i]))
            t_min, t_max = max(t_min, t0), min(t_max, t1)
        return t_min if 0 < t_min <= t_max else None

    def ball(m, r):
        d = sub(v, m)
        qa, qb, qc = dot(w, w), 2 * dot(d, w), dot(d, d) - r * r
        return (-qb - math.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa)

    t_a, t_b, t_c = slab(A), slab(B), ball(C, radius)

    def cells_of(box):
        lo = [max(0, min(n - 1, math.floor(box[0][i] / size))) for i, n in enumerate((nx, ny))]
        hi = [max(0, min(n - 1, math.floor(box[1][i] / size))) for i, n in enumerate((nx, ny))]
        return {(i, j) for i in range(lo[0], hi[0] + 1) for j in range(lo[1], hi[1] + 1)}

    objects = {"A": (cells_of(A), t_a), "B": (cells_of(B), t_b),
               "C": (cells_of(((C[0] - radius, C[1] - radius), (C[0] + radius, C[1] + radius))), t_c)}
    # The walk of exercise 29, in 2D: the cells in order, each with the t where the ray leaves it.
    t_in = max(min((0 - v[i]) / w[i], (n * size - v[i]) / w[i]) for i, n in enumerate((nx, ny)))
    t_out = min(max((0 - v[i]) / w[i], (n * size - v[i]) / w[i]) for i, n in enumerate((nx, ny)))
    p = at(t_in)
    cell = [max(0, min(n - 1, math.floor(p[i] / size))) for i, n in enumerate((nx, ny))]
    t_next = [((cell[i] + 1) * size - v[i]) / w[i] for i in range(2)]
    t_delta = [size / abs(w[i]) for i in range(2)]
    first_next = list(t_next)
    path, crossings = [], {0: [], 1: []}
    best, best_name, stopped = math.inf, None, None
    while True:
        a = 0 if t_next[0] <= t_next[1] else 1
        leave = min(t_next[a], t_out)
        path.append((tuple(cell), leave))
        if stopped is None:
            for name, (cells, t) in objects.items():
                if tuple(cell) in cells and t is not None and t < best:
                    best, best_name = t, name
            if best <= leave:
                stopped = len(path)
        if not t_next[a] < t_out:
            break
        crossings[a].append(t_next[a])
        cell[a] += 1
        t_next[a] += t_delta[a]
    assert (best_name, stopped) == ("B", 3) and abs(t_b - 2.3) < 1e-12 and abs(t_a - 3.1) < 1e-12
    assert (0, 1) in objects["A"][0] and path[1][0] == (0, 1) and t_a > path[1][1] and t_a > path[2][1]
    assert first_next == [2.0, 1.5] and t_delta == [1.0, 2.0] and t_c > t_a

    # the cells: those the walk asks shaded, those the ray would pass later light
    WALKED, LATER = "#ffe8a3", "#f1f3f5"
    for k, ((i, j), _) in enumerate(path):
        f.rect((i * size, j * size), ((i + 1) * size, (j + 1) * size), "none", fill=WALKED if k < stopped else LATER,
               width=0)
        f.text(((i + 0.07) * size, (j + 0.07) * size), str(k + 1), colour=INK if k < stopped else MUTED,
               size=13, sans=True)
    for i in range(nx + 1):
        f.line((i * size, 0), (i * size, ny * size), MUTED, 1)
    for j in range(ny + 1):
        f.line((0, j * size), (nx * size, j * size), MUTED, 1)
    f.rect((0, 0), (nx * size, ny * size), INK, width=1.6)
    # the objects
    f.rect(*A, INK, fill=FILL, width=1.4)
    f.text((A[1][0], A[0][1]), "A", dx=-16, dy=-8, size=16, sans=True)
    f.rect(*B, INK, fill=FILL_RED, width=1.4)
    f.text(B[1], "B", dx=-13, dy=16, size=16, sans=True)
    f.circle(C, radius, INK, fill=FILL, width=1.4)
    f.text(C, "C", anchor="middle", dy=6, size=16, sans=True)
    # the ray: solid up to its hit, then dashed where it would go on
    f.line(v, at(t_b), RAY, 2)
    f.line(at(t_b), at(t_out + 0.35), RAY, 1.3, dash="6 4")
    f.arrow(v, at(0.7), RAY, 2.6)
    f.dot(v)
    f.text(v, "^v", dx=-8, dy=26)
    f.text(at(0.7), "^w", colour=RAY, dx=-14, dy=-12)
    for t in crossings[0]:
        f.dot(at(t), NORMAL, 3.2)
    for t in crossings[1]:
        f.dot(at(t), LIGHT, 3.2)
    f.dot(at(t_in), INK, 3.2)
    f.text(at(first_next[0]), "t_{next,x}", colour=NORMAL, anchor="end", dx=-6, dy=-10, size=15)
    f.text(at(first_next[1]), "t_{next,y}", colour=LIGHT, dx=8, dy=18, size=15)
    f.dot(at(t_b), "#e03131", 4.5)
    f.circle(at(t_a), 0.07, "#e03131", width=1.6)  # met beyond the cell in which A was asked

    # the t axis below: the wall crossings, their spacing, the cells' t intervals and the hits
    y_axis = -1.25
    tx = lambda t: (v[0] + t * w[0], y_axis)  # w.x = 1: the axis lines up with the drawing
    f.line(tx(0.0), tx(7.7), INK, 1.2, arrow=True)
    f.text(tx(7.7), "t", dx=-4, dy=22, size=16)
    f.line(add(tx(0.0), (0, 0.08)), add(tx(0.0), (0, -0.08)), INK, 1.2)
    f.text(tx(0.0), "0", anchor="middle", dy=24, size=14)
    for k, ((_, _), leave) in enumerate(path[:stopped]):
        start = t_in if k == 0 else path[k - 1][1]
        f.line(add(tx(start), (0.02, 0)), add(tx(leave), (-0.02, 0)), "#e8b100", 7)
        f.text(tx(0.5 * (start + leave)), str(k + 1), anchor="middle", dy=-9, size=12, sans=True)
    for t in [t_in] + crossings[0]:
        f.line(tx(t), add(tx(t), (0, -0.14)), NORMAL if t != t_in else INK, 1.6)
        f.text(tx(t), f"{t:g}", colour=NORMAL if t != t_in else INK, anchor="middle", dy=28, size=14)
    for t in crossings[1]:
        f.line(tx(t), add(tx(t), (0, 0.14)), LIGHT, 1.6)
        f.text(tx(t), f"{t:g}", colour=LIGHT, anchor="middle", dy=-18, size=14)
    f.text(tx(t_in), "t_{in}", anchor="middle", dy=48, size=14)
    # Delta t_x below, between two x crossings; Delta t_y above, between two y crossings
    y_dx = y_axis - 0.78
    f.line((tx(4.0)[0], y_dx), (tx(5.0)[0], y_dx), NORMAL, 1.1, arrow=True)
    f.line((tx(5.0)[0], y_dx), (tx(4.0)[0], y_dx), NORMAL, 1.1, arrow=True)
    f.text((tx(4.5)[0], y_dx), "Δt_x = 1", colour=NORMAL, anchor="middle", dy=20, size=15)
    y_dy = y_axis + 0.62
    f.line((tx(3.5)[0], y_dy), (tx(5.5)[0], y_dy), LIGHT, 1.1, arrow=True)
    f.line((tx(5.5)[0], y_dy), (tx(3.5)[0], y_dy), LIGHT, 1.1, arrow=True)
    f.text((tx(4.5)[0], y_dy), "Δt_y = 2", colour=LIGHT, anchor="middle", dy=-6, size=15)
    for name, t, colour, filled in (("B", t_b, "#e03131", True), ("A", t_a, "#e03131", False),
                                    ("C", t_c, MUTED, False)):
        if filled:
            f.dot(tx(t), colour, 4.5)
        else:
            f.circle(tx(t), 0.07, colour, width=1.6)
        f.text(tx(t), name, colour=colour, anchor="middle", dy=-30 if name != "C" else -14, size=14, sans=True)
    return f


FIGURES = {
    "raytracing-en.svg": lambda: raytracing("en"),
    "raytracing-de.svg": lambda: raytracing("de"),
    "sphere.svg": sphere,
    "light.svg": light,
    "plane-en.svg": lambda: plane("en"),
    "plane-de.svg": lambda: plane("de"),
    "slab.svg": slab,
    "box-normal.svg": box_normal,
    "mirror.svg": mirror,
    "cylinder.svg": cylinder,
    "affine.svg": affine,
    "refraction.svg": refraction,
    "grid.svg": grid,
}


def main(argv):
    check = "--check" in argv[1:]
    unknown = [a for a in argv[1:] if a != "--check"]
    if unknown:
        print(f"usage: {argv[0]} [--check]", file=sys.stderr)
        return 2
    stale = []
    for name, make in FIGURES.items():
        text = make().svg()
        path = OUT / name
        if check:
            if not path.exists() or path.read_text(encoding="utf-8") != text:
                stale.append(name)
        else:
            OUT.mkdir(parents=True, exist_ok=True)
            path.write_text(text, encoding="utf-8", newline="\n")
    if check:
        if stale:
            print("stale figures (run python3 tools/make_figures.py): " + ", ".join(stale))
            return 1
        print(f"all {len(FIGURES)} figures are up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
