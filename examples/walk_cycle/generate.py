#!/usr/bin/env python3
"""Writes walker.json: the built-in rubber-hose walker and its clips `walk`, `run`, `throw`.

    python3 examples/walk_cycle/generate.py > examples/walk_cycle/walker.json
    python3 examples/walk_cycle/generate.py --hose > examples/walk_cycle/walker_hose.json

`--hose` writes the `hose` variant: the same walker and clips with the arms drawn as rubber
hoses (each arm one curve of fixed length from shoulder to wrist, flopping through straight
when the elbow changes sides), the legs as the paper's arcs, and a fourth clip, `wave`, whose
elbow changes sides.

The walk is keyed from a real walk's sagittal joint angles over one gait cycle (the table
below, measured from a motion capture of a plain walk; see docs/walker.md), resampled to a
28-frame cycle at 24 fps and pushed the way cartoon walks are: a deeper knee in the down pose
(so a bigger bob), a longer arm swing, a forward lean. The hips are moved so that the stance
foot stays planted (no sliding) and the lowest shoe touches the ground. `run` and `throw` are
keyed from poses written here. Every clip travels.

Conventions of the rig (see the crate docs): y up, the character faces +x; angles in degrees.
The walker's left side is the near side (drawn in front); its right limbs are behind and darker.
"""

import json
import math
import sys

FPS = 24

# ---------------------------------------------------------------- proportions (rig units)
HIP_Y = 78.0  # setup height of the hip joint
PELVIS = 10.0
TORSO = 52.0
HEAD = 62.0  # head bone: neck to crown
THIGH = 36.0
SHIN = 36.0
FOOT = 20.0  # ankle to toe
ANKLE_UP = 6.0  # sole below the ankle
UPPER_ARM = 30.0
FOREARM = 28.0
HAND = 12.0
SHOULDER_AT = 44.0  # along the torso
FLAT_FOOT = 77.0  # reference foot angle at which the sole is level

# ---------------------------------------------------------------- the reference walk
# phase, L thigh, L knee, L foot, R thigh, R knee, R foot, L upper arm, L elbow, R upper arm, R elbow, hip
WALK_TABLE = [
    (0.000, 34, 16, 106, -22, 0, 54, -24, 5, 7, 42, 0.00),
    (0.062, 34, 23, 88, -28, 0, 42, -27, 4, 7, 42, -0.06),
    (0.125, 31, 30, 77, -20, 23, 16, -25, 4, 4, 42, 0.07),
    (0.188, 20, 22, 77, -3, 56, -5, -18, 7, 1, 37, 0.43),
    (0.250, 10, 16, 77, 10, 67, 8, -9, 11, -2, 33, 0.73),
    (0.312, 4, 14, 76, 21, 66, 34, 1, 18, -7, 32, 0.74),
    (0.375, 0, 16, 76, 28, 54, 60, 10, 25, -13, 34, 0.54),
    (0.438, -14, 0, 74, 31, 32, 88, 19, 31, -18, 33, 0.41),
    (0.500, -21, 0, 69, 36, 26, 104, 25, 36, -22, 30, 0.23),
    (0.562, -28, 0, 57, 34, 30, 85, 24, 42, -21, 19, 0.08),
    (0.625, -25, 16, 27, 32, 38, 72, 18, 44, -17, 12, 0.16),
    (0.688, -7, 50, 7, 22, 33, 71, 13, 39, -14, 12, 0.45),
    (0.750, 8, 65, 16, 12, 26, 70, 8, 30, -11, 18, 0.78),
    (0.812, 22, 66, 37, 6, 24, 69, 0, 24, -5, 22, 0.83),
    (0.875, 31, 50, 68, -3, 18, 66, -10, 18, 0, 32, 0.80),
    (0.938, 32, 25, 95, -11, 12, 61, -18, 12, 5, 37, 0.69),
]


