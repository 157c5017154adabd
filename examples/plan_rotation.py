#!/usr/bin/python3
"""Plans a rotation on a microdex-server with the Python package `microdex` and plots
the finger centres of every step (world frame) into an SVG file.

After `bash scripts/demo.sh` (or scripts/build.sh and scripts/install.sh) and with a
server running (build/server/microdex-server --listen 127.0.0.1:50051):

    python3 examples/plan_rotation.py --server 127.0.0.1:50051 --object builtin:polygon \
        --rotate 206 --svg plan.svg

--object takes builtin:NAME or an object JSON file (docs/formats.md), as the command
line does. Exits 0 when a plan is found, 3 for no_path, 4 for a budget stop, 5 for an
invalid start (as `microdex plan`), 2 for bad input, 6 when the server is not serving.
"""

import argparse
import json
import sys

import microdex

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
               % (microdex.status_name(plan), plan.cost_um, len(plan.steps)))
    out.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def object_args(spec):
    """The keyword arguments of Client.plan for an object spec (builtin:NAME or a file)."""
    if spec.startswith("builtin:"):
        return {"builtin": spec[len("builtin:"):]}
    with open(spec) as f:
        data = json.load(f)
    points = data.get("vertices_um") or data.get("points_um")
    return {"shape": microdex.make_shape(data.get("name", spec), data["kind"], points)}


# The exit statuses of `microdex plan` (docs/exit-codes.md) by plan status.
EXIT_CODES = {"found": 0, "no_path": 3, "timeout": 4, "cancelled": 4, "invalid_start": 5}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--server", default="127.0.0.1:50051",
                        help="microdex-server address [127.0.0.1:50051]")
    parser.add_argument("--token-file", help="file whose first line is the bearer token")
    parser.add_argument("--ca-file", help="CA certificate of a TLS server")
    parser.add_argument("--object", default="builtin:polygon",
                        help="builtin:NAME or an object JSON file [builtin:polygon]")
    parser.add_argument("--rotate", type=float, metavar="DEG",
                        help="rotation, counter-clockwise positive [the built-in's scenario, else 90]")
    parser.add_argument("--svg", default="plan.svg", help="write the plot here [plan.svg]")
    args = parser.parse_args()

    token = None
    if args.token_file:
        with open(args.token_file) as f:
            token = f.readline().strip()
    client = microdex.Client(args.server, token=token, ca_file=args.ca_file)
    if not client.serving():
        print("server %s is not serving" % args.server, file=sys.stderr)
        return 6
    try:
        reply = client.plan_reply(rotate=args.rotate, **object_args(args.object))
    except (microdex.PlanRejected, OSError, ValueError, KeyError) as error:
        print("error: %s" % error, file=sys.stderr)
        return 2
    plan = reply.plan
    status = microdex.status_name(plan)
    print("%s: %s, cost %.3f um, reached %.2f deg (requested %.2f), %d roll + %d gaiting steps, "
          "maps from %s" % (args.object, status, plan.cost_um, plan.rotation_deg_reached,
                            plan.rotation_deg_requested, plan.roll_steps, plan.gaiting_steps,
                            reply.cache_tier))
    for step in plan.steps:
        finger = "" if step.finger < 0 else " finger %d" % step.finger
        print("  %-6s%s -> %.2f deg, contacts %s" % (
            microdex.action_name(step), finger, step.rotation_deg,
            ", ".join("%d@%d" % (c.finger, c.sample) for c in step.contacts)))
    if status == "found":
        plot(plan, args.svg)
        print("wrote", args.svg)
    return EXIT_CODES[status]


if __name__ == "__main__":
    sys.exit(main())
