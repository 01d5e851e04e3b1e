#!/usr/bin/python3
"""A family of generated worlds and their minav scenarios.

  /usr/bin/python3 tools/worldgen/family.py family-ci --out runs/families/family-ci
  /usr/bin/python3 tools/worldgen/family.py family-50 --out runs/families/family-50
  /usr/bin/python3 tools/worldgen/family.py --seed 1003 --out /tmp/one     # one world
  /usr/bin/python3 tools/worldgen/family.py family-50 --list               # what each seed gives

family-ci is 8 worlds at 320 x 240, family-50 50 worlds at 640 x 480; world i of either has
the seed 1000 + i (family-ci is the first 8 worlds of family-50, at a smaller camera). Each
world comes from its seed alone, and the same command writes the same bytes. DIR gets
<name>/ (the mesh and its textures, a README), scenarios/<name>.yaml and sweep.yaml.

What a seed s gives (the categorical choices cycle with coprime periods, so that any 8
consecutive seeds hold every shape once and 50 hold nearly every pair of choices):
  shape      = SHAPES[s % 8]
  format     = FORMATS[s % 7]      (glb 3 in 7; OBJ Y up m, Z up m, Z up mm, Y up mm)
  lighting   = LIGHTING[s % 3]     (scenario lights, the file's own lights, minav's default)
  richness   = RICHNESS[s % 5]     (0 sparse ... 1 rich)
  blank end wall (the path ends 0.5-1.2 m before it) when s % 11 is 1, 4, 7 or 10
  walkers, dark palette: bits 0 and 1 of s % 8, flipped by those of s // 8
and the rest (widths, radii, turn angles, lengths, start offset...) from a generator seeded
with s. See tools/worldgen/README.md."""

import argparse
import json
import math
import multiprocessing
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import family_layout as fl  # noqa: E402
from family_decor import LICENCES, Decor, Emitter  # noqa: E402
from glb import GlbBuilder  # noqa: E402
from objwriter import ObjBuilder  # noqa: E402

SHAPES = ["straight", "lshape_left", "lshape_right", "sbend", "uturn", "roomloop",
          "roomcorridor", "junction"]
FORMATS = ["glb", "obj-z-mm", "glb", "obj-y", "obj-z", "glb", "obj-y-mm"]
FORMAT_INFO = {"glb": ("glb", "y", 1.0), "obj-y": ("obj", "y", 1.0), "obj-z": ("obj", "z", 1.0),
               "obj-z-mm": ("obj", "z", 0.001), "obj-y-mm": ("obj", "y", 0.001)}
LIGHTING = ["scenario", "file", "default"]
RICHNESS = [1.0, 0.25, 0.75, 0.0, 0.5]
FAMILIES = {"family-ci": dict(count=8, camera=(320, 240)),
            "family-50": dict(count=50, camera=(640, 480))}
SEED_BASE = 1000
CORRIDOR_SHAPES = {"straight", "lshape_left", "lshape_right", "sbend", "uturn"}
MAX_LIGHTS = 32           # engine/render/shaders.hpp kMaxLights: the renderer drops the rest
MAX_WALL_SATURATION = 0.25   # estimated share of the walls drawn at full white
REPEAT_SPEED = 0.08
REPEAT_TURN_SPEED = 0.05
REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def world_seed(family, i):
    """The seed of world i of a family (family-ci holds the first 8 of family-50)."""
    if family not in FAMILIES or not 0 <= i < FAMILIES[family]["count"]:
        raise ValueError(f"no world {i} in {family}")
    return SEED_BASE + i


# --- Parameters -----------------------------------------------------------------------

def categories(seed):
    b, k = seed % 8, seed // 8
    return dict(shape=SHAPES[seed % 8], format=FORMATS[seed % 7], lighting=LIGHTING[seed % 3],
                richness=RICHNESS[seed % 5],
                walkers=bool((b & 1) ^ (k & 1)),
                palette="dark" if ((b >> 1) & 1) ^ ((k >> 1) & 1) else "bright",
                blank_end=seed % 11 in (1, 4, 7, 10))