def periodic_sample(phases, values, p):
    """Catmull-Rom through periodic samples at `phases` (in [0, 1)), evaluated at phase p."""
    n = len(phases)
    p %= 1.0
    i = max(k for k in range(n) if phases[k] <= p)
    j = (i + 1) % n
    p0, p1 = phases[i], phases[j] + (1.0 if j == 0 else 0.0)
    t = (p - p0) / (p1 - p0)
    v0, v1, v2, v3 = values[(i - 1) % n], values[i], values[j], values[(j + 1) % n]
    return 0.5 * (
        2 * v1 + (-v0 + v2) * t + (2 * v0 - 5 * v1 + 4 * v2 - v3) * t * t + (-v0 + 3 * v1 - 3 * v2 + v3) * t ** 3
    )


def pose_track(keys, p):
    """Catmull-Rom through (phase, value) keys of a periodic track."""
    return periodic_sample([k[0] for k in keys], [k[1] for k in keys], p)


# ---------------------------------------------------------------- forward kinematics (as src/anim.rs)
def leg_points(hip, thigh, knee, foot):
    """World points of one leg from the hip joint: knee, ankle, heel and toe of the sole."""
    a_thigh = math.radians(-90 + thigh)
    knee_p = (hip[0] + THIGH * math.cos(a_thigh), hip[1] + THIGH * math.sin(a_thigh))
    a_shin = a_thigh - math.radians(knee)
    ankle = (knee_p[0] + SHIN * math.cos(a_shin), knee_p[1] + SHIN * math.sin(a_shin))
    a_foot = math.radians(foot - FLAT_FOOT)
    c, s = math.cos(a_foot), math.sin(a_foot)

    def on_foot(x, y):
        return (ankle[0] + c * x - s * y, ankle[1] + s * x + c * y)

    return knee_p, ankle, on_foot(-7.0, -ANKLE_UP), on_foot(FOOT + 4.0, -ANKLE_UP + 1.0)


def place_hips(frames, leg_angles, keyed_x=None):
    """Hip positions that keep the stance foot planted and the lowest sole on the ground.

    `leg_angles(f)` gives ((thigh, knee, foot) left, (thigh, knee, foot) right) at frame f.
    With `keyed_x`, x comes from it and only the height is solved.
    Returns [(x, y)] for frames 0..frames (inclusive: the last is the next cycle's frame 0).
    """
    out = []
    x = 0.0
    prev = None
    for f in range(frames + 1):
        legs = leg_angles(f)
        rel = [leg_points((0.0, 0.0), *leg) for leg in legs]
        lows = [min(r[2][1], r[3][1]) for r in rel]
        stance = 0 if lows[0] <= lows[1] else 1
        low_pt = min((rel[stance][2], rel[stance][3]), key=lambda q: q[1])
        y = -lows[stance]
        if keyed_x is not None:
            x = keyed_x(f)
        elif prev is not None:
            p_stance, p_rel = prev
            # Same foot as last frame: move the hips so its lowest point keeps its x.
            # The same point (heel or toe) of the same foot: the contact may roll from heel
            # to toe, but a point on the ground does not slide.
            k = 2 if p_rel[p_stance][2][1] <= p_rel[p_stance][3][1] else 3
            x -= rel[p_stance][k][0] - p_rel[p_stance][k][0]
        out.append((x, y))
        prev = (stance, rel)
    return out


# ---------------------------------------------------------------- path helpers
def fmt(v):
    s = f"{v:.2f}".rstrip("0").rstrip(".")
    return "0" if s in ("-0", "") else s


def path(cmds):
    return " ".join(cmds)


def ellipse(cx, cy, rx, ry):
    k = 0.5523
    return path([
        f"M{fmt(cx + rx)},{fmt(cy)}",
        f"C{fmt(cx + rx)},{fmt(cy + k * ry)} {fmt(cx + k * rx)},{fmt(cy + ry)} {fmt(cx)},{fmt(cy + ry)}",
        f"C{fmt(cx - k * rx)},{fmt(cy + ry)} {fmt(cx - rx)},{fmt(cy + k * ry)} {fmt(cx - rx)},{fmt(cy)}",
        f"C{fmt(cx - rx)},{fmt(cy - k * ry)} {fmt(cx - k * rx)},{fmt(cy - ry)} {fmt(cx)},{fmt(cy - ry)}",
        f"C{fmt(cx + k * rx)},{fmt(cy - ry)} {fmt(cx + rx)},{fmt(cy - k * ry)} {fmt(cx + rx)},{fmt(cy)} Z",
    ])


