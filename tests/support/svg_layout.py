#!/usr/bin/python3
"""The layout check of our SVG plots: every text's box, from the real advance widths and
extents of DejaVu Sans (the font the documents ask for first, read by PIL), against every
other text and every drawn line (line, polyline and frame edges; series clipped to their
clip rectangle, as they are drawn). Prints a JSON list of collisions, [] when none.

    svg_layout.py FILE.svg

Written apart from the renderer's own width estimate, so a wrong estimate there shows here."""
import json
import re
import sys
import xml.etree.ElementTree as ET

from PIL import ImageFont

NS = "{http://www.w3.org/2000/svg}"
FONTS = {False: "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
         True: "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf"}
_cache = {}


def font(size, bold):
    key = (round(size * 4), bold)
    if key not in _cache:
        _cache[key] = ImageFont.truetype(FONTS[bold], size=max(1, round(size * 4)))  # 4x for sub-pixel widths
    return _cache[key]


def runs_of(text_el, size):
    """(text, font size, baseline offset) of a text element and its tspans, in order."""
    out = [((text_el.text or ""), size, 0.0)]
    dy = 0.0
    for t in text_el:
        if t.tag != NS + "tspan":
            continue
        dy += float(t.get("dy", "0"))
        out.append((t.text or "", float(t.get("font-size", size)), dy))
        if t.tail:
            out.append((t.tail, size, dy))
    return out


def text_box(el, size, bold):
    """The box of a text element relative to its anchor point (x, y), unrotated."""
    x = 0.0
    top, bottom = 0.0, 0.0
    for s, fs, dy in runs_of(el, size):
        if not s:
            continue
        f = font(fs, bold)
        w = f.getlength(s) / 4
        l, t, r, b = f.getbbox(s, anchor="ls")
        top, bottom = min(top, t / 4 + dy), max(bottom, b / 4 + dy)
        x += w
    anchor = el.get("text-anchor", "start")
    shift = {"start": 0.0, "middle": -x / 2, "end": -x}[anchor]
    return [shift, top, shift + x, bottom]


def clip_segment(a, b, r):
    """Liang-Barsky: the part of segment ab inside rectangle r = [x0, y0, x1, y1], or None."""
    (x0, y0), (x1, y1) = a, b
    dx, dy = x1 - x0, y1 - y0
    u0, u1 = 0.0, 1.0
    for p, q in ((-dx, x0 - r[0]), (dx, r[2] - x0), (-dy, y0 - r[1]), (dy, r[3] - y0)):
        if p == 0:
            if q < 0:
                return None
            continue
        u = q / p
        if p < 0:
            u0 = max(u0, u)
        else:
            u1 = min(u1, u)
        if u0 > u1:
            return None
    return (x0 + u0 * dx, y0 + u0 * dy), (x0 + u1 * dx, y0 + u1 * dy)


def segment_hits_box(a, b, box, pad=0.5):
    r = [box[0] + pad, box[1] + pad, box[2] - pad, box[3] - pad]
    if r[0] >= r[2] or r[1] >= r[3]:
        return False
    return clip_segment(a, b, r) is not None


def translate_of(el):
    m = re.match(r"\s*translate\(\s*([-\d.e]+)[ ,]+([-\d.e]+)\s*\)", el.get("transform") or "")
    return (float(m.group(1)), float(m.group(2))) if m else (0.0, 0.0)