def sample_params(seed):
    """Every parameter of world `seed` (no geometry yet)."""
    P = categories(seed)
    P["seed"] = seed
    rng = np.random.default_rng([seed, 1])
    u = lambda a, b, nd=2: round(float(rng.uniform(a, b)), nd)  # noqa: E731
    # Drawn in the same order for every shape, so each stays put when another changes.
    W = u(1.5, 3.0)
    P.update(width_m=W, height_m=u(2.4, 3.0), arc_step_m=u(0.1, 0.25, 3),
             start_gap_m=u(0.9, 2.0),
             end_gap_m=u(0.5, 1.2) if P["blank_end"] else u(1.5, 3.0),
             delta_m=round(float(rng.uniform(-1, 1)) * max(0.0, W / 2 - 0.8) * 0.6, 2),
             offset_lateral_m=u(-0.05, 0.05, 3), offset_yaw_deg=u(-3.0, 3.0, 1),
             n_walkers=(1 + int(rng.random() < 0.4)) if P["walkers"] else 0,
             radii_target=[u(0.5, 2.0) for _ in range(4)])
    srng = np.random.default_rng([seed, 2])
    su = lambda a, b, nd=2: round(float(srng.uniform(a, b)), nd)  # noqa: E731
    shape = P["shape"]
    R = P["radii_target"]
    if shape == "straight":
        P.update(length_m=su(10.0, 20.0))
    elif shape.startswith("lshape"):
        theta = int(srng.choice([45, 60, 90, 90, 90, 120, 135]))
        leg1, leg2 = su(5.0, 9.0), su(4.0, 8.0)
        r = min(R[0], (min(leg1, leg2) - 1.0) / math.tan(math.radians(theta) / 2))
        P.update(turn_deg=theta * (1 if shape == "lshape_left" else -1), legs_m=[leg1, leg2],
                 radii=[round(max(0.5, r), 2)])
    elif shape == "sbend":
        th = [int(srng.choice([45, 60, 90])), int(srng.choice([45, 60, 90]))]
        first = 1 if srng.random() < 0.5 else -1
        leg1, mid, leg3 = su(4.0, 8.0), su(3.5, 6.0), su(4.0, 8.0)
        t = [math.tan(math.radians(a) / 2) for a in th]
        r1 = min(R[0], (leg1 - 0.8) / t[0], (mid - 0.4) / 2 / t[0])
        r2 = min(R[1], (leg3 - 0.8) / t[1], (mid - 0.4) / 2 / t[1])
        P.update(turns_deg=[first * th[0], -first * th[1]], legs_m=[leg1, mid, leg3],
                 radii=[round(max(0.5, r1), 2), round(max(0.5, r2), 2)],
                 variant="lr" if first > 0 else "rl")
    elif shape == "uturn":
        arc = srng.random() < 0.5
        sgn = 1 if srng.random() < 0.5 else -1
        leg1, leg3 = su(5.0, 9.0), su(4.0, 9.0)
        if arc:
            r = su(max(0.55, W / 2 + 0.15), 2.0)
            P.update(variant="arc", radii=[r, r], gap_m=2 * r, end_width_m=max(W, 2 * r))
        else:
            r1, r2 = min(R[0], leg1 - 0.8), min(R[1], leg3 - 0.8)
            gap = round(max(W + su(0.3, 1.5), r1 + r2 + su(0.3, 1.5)), 2)
            P.update(variant="2corner", radii=[round(max(0.5, r1), 2), round(max(0.5, r2), 2)],
                     gap_m=gap, end_width_m=W)
        P.update(turn_sign=sgn, legs_m=[leg1, leg3], delta_m=0.0)
    elif shape == "roomloop":
        Lx, Ly = su(6.5, 10.0), su(5.5, 8.0)
        m = [su(0.9, 1.7) for _ in range(4)]
        m[1] = min(m[1], round((Ly - 2.6) / 2, 2))
        m[3] = min(m[3], round((Ly - 2.6) / 2, 2))
        loop = (m[0], m[1], round(Lx - m[2], 2), round(Ly - m[3], 2))
        lw, lh = loop[2] - loop[0], loop[3] - loop[1]
        variant = str(srng.choice(["closed", "open", "3corner"], p=[0.4, 0.3, 0.3]))
        rmax = min(2.0, min(lw, lh) / 2 - 0.3)
        radii = [round(float(np.clip(r, 0.5, rmax)), 2) for r in R]
        gap = su(0.8, 1.5)
        if variant == "closed":
            start_x = loop[0] + radii[3] + su(0.3, 1.0)
        elif variant == "open":
            start_x = loop[0] + radii[3] + 0.3 + gap + su(0.0, 0.5)
        else:
            start_x = loop[0] + su(0.6, 1.5)
            gap = su(0.2, 0.8)
        start_x = round(min(start_x, loop[2] - radii[0] - 0.5), 2)
        if variant == "open":
            gap = round(min(gap, start_x - loop[0] - radii[3] - 0.3), 2)
        P.update(room_m=[Lx, Ly], loop=loop, variant=variant, radii=radii[:3 if variant ==
                                                                          "3corner" else 4],
                 start_x=start_x, gap_m=gap, clockwise=bool(srng.random() < 0.5))
    elif shape == "roomcorridor":
        Lx, Ly = su(5.5, 8.0), su(4.5, 7.0)
        door_w, wall_t = su(1.3, 1.7), su(0.12, 0.25)
        right_side = srng.random() < 0.5
        door_x = su(0.58, 0.8) * Lx if right_side else su(0.2, 0.42) * Lx
        x_s = su(0.9, 1.4) if right_side else Lx - su(0.9, 1.4)
        y_s = su(1.0, max(1.1, min(2.2, Ly - 3.0)))
        r1 = min(R[0], abs(door_x - x_s) - 1.0, (Ly - y_s) - 0.8)
        r2 = min(R[1], W / 2 + 0.3)
        turn2_left = bool(srng.random() < 0.5)
        leg_out, other = su(4.0, 8.0), su(1.5, 5.0)
        P.update(room_m=[Lx, Ly], door_w_m=door_w, wall_t_m=wall_t, door_x=round(door_x, 2),
                 start=[round(x_s, 2), y_s], radii=[round(max(0.5, r1), 2),
                                                    round(max(0.5, r2), 2)],
                 turn2_left=turn2_left, leg_out_m=leg_out, other_side_m=other,
                 variant=("left" if turn2_left else "right"), delta_m=0.0)
    elif shape == "junction":
        kind = "t" if srng.random() < 0.5 else "x"
        Wb = su(1.5, 3.0)
        if kind == "t":
            branch = int(srng.choice([90, 270]))
            exit_ = branch if srng.random() < 0.7 else 0
            arms = [0, 180, branch]
        else:
            exit_ = int(srng.choice([90, 270, 0], p=[0.4, 0.4, 0.2]))
            arms = [0, 90, 180, 270]
        lengths = {}
        for a in (0, 90, 180, 270):
            lengths[a] = su(2.5, 5.0)
        lengths[180] = su(5.0, 8.0)
        lengths[exit_] = round(su(4.0, 7.0) + P["end_gap_m"], 2)
        lim = max(0.0, min(W, Wb) / 2 - 0.8) * 0.6
        P.update(kind=kind, branch_width_m=Wb, arms={a: lengths[a] for a in arms},
                 delta_m=round(float(np.clip(P["delta_m"], -lim, lim)), 2),
                 exit=exit_, radii=[R[0]] if exit_ != 0 else [],
                 variant={90: "left", 270: "right", 0: "straight"}[exit_])
    return P


