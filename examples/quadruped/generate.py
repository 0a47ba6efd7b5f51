#!/usr/bin/env python3
"""Writes quadruped.json: a cartoon dog with four two-bone legs and a two-bone tail, trotting.

    python3 examples/quadruped/generate.py > examples/quadruped/quadruped.json

A rig written apart from the walker, to try the bends on a body they were not tuned on. The
trot is a bouncing gait: the diagonal pairs (near front with far hind, far front with near hind)
touch down and lift off together, twice a cycle. Each paw is planted through its stance (no
sliding) and swings forward on an eased arc; two-bone inverse kinematics gives the leg angles.
The body is highest where the pairs change over and sinks through each stance, so a stance leg
is straight (at its hinge limit) as it lands and as it pushes off, and bent between: the case
where a straight knee leaves its limit. The tail swings up and down with the bounce, its tip
lagging its base.

Conventions as the walker's: y up, facing +x, angles in degrees; the left side is the near side.
"""

import json
import math
import sys

FPS = 24
FRAMES = 18  # one trot cycle: 0.75 s
SPEED = 96.0  # rig units per second
STRIDE = SPEED * FRAMES / FPS  # travel per cycle
DUTY = 0.5  # share of the cycle a paw is on the ground

SPINE = 74.0  # hip joint to shoulder joint
UPPER = 28.0  # each leg bone
LOWER = 28.0
PAW = 12.0
PAW_UP = 4.0  # the wrist above the ground when the paw is planted
REACH = 1.002  # the stance leg at touch-down over-reaches a little: straight
BOB = 3.0  # how far the body sinks through a stance
LIFT = 15.0  # paw lift at mid-swing
NECK = 24.0
HEAD = 22.0
TAIL_1 = 20.0
TAIL_2 = 20.0

# The stance at touch-down reaches a quarter stride ahead of its hip: the body's height there.
QUARTER = STRIDE * DUTY / 2
TOP = math.sqrt((REACH * (UPPER + LOWER)) ** 2 - QUARTER**2) + PAW_UP

# Legs: name, attached at (x along the spine), phase of touch-down, near (drawn in front).
# The hind paws land a little before their diagonal front paws, as a dog's do.
LEGS = [
    ("front_l", SPINE, 0.0, True),
    ("hind_r", 0.0, -0.05, False),
    ("front_r", SPINE, 0.5, False),
    ("hind_l", 0.0, 0.45, True),
]


def body_y(f):
    """Highest at the changeovers (phases 0 and 0.5), lowest in mid-stance."""
    return TOP - BOB * (1 - math.cos(4 * math.pi * f / FRAMES)) / 2


def paw_target(attach_x, phase, f):
    """The wrist's world position on frame f: planted through the stance, an eased arc in swing."""
    p = (f / FRAMES - phase) % 1.0
    # The cycle this touch-down belongs to: touch-down at frame f0 = f - p * FRAMES.
    f0 = f - p * FRAMES
    x_td = attach_x + SPEED * f0 / FPS + QUARTER
    if p < DUTY:
        return x_td, PAW_UP
    u = (p - DUTY) / (1 - DUTY)
    x_lo = x_td
    ease = (1 - math.cos(math.pi * u)) / 2
    return x_lo + STRIDE * ease, PAW_UP + LIFT * math.sin(math.pi * u) ** 1.5


def two_bone(hip, target):
    """World angles (degrees) of the upper and lower bone reaching from hip to target, the
    middle joint on the front (+x) side; a target out of reach gives the straight leg."""
    dx, dy = target[0] - hip[0], target[1] - hip[1]
    d = math.hypot(dx, dy)
    reach = UPPER + LOWER
    base = math.atan2(dy, dx)
    if d >= reach:
        return math.degrees(base), math.degrees(base)
    # Law of cosines: the angle at the hip between the line to the target and the upper bone.
    a = math.acos(max(-1.0, min(1.0, (UPPER**2 + d**2 - LOWER**2) / (2 * UPPER * d))))
    # The leg hangs down: turning toward +x from the downward line is a positive turn.
    upper = base + a
    knee = (hip[0] + UPPER * math.cos(upper), hip[1] + UPPER * math.sin(upper))
    lower = math.atan2(target[1] - knee[1], target[0] - knee[0])
    return math.degrees(upper), math.degrees(lower)