class Layout:
    def __init__(self, root):
        self.texts, self.segments, self.clips = [], [], {}
        for c in root.iter(NS + "clipPath"):
            r = c.find(NS + "rect")
            self.clips[c.get("id")] = [float(r.get(k)) for k in ("x", "y")]
            self.clips[c.get("id")] += [self.clips[c.get("id")][0] + float(r.get("width")),
                                        self.clips[c.get("id")][1] + float(r.get("height"))]
        self.walk(root, 0.0, 0.0, None, 12.0, None)

    def walk(self, el, ox, oy, clip, size, owner):
        tag = el.tag[len(NS):] if el.tag.startswith(NS) else el.tag
        if tag == "clipPath":
            return
        size = float(el.get("font-size", size))
        if tag in ("g", "svg"):
            dx, dy = translate_of(el)
            ox, oy = ox + dx, oy + dy
            m = re.match(r"url\(#(.*)\)", el.get("clip-path") or "")
            if m:
                c = self.clips[m.group(1)]
                clip = [c[0] + ox, c[1] + oy, c[2] + ox, c[3] + oy]
            if "legend-item" in (el.get("class") or "").split():
                owner = id(el)
            for child in el:
                self.walk(child, ox, oy, clip, size, owner)
        elif tag == "text":
            self.add_text(el, ox, oy, size, owner)
        elif tag == "line":
            pts = [(float(el.get("x1")), float(el.get("y1"))), (float(el.get("x2")), float(el.get("y2")))]
            self.add_path(pts, ox, oy, clip, el, owner)
        elif tag == "polyline":
            pts = [tuple(map(float, p.split(","))) for p in (el.get("points") or "").split()]
            self.add_path(pts, ox, oy, clip, el, owner)
        elif tag == "rect" and "frame" in (el.get("class") or "").split():
            x, y, w, h = (float(el.get(k)) for k in ("x", "y", "width", "height"))
            self.add_path([(x, y), (x + w, y), (x + w, y + h), (x, y + h), (x, y)], ox, oy, None, el, owner)

    def add_text(self, el, ox, oy, size, owner):
        if not "".join(el.itertext()).strip():
            return
        bold = el.get("font-weight") == "bold"
        b = text_box(el, size, bold)
        tr = el.get("transform") or ""
        if "rotate(-90)" in tr:
            tx, ty = translate_of(el)
            b = [b[1], -b[2], b[3], -b[0]]  # (x, y) -> (y, -x)
            b = [tx + b[0], ty + b[1], tx + b[2], ty + b[3]]
        else:
            x, y = float(el.get("x", "0")), float(el.get("y", "0"))
            b = [x + b[0], y + b[1], x + b[2], y + b[3]]
        self.texts.append({"text": "".join(el.itertext()), "class": el.get("class"), "owner": owner,
                           "box": [b[0] + ox, b[1] + oy, b[2] + ox, b[3] + oy]})

    def add_path(self, pts, ox, oy, clip, el, owner):
        what = (el.get("class") or "") or "line"
        for a, b in zip(pts, pts[1:]):
            a, b = (a[0] + ox, a[1] + oy), (b[0] + ox, b[1] + oy)
            if clip is not None:
                s = clip_segment(a, b, clip)
                if s is None:
                    continue
                a, b = s
            self.segments.append({"a": a, "b": b, "what": what, "owner": owner})

    def collisions(self):
        out = []
        for i, t in enumerate(self.texts):
            for u in self.texts[i + 1:]:
                p, q = t["box"], u["box"]
                if min(p[2], q[2]) - max(p[0], q[0]) > 0.5 and min(p[3], q[3]) - max(p[1], q[1]) > 0.5:
                    out.append({"text": t["text"], "other_text": u["text"]})
            for s in self.segments:
                if s["owner"] is not None and s["owner"] == t["owner"]:
                    continue  # a legend item's own swatch
                if segment_hits_box(s["a"], s["b"], t["box"]):
                    out.append({"text": t["text"], "line": s["what"], "at": [round(v, 1) for v in s["a"]]})
        return out


def main():
    root = ET.parse(sys.argv[1]).getroot()
    layout = Layout(root)
    width = float(root.get("width"))
    outside = [t["text"] for t in layout.texts if t["box"][0] < -0.5 or t["box"][2] > width + 0.5]
    print(json.dumps({"collisions": layout.collisions(), "outside_page": outside, "texts": len(layout.texts),
                      "segments": len(layout.segments)}))


if __name__ == "__main__":
    main()