def shape_tag(P):
    s = P["shape"]
    if s == "straight":
        return "straight"
    if s.startswith("lshape"):
        return f"{s}_{abs(P['turn_deg'])}"
    if s == "sbend":
        return f"sbend_{P['variant']}"
    if s == "uturn":
        return f"uturn_{'left' if P['turn_sign'] > 0 else 'right'}_{P['variant']}"
    if s == "roomloop":
        return f"roomloop_{'cw' if P['clockwise'] else 'ccw'}_{P['variant']}"
    if s == "roomcorridor":
        return f"roomcorridor_{P['variant']}"
    return f"{P['kind']}junction_{P['variant']}"


# --- Plans ----------------------------------------------------------------------------

def make_plan(P):
    s, W, ds = P["shape"], P["width_m"], P["arc_step_m"]
    sg, eg, delta, blank = P["start_gap_m"], P["end_gap_m"], P["delta_m"], P["blank_end"]
    if s == "straight":
        C = [(0.0, 0.0), (sg + P["length_m"] + eg, 0.0)]
        return fl.corridor_plan(s, C, [W / 2], delta, sg, eg, [], ds, blank)
    if s.startswith("lshape"):
        l1, l2 = P["legs_m"]
        C1 = np.array([sg + l1, 0.0])
        C = [(0.0, 0.0), C1, C1 + fl.heading(P["turn_deg"]) * (l2 + eg)]
        return fl.fit_radii(lambda r: fl.corridor_plan(s, C, [W / 2] * 2, delta, sg, eg, r, ds,
                                                       blank), P["radii"])
    if s == "sbend":
        l1, mid, l3 = P["legs_m"]
        t1, t2 = P["turns_deg"]
        C1 = np.array([sg + l1, 0.0])
        C2 = C1 + fl.heading(t1) * mid
        C3 = C2 + fl.heading(t1 + t2) * (l3 + eg)
        C = [(0.0, 0.0), C1, C2, C3]
        return fl.fit_radii(lambda r: fl.corridor_plan(s, C, [W / 2] * 3, delta, sg, eg, r, ds,
                                                       blank), P["radii"])
    if s == "uturn":
        l1, l3 = P["legs_m"]
        g = P["gap_m"] * P["turn_sign"]
        C1 = np.array([sg + l1, 0.0])
        C = [(0.0, 0.0), C1, C1 + (0.0, g), C1 + (-(l3 + eg), g)]
        hw = [W / 2, P["end_width_m"] / 2, W / 2]
        build = lambda r: fl.corridor_plan(s, C, hw, 0.0, sg, eg, r, ds, blank)  # noqa: E731
        if P["variant"] == "arc":
            return fl.fit_radii(build, P["radii"], min_radius=P["radii"][0])
        return fl.fit_radii(build, P["radii"])
    if s == "roomloop":
        return fl.fit_radii(lambda r: fl.room_loop_plan(
            s, P["room_m"], P["loop"], P["start_x"], len(P["radii"]), P["variant"] == "closed",
            P["gap_m"], r, ds, P["clockwise"]), P["radii"])
    if s == "roomcorridor":
        Lx, Ly = P["room_m"]
        dx, dw = P["door_x"], P["door_w_m"]
        exit_right = not P["turn2_left"]
        # Coming up +y through the doorway, a left turn leads along -x.
        if exit_right:
            x0, x1 = dx - dw / 2 - P["other_side_m"], dx + P["leg_out_m"] + eg
        else:
            x0, x1 = dx - P["leg_out_m"] - eg, dx + dw / 2 + P["other_side_m"]
        return fl.fit_radii(lambda r: fl.room_corridor_plan(
            s, (Lx, Ly), dx, dw, P["wall_t_m"], W, x0, x1, np.array(P["start"]),
            P["turn2_left"], P["leg_out_m"], eg, r, ds, blank), P["radii"])
    if s == "junction":
        def build(r):
            return fl.junction_plan(s, P["arms"], W, P["branch_width_m"], 180, P["exit"], sg, eg,
                                    r[0] if r else 0.0, ds, blank, delta)
        return fl.fit_radii(build, P["radii"])
    raise ValueError(s)


