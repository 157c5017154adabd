#!/usr/bin/env python3
"""Writes the built-in object files planner/data/<name>.json (docs/model.md sections 1, 9).

The JSON files are the committed source of truth and are compiled into the planner
library; this script documents how they were made and regenerates them:
    python3 tools/make_builtin_objects.py [output_dir]   (default: planner/data)
Coordinates are in um with at most 3 decimals.
"""
import json
import math
import os
import sys

MAX_CURVE_SPACING_UM = 0.8  # below the 1 um scenario step


def arc(cx, cy, radius, start_deg, end_deg):
    """Points of a circular arc from start to end (both included), spaced <= 0.8 um."""
    sweep = math.radians(end_deg - start_deg)
    n = max(1, math.ceil(abs(sweep) * radius / MAX_CURVE_SPACING_UM))
    a0 = math.radians(start_deg)
    return [(cx + radius * math.cos(a0 + sweep * k / n),
             cy + radius * math.sin(a0 + sweep * k / n)) for k in range(n + 1)]


def arbitrary():
    """Fig. 7 stand-in, about 150 x 100 um, counter-clockwise: a straight bottom edge,
    a round bulge on the right, a 20 um wide and deep notch in the top edge, a rounded
    top-left shoulder and a gently concave left side. Real corners (turning > 20 deg):
    the bottom-left corner, the four notch corners and the shoulder-to-side join."""
    pts = [(0.0, 0.0)]                                   # bottom-left corner
    pts += arc(100.0, 50.0, 50.0, -90.0, 90.0)           # bulge, tangent to the bottom edge
    pts += [(70.0, 100.0), (70.0, 80.0), (50.0, 80.0), (50.0, 100.0)]  # notch
    pts += arc(30.0, 70.0, 30.0, 90.0, 180.0)            # shoulder, tangent to the top edge
    # Left side: a concave arc through (0, 70) and (0, 0) with an 8 um sagitta.
    chord, sagitta = 70.0, 8.0
    radius = (chord ** 2 / 4 + sagitta ** 2) / (2 * sagitta)
    half_deg = math.degrees(math.asin(chord / 2 / radius))
    side = arc(sagitta - radius, 35.0, radius, half_deg, -half_deg)
    pts += side[1:-1]                                    # ends coincide with neighbours
    return {"name": "arbitrary", "kind": "curve", "points_um": pts}


def polygon():
    """Fig. 8 stand-in: an irregular convex hexagon about 83 x 90 um."""
    v = [(0, 0), (55, -5), (80, 30), (65, 82), (20, 85), (-3, 45)]
    return {"name": "polygon", "kind": "polygon", "vertices_um": v}


def square200():
    h = 100.0
    return {"name": "square200", "kind": "polygon",
            "vertices_um": [(-h, -h), (h, -h), (h, h), (-h, h)]}


def ellipse_points(name, a, b, n=720):
    pts = [(a * math.cos(2 * math.pi * k / n), b * math.sin(2 * math.pi * k / n))
           for k in range(n)]
    return {"name": name, "kind": "curve", "points_um": pts}


def dedupe(points):
    """Rounds to 3 decimals and drops consecutive duplicates (and a closing copy)."""
    out = []
    for x, y in points:
        p = [round(x, 3) + 0.0, round(y, 3) + 0.0]  # + 0.0 turns -0.0 into 0.0
        if not out or p != out[-1]:
            out.append(p)
    if len(out) > 1 and out[0] == out[-1]:
        out.pop()
    return out


def write(obj, out_dir):
    key = "vertices_um" if obj["kind"] == "polygon" else "points_um"
    obj[key] = dedupe(obj[key])
    rows = ",\n".join("    [%s, %s]" % (fmt(x), fmt(y)) for x, y in obj[key])
    text = ('{\n  "name": %s,\n  "kind": %s,\n  "%s": [\n%s\n  ]\n}\n'
            % (json.dumps(obj["name"]), json.dumps(obj["kind"]), key, rows))
    with open(os.path.join(out_dir, obj["name"] + ".json"), "w") as f:
        f.write(text)


def fmt(value):
    text = "%.3f" % value
    return text.rstrip("0").rstrip(".") if "." in text else text


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "planner", "data")
    for obj in (arbitrary(), polygon(), square200(), ellipse_points("disk", 50.0, 50.0),
                ellipse_points("ellipse", 60.0, 35.0)):
        write(obj, out_dir)


if __name__ == "__main__":
    main()