def paw_angle(phase, f):
    """The paw's world angle: level in stance, curled under in swing."""
    p = (f / FRAMES - phase) % 1.0
    if p < DUTY:
        return 0.0
    u = (p - DUTY) / (1 - DUTY)
    return -70.0 * math.sin(math.pi * u) ** 0.8


def fmt(v):
    r = round(v, 3)
    return 0.0 if r == 0 else r


def keys(values):
    return [{"frame": f, "value": v} for f, v in enumerate(values)]


def trot():
    timelines = {}
    rotate = {}
    xs, ys = [], []
    for f in range(FRAMES):
        x0, y0 = SPEED * f / FPS, body_y(f)
        xs.append(fmt(x0))
        ys.append(fmt(y0 - TOP))
        for name, attach, phase, _near in LEGS:
            hip = (x0 + attach, y0)
            up, lo = two_bone(hip, paw_target(attach, phase, f))
            paw = paw_angle(phase, f)
            # Setup: the upper bone points down (-90), the lower continues it, the paw points
            # forward (+90 from the lower bone).
            rotate.setdefault(f"upper_{name}", []).append(fmt(up + 90))
            rotate.setdefault(f"lower_{name}", []).append(fmt(lo - up))
            rotate.setdefault(f"paw_{name}", []).append(fmt(paw - lo - 90))
        bounce = math.sin(4 * math.pi * f / FRAMES)
        rotate.setdefault("tail_1", []).append(fmt(12 * bounce))
        rotate.setdefault("tail_2", []).append(fmt(22 * math.sin(4 * math.pi * f / FRAMES - 1.3)))
        rotate.setdefault("neck", []).append(fmt(-4 * bounce))
        rotate.setdefault("head", []).append(fmt(5 * math.sin(4 * math.pi * f / FRAMES - 0.8)))
    translate = [[x, y] for x, y in zip(xs, ys)]
    timelines["spine"] = {
        "translate": keys(translate) + [{"frame": FRAMES, "value": [fmt(STRIDE), 0.0]}]
    }
    for bone, values in rotate.items():
        timelines[bone] = {"rotate": keys(values)}
    return {"frames": FRAMES, "loop": True, "timelines": timelines}


def bones():
    out = [{"name": "spine", "x": 0.0, "y": fmt(TOP), "length": SPINE}]
    for name, attach, _phase, _near in LEGS:
        out += [
            {
                "name": f"upper_{name}",
                "parent": "spine",
                "x": attach,
                "rotation": -90,
                "length": UPPER,
                "bend": {"front": 1, "child": f"lower_{name}", "child_bias": -1, "alpha_deg": 60},
            },
            {
                "name": f"lower_{name}",
                "parent": f"upper_{name}",
                "x": UPPER,
                "length": LOWER,
                "bend": {
                    "front": 1,
                    "child": f"paw_{name}",
                    "child_bias": 1,
                    "alpha_deg": 70,
                    "hinge_limit_deg": 178,
                },
            },
            {"name": f"paw_{name}", "parent": f"lower_{name}", "x": LOWER, "rotation": 90, "length": PAW},
        ]
    out += [
        {"name": "neck", "parent": "spine", "x": SPINE, "rotation": 50, "length": NECK},
        {"name": "head", "parent": "neck", "x": NECK, "rotation": -50, "length": HEAD},
        {
            "name": "tail_1",
            "parent": "spine",
            "x": -4.0,
            "rotation": 150,
            "length": TAIL_1,
            "bend": {"front": -1, "child": "tail_2", "child_bias": 1, "alpha_deg": 20},
        },
        {
            "name": "tail_2",
            "parent": "tail_1",
            "x": TAIL_1,
            "rotation": -25,
            "length": TAIL_2,
            "bend": {"front": -1},
        },
    ]
    return out


INK = "#1d1a1f"
FUR = "#d58b48"
FUR_FAR = "#a9692f"
BELLY = "#f1d3a8"