def default_light_count(plan, height):
    """How many lights minav's default lighting puts over this world (world_loader.cpp:
    default_ceiling_lights, a grid of about 3 m over the bounding box)."""
    lo, hi = plan.polygon.min(0), plan.polygon.max(0)
    nx = max(1, math.floor((hi[0] - lo[0]) / 3.0 + 0.5))
    ny = max(1, math.floor((hi[1] - lo[1]) / 3.0 + 0.5))
    return nx * ny


class World:
    """A planned world: parameters, plan, decor, walkers, lights (no pixels yet)."""

    def __init__(self, seed, fmt=None, embed_lights=False):
        self.seed = seed
        P = sample_params(seed)
        if fmt is not None:
            P["format"] = fmt
        self.P = P
        plan = make_plan(P)
        self.plan = plan
        notes = []
        # Walkers need somewhere off the path to come from and go to: in a corridor, open
        # doorways into small rooms facing each other.
        wrng = np.random.default_rng([seed, 4])
        if P["n_walkers"] and P["shape"] in CORRIDOR_SHAPES:
            planner = fl.WalkerPlanner(plan, wrng)
            # Away from the corners: the doorway needs straight wall on both sides.
            spans = planner.crossing_arcs()
            width, depth = float(wrng.uniform(1.2, 1.5)), float(wrng.uniform(1.1, 1.5))
            for _ in range(12 if spans else 0):
                lo, hi = spans[int(wrng.integers(len(spans)))]
                s_c = float(wrng.uniform(lo, hi))
                n = fl.niche_pair(plan, wrng, s_c, width, depth)
                if n:
                    plan.niche_arcs.append(s_c)
                    notes.append(("open doorways facing each other" if n == 2 else
                                  "an open doorway") + f" at {s_c:.1f} m along the path, into "
                                 "small rooms, for a walker")
                    break
        decor = Decor(plan, P, np.random.default_rng([seed, 3]))
        decor.plan_openings()
        decor.plan_walls()
        decor.plan_rooms()
        self.decor = decor
        self.min_path_clearance = plan.check_path()
        self.min_chassis_clearance, self.teach_time = fl.simulate_teach(plan)
        # Walkers.
        planner = fl.WalkerPlanner(plan, wrng)
        want = P["n_walkers"]
        for attempt in range(40):
            if len(planner.walkers) >= want:
                break
            kind = attempt % 3
            if attempt == 0 and plan.niche_arcs:
                planner.add(planner.crossing(plan.niche_arcs[0]))
            elif kind == 0:
                spans = planner.crossing_arcs()
                if spans:
                    lo, hi = spans[int(wrng.integers(len(spans)))]
                    s_c = float(wrng.uniform(lo, hi))
                    if all(abs(s_c - w["arc_m"]) > 3.0 for w in planner.walkers):
                        planner.add(planner.crossing(s_c, float(wrng.choice([0, 20, -20]))))
            elif kind == 1:
                if not any(w["kind"] in ("towards", "overtaking") for w in planner.walkers):
                    planner.add(planner.alongside())
            else:
                planner.add(planner.pair_walk(60))
        self.walkers = planner.walkers
        if want and len(self.walkers) < want:
            notes.append(f"{want} walker(s) wanted, {len(self.walkers)} found a safe way")
        # Lights.
        mode = P["lighting"]
        self.default_lights = default_light_count(plan, P["height_m"])
        # The bright parts of the walls' paint.
        albedo = 1.1 * max(np.mean(c) for c in decor.style.p["walls"]) / 255.0
        self.default_saturation = fl.wall_saturation(
            plan, fl.default_lights(plan, P["height_m"]), albedo)
        if mode == "default" and self.default_lights > MAX_LIGHTS:
            notes.append(f"minav's default lighting would put {self.default_lights} lights "
                         f"over this world's bounding box and draw only {MAX_LIGHTS}: the "
                         "scenario gives its lights instead")
            mode = "scenario"
        elif mode == "default" and self.default_saturation > MAX_WALL_SATURATION:
            # Its grid ignores the walls: a light 0.2 m from a bright wall burns it out.
            notes.append(f"minav's default lighting would draw about "
                         f"{100 * self.default_saturation:.0f} % of the walls at full white: "
                         "the scenario gives its lights instead")
            mode = "scenario"
        decor.plan_lights({"file": "file", "scenario": "scenario", "default": "none"}[mode])
        for _ in range(10):
            sat = fl.wall_saturation(plan, decor.lights, albedo) if decor.lights else 0.0
            if sat <= 0.5 * MAX_WALL_SATURATION:
                break
            for l in decor.lights:
                l["intensity"] = round(l["intensity"] * 0.85, 3)
        self.wall_saturation = sat if decor.lights else self.default_saturation
        self.light_mode = mode
        kind, up, scale = FORMAT_INFO[P["format"]]
        self.kind, self.up, self.scale = kind, up, scale
        if mode == "file" and kind == "obj":
            notes.append("OBJ has no lights: the lights a glTF file would carry are in the "
                         "scenario")
        self.lights_in_file = mode == "file" and kind == "glb"
        self.lights_in_scenario = (mode == "scenario") or (mode == "file" and kind == "obj")
        if embed_lights and kind == "glb" and self.lights_in_scenario:
            self.lights_in_file, self.lights_in_scenario = True, False
        self.notes = plan.notes + notes

    # description ---------------------------------------------------------------------
    def summary(self):
        P, plan = self.P, self.plan
        turns = [round(c["turn_deg"]) for c in plan.corners]
        # Consecutive corners without a straight between them are one arc (U-turn "arc").
        radii = [round(c["radius"], 2) for c in plan.corners]
        return dict(
            seed=self.seed, tag=shape_tag(P), shape=P["shape"],
            width_m=None if P["shape"] == "roomloop" else P["width_m"],
            room_m=P.get("room_m"), radii_m=radii, turns_deg=turns,
            richness=P["richness"], palette=P["palette"], format=P["format"], up_axis=self.up,
            scale=self.scale, lights=self.lights_label(), walkers=len(self.walkers),
            walker_kinds=[w["kind"] for w in self.walkers],
            path_m=round(plan.path_length(), 2), waypoints=len(plan.path),
            end=("closed loop" if plan.closed else "open loop" if P["shape"] == "roomloop" else
                 "blank wall" if P["blank_end"] else "wall"),
            end_gap_m=P["gap_m"] if P["shape"] == "roomloop" and not plan.closed else
            None if P["shape"] == "roomloop" else P["end_gap_m"],
            wall_saturation=round(self.wall_saturation, 3),
            path_clearance_m=round(self.min_path_clearance, 3),
            chassis_clearance_m=round(self.min_chassis_clearance, 3),
            height_m=P["height_m"], notes=self.notes)

    def lights_label(self):
        n = len(self.decor.lights)
        k = self.decor.light_kind if n else ""
        if self.lights_in_file:
            return f"file ({n} {k})"
        if self.lights_in_scenario:
            return f"scenario ({n} {k})"
        return f"default ({self.default_lights})"

    def describe(self):
        P, s = self.P, self.summary()
        shape = {"straight": "straight corridor", "lshape_left": "L-shaped corridor, left turn",
                 "lshape_right": "L-shaped corridor, right turn", "sbend": "S-bend corridor",
                 "uturn": "U-turn corridor", "roomloop": "loop inside a room",
                 "roomcorridor": "room opening onto a corridor through a doorway",
                 "junction": f"{'T' if P.get('kind') == 't' else '+'} junction, the path " + (
                     "going straight on" if P.get("exit") == 0 else
                     "turning " + P.get("variant", ""))}[P["shape"]]
        parts = [shape]
        if s["width_m"]:
            parts.append(f"corridor {s['width_m']:g} m wide" + (
                f", branches {P['branch_width_m']:g} m" if P["shape"] == "junction" else ""))
        if s["room_m"]:
            parts.append(f"room {s['room_m'][0]:g} x {s['room_m'][1]:g} m")
        if s["turns_deg"]:
            parts.append("turns " + "/".join(f"{t:+d}" for t in s["turns_deg"]) + " deg, radii " +
                         "/".join(f"{r:g}" for r in s["radii_m"]) + " m")
        parts.append(f"path {s['path_m']:g} m")
        if s["end"] == "closed loop":
            parts.append("ends where it starts")
        elif s["end"] == "open loop":
            parts.append(f"ends {s['end_gap_m']:g} m short of closing the loop" if
                         len(s["turns_deg"]) == 4 else "ends on the loop's last side")
        elif s["end_gap_m"] is not None:
            parts.append(f"ends {s['end_gap_m']:g} m before a {s['end']}")
        parts.append(f"richness {s['richness']:g}, {s['palette']} palette")
        parts.append(f"{P['format']} mesh")
        parts.append("lights " + s["lights"])
        if s["walkers"]:
            parts.append(f"{s['walkers']} walker(s): " + ", ".join(s["walker_kinds"]))
        return "; ".join(parts)