def up_local(forward, up):
    """Bone-local (x, y) of a point given as (forward, up) from the start of a bone pointing up."""
    return (up, -forward)


def fwd_local(forward, up):
    """Bone-local (x, y) of a point given as (forward, up) from the start of a bone pointing forward."""
    return (forward, up)


def smooth_closed(points, to_local, tension=1.0):
    """A closed Catmull-Rom outline through (forward, up) points, as cubic SVG path data."""
    n = len(points)
    pts = [to_local(*p) for p in points]
    cmds = [f"M{fmt(pts[0][0])},{fmt(pts[0][1])}"]
    for i in range(n):
        p0, p1, p2, p3 = pts[(i - 1) % n], pts[i], pts[(i + 1) % n], pts[(i + 2) % n]
        c1 = (p1[0] + (p2[0] - p0[0]) * tension / 6, p1[1] + (p2[1] - p0[1]) * tension / 6)
        c2 = (p2[0] - (p3[0] - p1[0]) * tension / 6, p2[1] - (p3[1] - p1[1]) * tension / 6)
        cmds.append(f"C{fmt(c1[0])},{fmt(c1[1])} {fmt(c2[0])},{fmt(c2[1])} {fmt(p2[0])},{fmt(p2[1])}")
    cmds.append("Z")
    return path(cmds)


def ellipse_fu(forward, up, rf, ru, to_local):
    """An ellipse centred at (forward, up), radii along forward and up."""
    x, y = to_local(forward, up)
    rx, ry = abs(to_local(rf, ru)[0]), abs(to_local(rf, ru)[1])
    return ellipse(x, y, rx, ry)


# ---------------------------------------------------------------- the character
INK = "#1d1a1f"
SKIN, SKIN_FAR = "#f4c9a0", "#d9a883"
SHIRT = "#d9483b"
TROUSERS, TROUSERS_FAR = "#2f4b8f", "#243a6e"
SHOES, SHOES_FAR = "#3a2a20", "#2a1e17"
GLOVES, GLOVES_FAR = "#fbf8f0", "#ddd8cc"
INK_W = 1.8


# The arms' hose in the `hose` variant: a round hose that eases straight, whose bend side
# follows the elbow's and turns through straight over a few frames when it changes.
ARM_HOSE = {"roundness": 0.9, "realism": 0.6, "flop": "auto", "flop_frames": 4}


def bones(hose=False):
    def bend(child, bias, front=1, **kw):
        b = {"front": front, "child": child, "child_bias": bias}
        b.update(kw)
        return b

    out = [
        {"name": "hips", "x": 0, "y": HIP_Y, "rotation": 90, "length": PELVIS},
        {"name": "torso", "parent": "hips", "x": PELVIS, "length": TORSO},
        {"name": "head", "parent": "torso", "x": TORSO, "length": HEAD},
    ]
    for side in ("r", "l"):  # far side first: it is drawn behind
        out += [
            {"name": f"thigh_{side}", "parent": "hips", "rotation": 180, "length": THIGH,
             "bend": bend(f"shin_{side}", -1, alpha_deg=60)},
            {"name": f"shin_{side}", "parent": f"thigh_{side}", "x": THIGH, "length": SHIN,
             "bend": bend(f"foot_{side}", 1, alpha_deg=70, hinge_limit_deg=178)},
            {"name": f"foot_{side}", "parent": f"shin_{side}", "x": SHIN, "rotation": 90, "length": FOOT},
            {"name": f"upper_arm_{side}", "parent": "torso", "x": SHOULDER_AT, "rotation": 180,
             "length": UPPER_ARM, "bend": bend(f"forearm_{side}", 1, alpha_deg=30, **({"hose": ARM_HOSE} if hose else {}))},
            {"name": f"forearm_{side}", "parent": f"upper_arm_{side}", "x": UPPER_ARM, "length": FOREARM,
             "bend": bend(f"hand_{side}", 1, alpha_deg=25, hinge_limit_deg=178)},
            {"name": f"hand_{side}", "parent": f"forearm_{side}", "x": FOREARM, "length": HAND},
        ]
    return out