def ellipse(cx, cy, rx, ry):
    k = 0.5523
    return (
        f"M{fmt(cx + rx)},{fmt(cy)} C{fmt(cx + rx)},{fmt(cy + k * ry)} {fmt(cx + k * rx)},{fmt(cy + ry)} {fmt(cx)},{fmt(cy + ry)} "
        f"C{fmt(cx - k * rx)},{fmt(cy + ry)} {fmt(cx - rx)},{fmt(cy + k * ry)} {fmt(cx - rx)},{fmt(cy)} "
        f"C{fmt(cx - rx)},{fmt(cy - k * ry)} {fmt(cx - k * rx)},{fmt(cy - ry)} {fmt(cx)},{fmt(cy - ry)} "
        f"C{fmt(cx + k * rx)},{fmt(cy - ry)} {fmt(cx + rx)},{fmt(cy - k * ry)} {fmt(cx + rx)},{fmt(cy)} Z"
    )


def strokes():
    out = []
    for name, _attach, _phase, near in LEGS:
        fill = FUR if near else FUR_FAR
        order = 60 if near else 10
        out.append({
            "name": f"leg_{name}", "bones": [f"upper_{name}", f"lower_{name}"], "kind": "limb",
            "path": f"M0,0 L{fmt(UPPER + LOWER)},0", "width": [14, 8], "fill": fill, "ink": INK,
            "ink_width": 1.8, "order": order,
        })
        # The paw in the paw bone's frame: x forward from the wrist, y up (a quarter turn).
        out.append({
            "name": f"paw_{name}", "bones": [f"paw_{name}"], "kind": "shape",
            "path": "M-5,-3 C-6,1 -4,5 1,5 L10,4 C14,3.5 15,-1 13,-3.5 C10,-5 -1,-5.5 -5,-3 Z",
            "fill": fill, "ink": INK, "ink_width": 1.8, "order": order + 1,
        })
    out += [
        {"name": "tail", "bones": ["tail_1", "tail_2"], "kind": "limb",
         "path": f"M0,0 L{fmt(TAIL_1 + TAIL_2)},0", "width": [8, 3], "fill": FUR, "ink": INK,
         "ink_width": 1.8, "order": 20},
        {"name": "body", "bones": ["spine"], "kind": "shape", "path": ellipse(SPINE / 2, 4, SPINE / 2 + 14, 19),
         "fill": FUR, "ink": INK, "ink_width": 1.8, "order": 30},
        {"name": "belly", "bones": ["spine"], "kind": "shape", "path": ellipse(SPINE / 2 + 4, -6, SPINE / 2 - 6, 8),
         "fill": BELLY, "order": 31},
        {"name": "head", "bones": ["head"], "kind": "shape", "path": ellipse(8, 0, 15, 13),
         "fill": FUR, "ink": INK, "ink_width": 1.8, "order": 80},
        {"name": "snout", "bones": ["head"], "kind": "shape", "path": ellipse(24, -5, 10, 6.5),
         "fill": BELLY, "ink": INK, "ink_width": 1.8, "order": 81},
        {"name": "nose", "bones": ["head"], "kind": "shape", "path": ellipse(33, -3, 3.2, 2.6),
         "fill": INK, "order": 82},
        {"name": "eye", "bones": ["head"], "kind": "shape", "path": ellipse(14, 5, 3, 3.8),
         "fill": "#ffffff", "ink": INK, "ink_width": 1.2, "order": 82},
        {"name": "pupil", "bones": ["head"], "kind": "shape", "path": ellipse(15.2, 4.6, 1.5, 2),
         "fill": INK, "order": 83},
        {"name": "ear", "bones": ["head"], "kind": "shape",
         "path": "M0,8 C-4,6 -9,-2 -8,-10 C-7,-14 -2,-12 1,-6 C3,-2 3,4 0,8 Z",
         "fill": FUR_FAR, "ink": INK, "ink_width": 1.8, "order": 84},
    ]
    return out


def rig():
    return {
        "format": "toonbend/1",
        "name": "quadruped",
        "fps": FPS,
        "y": "up",
        "bend": {"b_max_deg": 80, "v_max": 180, "alpha_deg": 30, "motion_space": "world"},
        "bones": bones(),
        "strokes": strokes(),
        "clips": {"trot": trot()},
    }


if __name__ == "__main__":
    json.dump(rig(), sys.stdout, indent=1)
    sys.stdout.write("\n")