# --- Writing --------------------------------------------------------------------------

def _num(x):
    return f"{x:.6g}" if isinstance(x, float) else str(x)


def _pts(pts):
    return "[" + ", ".join(f"[{_num(round(float(p[0]), 3))}, {_num(round(float(p[1]), 3))}]"
                           for p in pts) + "]"


def write_world(world, out, name, camera, index_text, command, plain_world=False):
    """Writes out/<name>/ (mesh, textures, README) and out/scenarios/<name>.yaml."""
    P, plan, decor = world.P, world.plan, world.decor
    folder = os.path.join(out, name)
    os.makedirs(folder, exist_ok=True)
    os.makedirs(os.path.join(out, "scenarios"), exist_ok=True)
    if world.kind == "glb":
        b = GlbBuilder()
        mesh = f"{name}.glb"
    else:
        b = ObjBuilder(world.up, 1.0 / world.scale)
        mesh = f"{name}.obj"
    Emitter(b, decor, world.seed).emit()
    if world.lights_in_file:
        for i, l in enumerate(decor.lights):
            if l["type"] == "spot":
                b.light(f"ceiling_light_{i}", l["position"], l["intensity"], kind="spot",
                        direction=l["direction"], inner_deg=l["inner"], outer_deg=l["outer"])
            else:
                b.light(f"ceiling_light_{i}", l["position"], l["intensity"], kind="point")
    b.write(os.path.join(folder, mesh))
    # Scenario.
    rel = f"../{name}/{mesh}"
    if world.kind == "glb" or (plain_world and world.up == "y" and world.scale == 1.0):
        world_line = f"world: {rel}"
    else:
        world_line = (f"world: {{file: {rel}, up_axis: {world.up}, scale: {_num(world.scale)}}}")
    L = plan.path_length()
    timeout = int(math.ceil(60 + 1.5 * L / 0.065))
    lines = [f"# {index_text} Generated: do not edit; regenerate with",
             f"#   {command}",
             f"name: {name}",
             f"description: \"{world.describe()}\"",
             world_line,
             f"seed: {world.seed}",
             f"camera: {{width: {camera[0]}, height: {camera[1]}, hfov_deg: 60, height_m: 0.45, "
             "forward_m: 0.15, pitch_deg: 0}",
             "teach:",
             f"  waypoints: {_pts(plan.path)}",
             "  speed_mps: 0.3",
             "  camera_rate_hz: 15",
             "  lighting: 1.0",
             "repeat:",
             f"  start_offset: {{lateral_m: {_num(P['offset_lateral_m'])}, yaw_deg: "
             f"{_num(P['offset_yaw_deg'])}}}",
             f"  speed_mps: {REPEAT_SPEED}",
             f"  turn_speed_mps: {REPEAT_TURN_SPEED}",
             "  camera_rate_hz: 5",
             "  lighting: 1.0",
             f"  timeout_s: {timeout}"]
    if world.walkers:
        lines.append("  walkers:")
        for w in world.walkers:
            lines.append(f"    - {{waypoints: {_pts(w['waypoints'])}, speed_mps: "
                         f"{_num(w['speed_mps'])}, loop: {'true' if w['loop'] else 'false'}, "
                         f"start_time_s: {_num(w['start_time_s'])}}}   # {w['kind']}")
    if world.lights_in_scenario:
        lines.append("lights:")
        for l in decor.lights:
            x, y, z = (_num(round(v, 3)) for v in l["position"])
            if l["type"] == "spot":
                lines.append(f"  - {{type: spot, position: [{x}, {y}, {z}], direction: [0, 0, -1], "
                             f"intensity: {_num(l['intensity'])}, spot_angle_deg: "
                             f"{_num(l['outer'])}}}")
            else:
                lines.append(f"  - {{type: point, position: [{x}, {y}, {z}], intensity: "
                             f"{_num(l['intensity'])}}}")
    lines.append("pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, "
                 "end_tolerance_m: 0.3}")
    with open(os.path.join(out, "scenarios", f"{name}.yaml"), "w") as f:
        f.write("\n".join(lines) + "\n")
    # README.
    s = world.summary()
    photos = decor.style.photos()
    readme = [f"# World `{name}`", "", f"Generated by `tools/worldgen/family.py` from seed "
              f"{world.seed} alone; do not edit, regenerate with", "", f"    {command}", "",
              world.describe() + ".", "",
              f"Frame: x forward, y left, z up, metres. Mesh: `{mesh}` ({P['format']}: "
              + ("binary glTF, Y up by specification" if world.kind == "glb" else
                 f"Wavefront OBJ, {world.up.upper()} up, "
                 f"{'millimetres' if world.scale == 0.001 else 'metres'}; "
                 f"read with `{world_line}`")
              + "). Floors are the nodes `floor_*` at z = 0.", "",
              "| parameter | value |", "|---|---|"]
    for k, v in s.items():
        readme.append(f"| {k} | {v} |")
    readme += ["", "Taught path (waypoints, m): " + _pts(plan.path), "",
               "Photographs (scikit-image sample data as Debian's python3-skimage ships it):", ""]
    readme += [f"- `{p}`: {LICENCES[p]}" for p in photos if p in LICENCES]
    readme += ["", "All other textures are procedural (seeded multi-scale noise, "
               "tools/worldgen/textures.py).", ""]
    with open(os.path.join(folder, "README.md"), "w") as f:
        f.write("\n".join(readme))
    return s