def glove(side, far):
    # Hand bone points along the forearm (down at rest): local x = down the hand, y = forward.
    fill = GLOVES_FAR if far else GLOVES
    cuff = smooth_closed([(-6.5, 1), (6.5, 1), (7.5, -4), (-7.5, -4)], lambda f, u: (-u, f), 0.4)
    # A mitten with a thumb forward and four finger bumps along its tip.
    mitt = smooth_closed([
        (-6, -3), (-7.5, -9), (-7, -15), (-4.5, -19), (-1.5, -20), (1.5, -19.5), (4.5, -17),
        (6.5, -13), (10, -10), (10.5, -6.5), (6.5, -6), (5.5, -3),
    ], lambda f, u: (-u, f), 1.0)
    fingers = path([
        "M14,-3.6 L17.2,-3.2", "M15.2,-0.6 L19.2,-0.2", "M14.8,2.6 L18.4,3",
    ])
    order_base = 30 if far else 80
    return [
        {"name": f"glove_{side}", "bones": [f"hand_{side}"], "kind": "shape", "path": mitt,
         "fill": fill, "ink": INK, "ink_width": INK_W, "order": order_base + 2},
        {"name": f"fingers_{side}", "bones": [f"hand_{side}"], "kind": "line", "path": fingers,
         "ink": INK, "ink_width": 1.2, "order": order_base + 3},
        {"name": f"cuff_{side}", "bones": [f"hand_{side}"], "kind": "shape", "path": cuff,
         "fill": fill, "ink": INK, "ink_width": INK_W, "order": order_base + 4},
    ]


def shoe(side, far):
    # Foot bone points forward along the sole when the foot is flat: local (forward, up).
    fill = SHOES_FAR if far else SHOES
    outline = smooth_closed([
        (-8, -ANKLE_UP + 1), (-9, -1), (-5, 4), (2, 5), (9, 4), (17, 4), (25, 2.5), (27.5, -1.5),
        (26, -ANKLE_UP + 0.5), (14, -ANKLE_UP - 0.5), (0, -ANKLE_UP - 0.5),
    ], fwd_local, 1.0)
    shine = path(["M17,1.2 C19.5,1.4 21.5,0.6 23,-0.6"])
    order = 21 if far else 61
    return [
        {"name": f"shoe_{side}", "bones": [f"foot_{side}"], "kind": "shape", "path": outline,
         "fill": fill, "ink": INK, "ink_width": INK_W, "order": order},
        {"name": f"shoe_shine_{side}", "bones": [f"foot_{side}"], "kind": "line", "path": shine,
         "ink": "#7a6352" if not far else "#5a463a", "ink_width": 1.4, "order": order + 1},
    ]


