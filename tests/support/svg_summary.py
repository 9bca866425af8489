#!/usr/bin/python3
"""Parses an SVG file with the standard library's XML parser (the well-formedness check)
and prints a JSON summary of each plot: axes, ticks, series, markers, reference lines and
the legend. Used by the C++ tests (tests/api/svg_test, tests/api/plots_test)."""
import json
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import svg_layout  # noqa: E402

NS = "{http://www.w3.org/2000/svg}"


def classes(e):
    return (e.get("class") or "").split()


def text_of(e):
    return "".join(e.itertext())


def points(poly):
    out = []
    for pair in (poly.get("points") or "").split():
        x, y = pair.split(",")
        out.append([float(x), float(y)])
    return out


def axis(g):
    ticks = [[float(t.get("data-value")), float(t.get("data-px")), text_of(t)]
             for t in g.iter(NS + "text") if "tick-label" in classes(t)]
    label = [text_of(t) for t in g.iter(NS + "text") if "axis-label" in classes(t)]
    return {"label": label[0] if label else None, "ticks": ticks}


def plot(g):
    p = {"title": None, "x": None, "y": None, "series": [], "markers": [], "reflines": [],
         "legend": [], "no_data": False, "no_data_text": "", "note": None, "caption": None, "key": [],
         "labels": []}
    for e in g.iter():
        c = classes(e)
        if e.tag == NS + "text" and "title" in c:
            p["title"] = text_of(e)
        elif e.tag == NS + "text" and "note" in c:
            p["note"] = text_of(e) if p["note"] is None else p["note"] + " " + text_of(e)
        elif e.tag == NS + "text" and "no-data" in c:
            p["no_data"] = True
            p["no_data_text"] = (p["no_data_text"] + " " + text_of(e)).strip()
        elif e.tag == NS + "text" and "caption" in c:
            p["caption"] = text_of(e)
        elif e.tag == NS + "text" and "key" in c:
            p["key"].append(text_of(e))
        elif e.tag == NS + "text" and ("marker-label" in c or "refline-label" in c):
            p["labels"].append(text_of(e))
        elif e.tag == NS + "g" and "axis" in c and "x" in c:
            p["x"] = axis(e)
        elif e.tag == NS + "g" and "axis" in c and "y" in c:
            p["y"] = axis(e)
        elif e.tag == NS + "g" and "series" in c:
            p["series"].append({
                "name": e.get("data-name"),
                "polylines": [points(l) for l in e.iter(NS + "polyline")],
                "circles": [[float(k.get("cx")), float(k.get("cy"))] for k in e.iter(NS + "circle")]
                + [[float(k.get("x")) + float(k.get("width")) / 2, float(k.get("y")) + float(k.get("height")) / 2]
                   for k in e.iter(NS + "rect")]
                + [[0.0, 0.0] for k in e.iter(NS + "path")],
            })
        elif e.tag == NS + "g" and "marker" in c:
            p["markers"].append({"x": float(e.get("data-x")), "label": e.get("data-label")})
        elif e.tag == NS + "g" and "refline" in c:
            p["reflines"].append({"y": float(e.get("data-y")), "label": e.get("data-label")})
        elif e.tag == NS + "g" and "legend-item" in c:
            p["legend"].append(text_of(e))
    return p


def main():
    root = ET.parse(sys.argv[1]).getroot()
    clip_ids = [c.get("id") for c in root.iter(NS + "clipPath")]
    out = {
        "root": root.tag,
        "width": root.get("width"),
        "height": root.get("height"),
        "plots": [plot(g) for g in root.iter(NS + "g") if "plot" in classes(g)],
        "clip_ids": clip_ids,
        "texts": [text_of(t) for t in root.iter(NS + "text")],
        "footer": [text_of(t) for t in root.iter(NS + "text") if "footer" in classes(t)],
    }
    layout = svg_layout.Layout(root)
    out["collisions"] = layout.collisions()
    out["outside_page"] = [t["text"] for t in layout.texts
                           if t["box"][0] < -0.5 or t["box"][2] > float(root.get("width")) + 0.5]
    print(json.dumps(out))


if __name__ == "__main__":
    main()