def _build_one(job):
    seed, out, name, camera, index_text, command, fmt, plain, embed = job
    t = time.time()
    w = World(seed, fmt, embed)
    s = write_world(w, out, name, camera, index_text, command, plain)
    s["name"] = name
    s["seconds"] = round(time.time() - t, 2)
    return s


def parse_seeds(text):
    if "-" in text:
        a, b = text.split("-", 1)
        return list(range(int(a), int(b) + 1))
    return [int(text)]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("family", nargs="?", choices=sorted(FAMILIES))
    ap.add_argument("--out", help="output folder")
    ap.add_argument("--seeds", help="a range A-B of seeds instead of a family")
    ap.add_argument("--seed", type=int, help="one seed instead of a family")
    ap.add_argument("--list", action="store_true", help="print what each seed gives, write nothing")
    ap.add_argument("--camera", default=None, help="WxH for --seed/--seeds (default 320x240)")
    ap.add_argument("--format", choices=sorted(FORMAT_INFO), default=None,
                    help="debugging: write every world in this format instead of its own (the "
                         "same geometry and textures)")
    ap.add_argument("--plain-world", action="store_true",
                    help="debugging: give Y-up metre OBJ worlds as a plain path in the scenario "
                         "(the form minav reads before it reads the world mapping)")
    ap.add_argument("--embed-lights", action="store_true",
                    help="debugging, with --format glb: put the lights a scenario would give "
                         "into the glb file instead (so that `minav render` shows them)")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    ap.add_argument("--json", action="store_true", help="with --list: JSON lines")
    args = ap.parse_args()

    if args.seed is not None or args.seeds:
        seeds = [args.seed] if args.seed is not None else parse_seeds(args.seeds)
        names = [f"s{s}" for s in seeds]
        label = f"seeds-{seeds[0]}-{seeds[-1]}" if len(seeds) > 1 else f"seed-{seeds[0]}"
        camera = tuple(int(v) for v in (args.camera or "320x240").split("x"))
        sel = f"--seed {seeds[0]}" if args.seed is not None else f"--seeds {args.seeds}"
        command_base = f"/usr/bin/python3 tools/worldgen/family.py {sel}"
        index = [f"World seed {s}." for s in seeds]
    elif args.family:
        fam = FAMILIES[args.family]
        seeds = [world_seed(args.family, i) for i in range(fam["count"])]
        names = [f"f{i:02d}" for i in range(len(seeds))]
        label = args.family
        camera = fam["camera"]
        command_base = f"/usr/bin/python3 tools/worldgen/family.py {args.family}"
        index = [f"World {i} of {args.family} (seed {s})." for i, s in enumerate(seeds)]
    else:
        ap.error("give a family (family-ci, family-50), --seed N or --seeds A-B")

    if args.list:
        hdr = ("seed", "name", "shape", "width", "radius", "turns", "rich", "palette", "format",
               "up", "scale", "lights", "walkers", "path_m", "end")
        if not args.json:
            print(" | ".join(hdr))
        for seed, prefix in zip(seeds, names):
            w = World(seed, args.format)
            s = w.summary()
            if args.json:
                print(json.dumps({"name": f"{prefix}_{s['tag']}", **s}, default=str))
                continue
            width = f"{s['width_m']:g}" if s["width_m"] else "room %gx%g" % tuple(s["room_m"])
            print(" | ".join(str(x) for x in (
                seed, f"{prefix}_{s['tag']}", s["shape"], width,
                "/".join(f"{r:g}" for r in s["radii_m"]) or "-",
                "/".join(f"{t:+d}" for t in s["turns_deg"]) or "-", s["richness"], s["palette"],
                FORMAT_INFO[s["format"]][0], s["up_axis"], s["scale"], s["lights"],
                (f"{s['walkers']} ({', '.join(s['walker_kinds'])})" if s["walkers"] else "0"),
                s["path_m"], s["end"] + (f" {s['end_gap_m']:g} m" if s["end_gap_m"] else ""))))
        return

    if not args.out:
        ap.error("--out DIR is required (or --list)")
    out = args.out
    os.makedirs(out, exist_ok=True)
    command = command_base + f" --out {args.out}" + (f" --format {args.format}" if args.format
                                                     else "") + (
        " --plain-world" if args.plain_world else "") + (
        " --embed-lights" if args.embed_lights else "")
    t0 = time.time()
    # Names need the plan (the shape tag); planning is fast and repeated by the workers.
    jobs = []
    for seed, prefix, idx in zip(seeds, names, index):
        tag = shape_tag(sample_params(seed))
        jobs.append((seed, out, f"{prefix}_{tag}", camera, idx, command, args.format,
                     args.plain_world, args.embed_lights))
    if args.jobs > 1 and len(jobs) > 1:
        with multiprocessing.get_context("fork").Pool(args.jobs) as pool:
            results = pool.map(_build_one, jobs, chunksize=1)
    else:
        results = [_build_one(j) for j in jobs]
    sweep = [f"# The generated world family {label} ({len(seeds)} worlds, camera "
             f"{camera[0]} x {camera[1]}), written by", f"#   {command}",
             f"name: {label}",
             f"description: \"{len(seeds)} generated worlds (tools/worldgen/family.py): "
             "shapes, widths, radii, textures, lights, walkers and file formats varied by seed\"",
             "scenarios: [scenarios/*.yaml]",
             "pass: {min_success_rate: 0.95}", ""]
    with open(os.path.join(out, "sweep.yaml"), "w") as f:
        f.write("\n".join(sweep))
    with open(os.path.join(out, "family.json"), "w") as f:
        json.dump({"family": label, "camera": list(camera), "command": command,
                   "worlds": [{k: v for k, v in r.items() if k != "seconds"} for r in results]},
                  f, indent=1, default=str)
        f.write("\n")
    stale = sorted(set(os.listdir(os.path.join(out, "scenarios"))) -
                   {f"{r['name']}.yaml" for r in results})
    for r in results:
        print(f"{r['name']}: {r['shape']}, {r['format']}, lights {r['lights']}, "
              f"{r['walkers']} walker(s), path {r['path_m']} m ({r['seconds']} s)")
    if stale:
        print(f"warning: {out}/scenarios holds other scenarios too (the sweep's glob takes "
              f"them): {', '.join(stale)}", file=sys.stderr)
    print(f"{len(results)} worlds in {time.time() - t0:.1f} s -> {out}")


if __name__ == "__main__":
    main()