def strokes():
    out = []
    for side in ("r", "l"):
        far = side == "r"
        out.append({
            "name": f"leg_{side}", "bones": [f"thigh_{side}", f"shin_{side}"], "kind": "limb",
            "path": f"M0,0 L{fmt(THIGH + SHIN + 2)},0", "width": [13, 8],
            "fill": TROUSERS_FAR if far else TROUSERS, "ink": INK, "ink_width": INK_W,
            "order": 20 if far else 60,
        })
        out += shoe(side, far)
        out.append({
            "name": f"arm_{side}", "bones": [f"upper_arm_{side}", f"forearm_{side}"], "kind": "limb",
            "path": f"M0,0 L{fmt(UPPER_ARM + FOREARM + 1)},0", "width": [10, 6.5],
            "fill": SKIN_FAR if far else SKIN, "ink": INK, "ink_width": INK_W,
            "order": 30 if far else 80,
        })
        out += glove(side, far)
    # Torso: a bean, wider at the belly, on the torso bone (pointing up): (forward, up).
    bean = smooth_closed([
        (-12, -6), (2, -9), (15, -3), (18, 12), (14, 30), (9, 46), (0, 53), (-10, 50), (-14, 36),
        (-13, 18), (-16, 4),
    ], up_local, 1.0)
    out.append({"name": "torso", "bones": ["torso"], "kind": "shape", "path": bean, "fill": SHIRT,
                "ink": INK, "ink_width": INK_W, "order": 40})
    # Trousers' top: shorts over the hips, on the hips bone.
    shorts = smooth_closed([(-14, 12), (16, 13), (17, 0), (12, -8), (-11, -8), (-16, 1)], up_local, 0.8)
    out.append({"name": "shorts", "bones": ["hips"], "kind": "shape", "path": shorts, "fill": TROUSERS,
                "ink": INK, "ink_width": INK_W, "order": 41})
    out.append({"name": "buttons", "bones": ["torso"], "kind": "shape",
                "path": ellipse_fu(12, 24, 1.8, 1.8, up_local) + " " + ellipse_fu(13.5, 36, 1.8, 1.8, up_local),
                "fill": "#f2d16b", "ink": INK, "ink_width": 1.0, "order": 42})
    # Head: a big round head with ears, on the head bone (pointing up from the neck).
    head = smooth_closed([
        (0, 0), (14, 4), (25, 16), (28, 32), (23, 48), (10, 58), (-7, 59), (-21, 50), (-28, 33),
        (-25, 15), (-14, 4),
    ], up_local, 1.0)
    out += [
        {"name": "head", "bones": ["head"], "kind": "shape", "path": head, "fill": SKIN, "ink": INK,
         "ink_width": INK_W, "order": 90},
        {"name": "ear_front", "bones": ["head"], "kind": "shape",
         "path": ellipse_fu(-10, 30, 5, 7, up_local), "fill": SKIN, "ink": INK, "ink_width": INK_W, "order": 91},
        {"name": "ear_inner", "bones": ["head"], "kind": "line",
         "path": path(["M{},{} Q{},{} {},{}".format(*map(fmt, (*up_local(-9, 34), *up_local(-13, 30), *up_local(-9, 26))))]),
         "ink": INK, "ink_width": 1.2, "order": 92},
        {"name": "hair", "bones": ["head"], "kind": "shape",
         "path": smooth_closed([(-4, 58), (6, 60), (4, 66), (-1, 63), (-5, 68), (-8, 61)], up_local, 0.6),
         "fill": "#3a2a20", "ink": INK, "ink_width": 1.2, "order": 93},
    ]
    for i, (f, u) in enumerate([(9, 34), (19, 35)]):
        out.append({"name": f"eye_{i}", "bones": ["head"], "kind": "shape",
                    "path": ellipse_fu(f, u, 4.3, 7.5, up_local), "fill": "#ffffff", "ink": INK,
                    "ink_width": 1.5, "order": 94})
        out.append({"name": f"pupil_{i}", "bones": ["head"], "kind": "shape",
                    "path": ellipse_fu(f + 1.8, u - 1, 2.0, 3.6, up_local), "fill": INK, "order": 95})
    out += [
        {"name": "nose", "bones": ["head"], "kind": "shape", "path": ellipse_fu(27, 25, 5.5, 4.5, up_local),
         "fill": "#e0795f", "ink": INK, "ink_width": 1.5, "order": 96},
        {"name": "smile", "bones": ["head"], "kind": "line",
         "path": "M{},{} C{},{} {},{} {},{}".format(*map(fmt, (*up_local(8, 16), *up_local(11, 10),
                                                                *up_local(19, 10), *up_local(23, 15)))),
         "ink": INK, "ink_width": 1.8, "order": 97},
        {"name": "cheek", "bones": ["head"], "kind": "shape", "path": ellipse_fu(3, 19, 4, 2.8, up_local),
         "fill": "#ee9f86", "order": 93},
    ]
    return out


# ---------------------------------------------------------------- clips
def keys(values, frames, curve=None):
    out = []
    for f, v in enumerate(values):
        if f > frames:
            break
        k = {"frame": f, "value": round(v, 3) if not isinstance(v, list) else [round(x, 3) for x in v]}
        if curve:
            k["curve"] = curve
        out.append(k)
    return out


