#!/usr/bin/python3
"""Plans the default rotation of a built-in object on a microdex-server and plots the
finger centres of every step (world frame) into an SVG file.

    MICRODEX_PYTHON_STUBS=build/client/python/gen \
        /usr/bin/python3 client/python/plan_example.py --server 127.0.0.1:50051 \
        --object polygon --svg plan.svg
"""

import argparse
import sys

import microdex_client as mc

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]


def plot(plan, path):
    """Each finger's centre after every step as a polyline, gaiting paths dashed."""
    tracks = {}
    points = []
    for step in plan.steps:
        for finger, position in enumerate(step.fingers_world_um):
            if position.HasField("centre_um"):
                p = (position.centre_um.x_um, position.centre_um.y_um)
                tracks.setdefault(finger, []).append(p)
                points.append(p)
        points.extend((p.x_um, p.y_um) for p in step.path_world_um)
    if not points:
        points = [(0.0, 0.0)]
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    margin = 10.0
    x0, y0 = min(xs) - margin, min(ys) - margin
    width, height = max(xs) - x0 + margin, max(ys) - y0 + margin
    scale = 600.0 / max(width, height)

    def xy(p):
        return "%.2f,%.2f" % ((p[0] - x0) * scale, (y0 + height - p[1]) * scale)

    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d">'
           % (width * scale, height * scale), '<rect width="100%" height="100%" fill="white"/>']
    for step in plan.steps:
        if len(step.path_world_um) > 1:
            out.append('<polyline points="%s" fill="none" stroke="#888" stroke-dasharray="4 3"/>'
                       % " ".join(xy((p.x_um, p.y_um)) for p in step.path_world_um))
    for finger, track in sorted(tracks.items()):
        colour = COLOURS[finger % len(COLOURS)]
        out.append('<polyline points="%s" fill="none" stroke="%s" stroke-width="2"/>'
                   % (" ".join(xy(p) for p in track), colour))
        out.append('<text x="%s" y="%s" fill="%s" font-size="14">finger %d</text>'
                   % (*xy(track[0]).split(","), colour, finger))
    out.append('<text x="8" y="18" font-size="14">%s: cost %.3f um, %d steps</text>'
               % (mc.status_name(plan), plan.cost_um, len(plan.steps)))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--server", default="127.0.0.1:50051")
    parser.add_argument("--token")
    parser.add_argument("--ca-file")
    parser.add_argument("--object", default="polygon", help="a built-in object name")
    parser.add_argument("--rotation-deg", type=float)
    parser.add_argument("--svg", default="plan.svg")
    args = parser.parse_args()

    client = mc.Client(args.server, token=args.token, ca_file=args.ca_file)
    if not client.serving():
        print("server %s is not serving" % args.server, file=sys.stderr)
        return 1
    reply = client.plan(builtin=args.object, rotation_deg=args.rotation_deg)
    plan = reply.plan
    print("%s: %s, cost %.3f um, reached %.2f deg (requested %.2f), %d roll + %d gaiting steps, "
          "maps from %s" % (args.object, mc.status_name(plan), plan.cost_um,
                            plan.rotation_deg_reached, plan.rotation_deg_requested,
                            plan.roll_steps, plan.gaiting_steps, reply.cache_tier))
    for step in plan.steps:
        finger = "" if step.finger < 0 else " finger %d" % step.finger
        print("  %-6s%s -> %.2f deg, contacts %s" % (
            mc.action_name(step), finger, step.rotation_deg,
            ", ".join("%d@%d" % (c.finger, c.sample) for c in step.contacts)))
    plot(plan, args.svg)
    print("wrote", args.svg)
    return 0


if __name__ == "__main__":
    sys.exit(main())