def timelines_from(frames, loop, angles, hips_xy, extra=None):
    """Per-frame keys of every animated bone.

    angles(f) -> dict with thigh/knee/foot/upper_arm/elbow for l and r, plus lean and head.
    """
    tl = {}
    n_keys = frames if loop else frames + 1

    def add(bone, kind, values):
        tl.setdefault(bone, {})[kind] = keys(values, n_keys - 1)

    a = [angles(f) for f in range(n_keys)]
    add("torso", "rotate", [-x["lean"] for x in a])
    add("head", "rotate", [x.get("head", 0.0) for x in a])
    for s in ("l", "r"):
        add(f"thigh_{s}", "rotate", [x[f"thigh_{s}"] for x in a])
        add(f"shin_{s}", "rotate", [-x[f"knee_{s}"] for x in a])
        # Foot: world angle (foot - FLAT_FOOT); setup rotation +90 relative to the shin.
        add(f"foot_{s}", "rotate", [
            (x[f"foot_{s}"] - FLAT_FOOT) - (-90 + x[f"thigh_{s}"] - x[f"knee_{s}"]) - 90 for x in a
        ])
        # Arms hang from the torso, which leans: keep the arm angle relative to world down.
        add(f"upper_arm_{s}", "rotate", [x[f"arm_{s}"] + x["lean"] for x in a])
        add(f"forearm_{s}", "rotate", [x[f"elbow_{s}"] for x in a])
        add(f"hand_{s}", "rotate", [x.get(f"wrist_{s}", 0.0) for x in a])
    # Hips: translate relative to the setup position (0, HIP_Y); the loop's key at `frames`
    # carries the travel into the next cycle.
    tl["hips"] = {"translate": [
        {"frame": f, "value": [round(hips_xy[f][0], 3), round(hips_xy[f][1] - HIP_Y, 3)]}
        for f in range(frames + 1)
    ]}
    if extra:
        for bone, kinds in extra.items():
            tl.setdefault(bone, {}).update(kinds)
    return tl


def walk_clip():
    frames = 28
    cols = list(zip(*WALK_TABLE))
    phases = cols[0]

    def track(i):
        return lambda p: periodic_sample(phases, cols[i], p)

    names = ["thigh_l", "knee_l", "foot_l", "thigh_r", "knee_r", "foot_r", "arm_l", "elbow_l", "arm_r", "elbow_r"]
    tracks = {n: track(i + 1) for i, n in enumerate(names)}

    def angles(f):
        p = f / frames
        a = {n: t(p) for n, t in tracks.items()}
        for s in ("l", "r"):
            # Cartoon push: a deeper knee in the down pose, a longer arm swing, livelier elbows.
            a[f"knee_{s}"] = a[f"knee_{s}"] * 1.35
            a[f"thigh_{s}"] *= 1.15
            a[f"arm_{s}"] *= 1.7
            a[f"elbow_{s}"] = a[f"elbow_{s}"] * 1.3 + 8.0
            a[f"foot_{s}"] = FLAT_FOOT + (a[f"foot_{s}"] - FLAT_FOOT) * 1.15
            a[f"wrist_{s}"] = 0.3 * a[f"arm_{s}"]
        a["lean"] = 7.0 + 1.5 * math.sin(4 * math.pi * p)
        a["head"] = 3.0 * math.sin(4 * math.pi * p + 1.0)
        return a

    hips = place_hips(frames, lambda f: tuple((angles(f)[f"thigh_{s}"], angles(f)[f"knee_{s}"],
                                               angles(f)[f"foot_{s}"]) for s in ("l", "r")))
    return {"frames": frames, "loop": True,
            "timelines": timelines_from(frames, True, angles, ease_periodic(hips, 2))}


def ease_periodic(hips, passes):
    """Softens a looping hip path: [1 2 1]/4 over the per-frame steps and the heights.

    Double support makes the planted foot hop between the two feet, which jerks the travel;
    a little smoothing trades that for a slide too small to see.
    """
    n = len(hips) - 1
    dx = [hips[f + 1][0] - hips[f][0] for f in range(n)]
    ys = [hips[f][1] for f in range(n)]
    for _ in range(passes):
        dx = [(dx[f - 1] + 2 * dx[f] + dx[(f + 1) % n]) / 4 for f in range(n)]
        ys = [(ys[f - 1] + 2 * ys[f] + ys[(f + 1) % n]) / 4 for f in range(n)]
    out, x = [], 0.0
    for f in range(n + 1):
        out.append((x, ys[f % n]))
        if f < n:
            x += dx[f]
    return out


RUN_LEG = {  # phase: (thigh, knee, foot) for the left leg; the right is half a cycle later
    "thigh": [(0.0, 32), (0.12, 12), (0.27, -28), (0.4, -34), (0.55, -8), (0.7, 38), (0.85, 55)],
    "knee": [(0.0, 22), (0.12, 45), (0.27, 18), (0.4, 75), (0.55, 115), (0.7, 100), (0.85, 45)],
    "foot": [(0.0, 96), (0.12, 78), (0.27, 25), (0.4, 30), (0.55, 55), (0.7, 70), (0.85, 95)],
}
RUN_ARM = {
    "arm": [(0.0, -45), (0.25, -10), (0.5, 45), (0.75, 10)],
    "elbow": [(0.0, 80), (0.25, 95), (0.5, 105), (0.75, 90)],
}


def run_clip():
    frames = 16

    def angles(f):
        p = f / frames
        a = {}
        for s, off in (("l", 0.0), ("r", 0.5)):
            a[f"thigh_{s}"] = pose_track(RUN_LEG["thigh"], p + off)
            a[f"knee_{s}"] = pose_track(RUN_LEG["knee"], p + off)
            a[f"foot_{s}"] = pose_track(RUN_LEG["foot"], p + off)
            a[f"arm_{s}"] = pose_track(RUN_ARM["arm"], p + off)
            a[f"elbow_{s}"] = pose_track(RUN_ARM["elbow"], p + off)
            a[f"wrist_{s}"] = 10.0
        a["lean"] = 17.0 + 2.0 * math.sin(4 * math.pi * p)
        a["head"] = -8.0 + 2.5 * math.sin(4 * math.pi * p + 0.5)
        return a

    def legs(f):
        a = angles(f)
        return tuple((a[f"thigh_{s}"], a[f"knee_{s}"], a[f"foot_{s}"]) for s in ("l", "r"))

    # Contact gives the stance height; the float phase (no foot near the ground) rises on an arc.
    speed = 230.0 / FPS  # rig units per frame
    hips = place_hips(frames, legs, keyed_x=lambda f: speed * f)
    hips = [(x, y + 7.0 * max(0.0, math.sin(4 * math.pi * (f / frames) - 1.2)) ** 2) for f, (x, y) in enumerate(hips)]
    return {"frames": frames, "loop": True, "timelines": timelines_from(frames, True, angles, hips)}


THROW = {  # frame: pose; interpolated with Catmull-Rom in time (not periodic)
    0: dict(lean=-4, arm_l=15, elbow_l=25, arm_r=-10, elbow_r=25, thigh_l=-8, knee_l=8, foot_l=80,
            thigh_r=8, knee_r=8, foot_r=80, head=0, wrist_l=0, wrist_r=0),
    10: dict(lean=-16, arm_l=-115, elbow_l=100, arm_r=70, elbow_r=15, thigh_l=-14, knee_l=22, foot_l=74,
             thigh_r=26, knee_r=14, foot_r=95, head=10, wrist_l=30, wrist_r=0),
    14: dict(lean=-10, arm_l=-165, elbow_l=115, arm_r=55, elbow_r=30, thigh_l=-22, knee_l=18, foot_l=60,
             thigh_r=28, knee_r=18, foot_r=82, head=6, wrist_l=25, wrist_r=0),
    17: dict(lean=8, arm_l=-235, elbow_l=45, arm_r=10, elbow_r=60, thigh_l=-30, knee_l=12, foot_l=45,
             thigh_r=24, knee_r=22, foot_r=77, head=-4, wrist_l=-10, wrist_r=0),
    20: dict(lean=22, arm_l=-300, elbow_l=8, arm_r=-25, elbow_r=70, thigh_l=-28, knee_l=30, foot_l=35,
             thigh_r=18, knee_r=28, foot_r=77, head=-10, wrist_l=-20, wrist_r=0),
    25: dict(lean=26, arm_l=-330, elbow_l=20, arm_r=-40, elbow_r=55, thigh_l=-10, knee_l=55, foot_l=40,
             thigh_r=10, knee_r=28, foot_r=77, head=-8, wrist_l=-10, wrist_r=0),
    32: dict(lean=12, arm_l=-345, elbow_l=30, arm_r=-20, elbow_r=35, thigh_l=20, knee_l=20, foot_l=90,
             thigh_r=-12, knee_r=14, foot_r=70, head=-2, wrist_l=0, wrist_r=0),
    40: dict(lean=6, arm_l=-350, elbow_l=25, arm_r=-12, elbow_r=25, thigh_l=14, knee_l=10, foot_l=80,
             thigh_r=-12, knee_r=8, foot_r=76, head=0, wrist_l=0, wrist_r=0),
}


def throw_clip():
    frames = 40
    times = sorted(THROW)

    def value(name, f):
        f = min(max(f, times[0]), times[-1])
        i = max(k for k in range(len(times)) if times[k] <= f)
        if i == len(times) - 1:
            return THROW[times[i]][name]
        t0, t1 = times[i], times[i + 1]
        tm1, t2 = times[max(i - 1, 0)], times[min(i + 2, len(times) - 1)]
        v = [THROW[t][name] for t in (tm1, t0, t1, t2)]
        t = (f - t0) / (t1 - t0)
        # Catmull-Rom with its tangents scaled by the uneven spacing of the keys.
        m1 = (v[2] - v[0]) / max(t1 - tm1, 1) * (t1 - t0)
        m2 = (v[3] - v[1]) / max(t2 - t0, 1) * (t1 - t0)
        h00, h10, h01, h11 = 2 * t**3 - 3 * t**2 + 1, t**3 - 2 * t**2 + t, -2 * t**3 + 3 * t**2, t**3 - t**2
        return h00 * v[1] + h10 * m1 + h01 * v[2] + h11 * m2

    def angles(f):
        return {k: value(k, f) for k in THROW[0]}

    def legs(f):
        a = angles(f)
        return tuple((a[f"thigh_{s}"], a[f"knee_{s}"], a[f"foot_{s}"]) for s in ("l", "r"))

    # A step into the throw: the hips move forward mostly between the wind-up and the release.
    def x_of(f):
        t = min(max((f - 6) / 22.0, 0.0), 1.0)
        return 34.0 * (t * t * (3 - 2 * t))

    hips = place_hips(frames, legs, keyed_x=x_of)
    return {"frames": frames, "loop": False, "timelines": timelines_from(frames, False, angles, hips)}


def wave_clip():
    """The hose variant's `wave`: standing, the near arm raised, its elbow keyed to fold one
    way, then the other (a step between two frames, twice a cycle): where the skeleton's
    elbow snaps to the other side, an automatic flop turns the hose through straight."""
    frames = 24

    def elbow(folded_back):
        return -70.0 if folded_back else 70.0

    def angles(f):
        folded_back = 6 <= f < 18
        return {
            "lean": 0.0, "thigh_l": 0.0, "knee_l": 0.0, "foot_l": FLAT_FOOT,
            "thigh_r": 0.0, "knee_r": 0.0, "foot_r": FLAT_FOOT,
            # The upper arm turns by half the elbow's change, so the hand stays where it was
            # (the bones are nearly as long as each other) while the elbow goes to the other side.
            "arm_l": 75.0 + 8.0 * math.sin(2 * math.pi * f / frames) - 0.5 * elbow(folded_back),
            "elbow_l": elbow(folded_back),
            "wrist_l": 0.0, "arm_r": -5.0, "elbow_r": 20.0,
        }

    hips = [(0.0, HIP_Y)] * (frames + 1)
    return {"frames": frames, "loop": True, "timelines": timelines_from(frames, True, angles, hips)}


def rig(hose=False):
    return {
        "format": "toonbend/1",
        "name": "walker_hose" if hose else "walker",
        "fps": FPS,
        "y": "up",
        "bend": {"b_max_deg": 90, "v_max": 220, "alpha_deg": 30, "smoothing": "steady", "motion_space": "world"},
        "bones": bones(hose),
        "strokes": strokes(),
        "clips": {"walk": walk_clip(), "run": run_clip(), "throw": throw_clip(), **({"wave": wave_clip()} if hose else {})},
    }


if __name__ == "__main__":
    json.dump(rig(hose="--hose" in sys.argv[1:]), sys.stdout, indent=1)
    sys.stdout.write("\n")
