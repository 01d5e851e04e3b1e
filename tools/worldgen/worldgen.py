#!/usr/bin/python3
"""Builds the shipped minav worlds reproducibly (seeded) into worlds/<name>/<name>.glb with a
README.md per world. Run: /usr/bin/python3 tools/worldgen/worldgen.py [--out worlds] [--only room]

Frame: x forward, y left, z up, metres (written y-up into glTF). Floors are nodes named
floor_*, so the loader keeps them out of the collision triangles (the floor is a plane in the
physics)."""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import textures as tx  # noqa: E402
from geometry import box, quad, wall  # noqa: E402
from glb import GlbBuilder  # noqa: E402

Z = np.array([0.0, 0.0, 1.0])


class World:
    def __init__(self, name, seed):
        self.name = name
        self.b = GlbBuilder()
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.photos = set()
        self.procedural = []
        self.content = []
        self.preview_pose = "0,0,0"

    def mat(self, name, texture_fn=None, photo=None, what=None, **kw):
        if name not in self.b.material_index:
            tex = texture_fn() if texture_fn else None
            self.b.material(name, tex, **kw)
            if photo:
                self.photos.update(photo if isinstance(photo, (list, tuple)) else [photo])
            if what:
                self.procedural.append(f"`{name}`: {what}")
        return name

    def g(self, material, node=None):
        return self.b.geom(material, node)

    # --- building blocks -------------------------------------------------------------------
    def wall_item(self, material, axis, coord, normal_sign, s, zc, w, h, offset=0.012,
                  thickness=0.0):
        n = np.zeros(3)
        n["xy".index(axis)] = normal_sign
        eu = np.cross(Z, n)
        centre = np.zeros(3)
        centre["xy".index(axis)] = coord
        centre["yx".index(axis)] = s
        centre[2] = zc
        origin = centre - eu * w / 2 - Z * h / 2 + n * (offset + thickness)
        quad(self.g(material), origin, eu * w, Z * h, uv_unit=True)
        if thickness > 0:
            lo = np.minimum(centre - eu * w / 2 - Z * h / 2, centre + eu * w / 2 + Z * h / 2 +
                            n * (offset + thickness))
            hi = np.maximum(centre - eu * w / 2 - Z * h / 2, centre + eu * w / 2 + Z * h / 2 +
                            n * (offset + thickness))
            lo[2], hi[2] = zc - h / 2, zc + h / 2
            lo, hi = lo.copy(), hi.copy()
            # Thin frame around the item (the front is the textured quad).
            fr = self.mat("frame_metal", color=(0.55, 0.56, 0.58))
            e = 0.03
            box(self.g(fr), lo - np.abs(eu) * e - Z * e, hi + np.abs(eu) * e - Z * (h), 1.0)
            box(self.g(fr), lo - np.abs(eu) * e + Z * h, hi + np.abs(eu) * e + Z * e, 1.0)
            box(self.g(fr), lo - np.abs(eu) * e, hi - np.abs(eu) * w, 1.0)
            box(self.g(fr), lo + np.abs(eu) * w, hi + np.abs(eu) * e, 1.0)

    def door(self, axis, coord, normal_sign, s, width=0.9, height=2.05):
        m = self.mat("door_wood", lambda: tx.door(self.rng),
                     what="wood grain (distorted rings, fine fibres) with panel mouldings")
        self.wall_item(m, axis, coord, normal_sign, s, height / 2, width, height, 0.015)
        fr = self.mat("door_frame", lambda: tx.wood(self.rng, 256, (95, 70, 50), 30),
                      what="dark wood grain")
        n = np.zeros(3)
        n["xy".index(axis)] = normal_sign
        eu = np.abs(np.cross(Z, n))
        c = np.zeros(3)
        c["xy".index(axis)] = coord
        c["yx".index(axis)] = s
        depth = np.abs(n) * 0.05
        for side in (-1, 1):
            p = c + side * eu * (width / 2 + 0.04)
            box(self.g(fr), p - eu * 0.04 - depth, p + eu * 0.04 + depth + Z * (height + 0.08),
                0.5)
        box(self.g(fr), c - eu * (width / 2 + 0.08) - depth + Z * height,
            c + eu * (width / 2 + 0.08) + depth + Z * (height + 0.08), 0.5)
        h = self.mat("handle_metal", color=(0.75, 0.75, 0.72))
        hp = c + eu * (width / 2 - 0.1) + n * 0.05 + Z * 1.0
        box(self.g(h), hp - eu * 0.06 - np.abs(n) * 0.03 - Z * 0.015,
            hp + eu * 0.06 + np.abs(n) * 0.03 + Z * 0.015, 0.2)
        self.content.append(f"door at {axis}={coord:g}, {'yx'['xy'.index(axis)]}={s:g}")

    def poster(self, photo, axis, coord, normal_sign, s, zc=1.5, w=0.6, h=0.8):
        m = self.mat(f"poster_{photo.split('.')[0]}",
                     lambda: tx.poster(photo, (int(384 * w / h), 384) if w < h else
                                       (512, int(512 * h / w))), photo=photo)
        self.wall_item(m, axis, coord, normal_sign, s, zc, w, h, 0.01, thickness=0.01)

    def notice_board(self, axis, coord, normal_sign, s, zc=1.45, w=1.2, h=0.8):
        m = self.mat("notice_board", lambda: tx.cork_board(self.rng),
                     photo=["page.png", "text.png", "coins.png"],
                     what="cork (two-scale noise) with pinned sheets (skimage page/text/coins)")
        self.wall_item(m, axis, coord, normal_sign, s, zc, w, h, 0.01, thickness=0.015)
        self.content.append(f"notice board at {axis}={coord:g}, {'yx'['xy'.index(axis)]}={s:g}")

    def whiteboard(self, axis, coord, normal_sign, s, zc=1.45, w=1.8, h=0.9):
        m = self.mat("whiteboard", lambda: tx.whiteboard(self.rng), photo="text.png",
                     what="white enamel with seeded marker strokes, boxes and a text sample")
        self.wall_item(m, axis, coord, normal_sign, s, zc, w, h, 0.01, thickness=0.015)

    def skirting(self, a, b, openings=()):
        m = self.mat("skirting", lambda: tx.wood(self.rng, 256, (70, 60, 55), 40),
                     what="dark wood grain")
        a, b = np.asarray(a, float), np.asarray(b, float)
        d = b - a
        length = np.linalg.norm(d)
        e = d / length
        cuts = sorted({0.0, length, *[o[0] for o in openings if o[2] <= 0.0],
                       *[o[1] for o in openings if o[2] <= 0.0]})
        for s0, s1 in zip(cuts[:-1], cuts[1:]):
            mid = 0.5 * (s0 + s1)
            if any(o[0] <= mid <= o[1] and o[2] <= 0.0 for o in openings):
                continue
            p0, p1 = a + e * s0, a + e * s1
            lo = np.minimum(p0, p1) - np.abs(e[::-1]) * 0.02
            hi = np.maximum(p0, p1) + np.abs(e[::-1]) * 0.02
            box(self.g(m), (lo[0], lo[1], 0.0), (hi[0], hi[1], 0.1), 0.5)

    def table(self, x0, y0, x1, y1, h=0.75):
        top = self.mat("table_wood", lambda: tx.wood(self.rng, 512, (175, 130, 85), 14),
                       what="light wood grain")
        leg = self.mat("table_leg", color=(0.25, 0.25, 0.27))
        box(self.g(top), (x0, y0, h - 0.04), (x1, y1, h), 1.0, skip_bottom=False)
        for x in (x0 + 0.05, x1 - 0.1):
            for y in (y0 + 0.05, y1 - 0.1):
                box(self.g(leg), (x, y, 0), (x + 0.05, y + 0.05, h - 0.04), 1.0)
        self.content.append(f"table x∈[{x0:g},{x1:g}] y∈[{y0:g},{y1:g}]")

    def monitor(self, x, y, facing):
        m = self.mat("monitor_screen", lambda: tx.photo("camera.png", (256, 160)),
                     photo="camera.png")
        case = self.mat("monitor_case", color=(0.12, 0.12, 0.13))
        box(self.g(case), (x - 0.05, y - 0.28, 0.75), (x + 0.05, y + 0.28, 1.12), 1.0)
        sgn = 1 if facing > 0 else -1
        quad(self.g(m), (x + sgn * 0.051, y - sgn * 0.26, 0.79), (0, sgn * 0.52, 0),
             (0, 0, 0.31), uv_unit=True)

    def shelf(self, x0, y0, x1, y1, h, front):
        """A bookshelf box; `front` is '+x', '-x', '+y' or '-y'."""
        wood = self.mat("shelf_wood", lambda: tx.wood(self.rng, 512, (130, 95, 65), 22),
                        what="mid wood grain")
        bk = self.mat("books", lambda: tx.books(self.rng),
                      what="seeded book spines (random widths, colours, title bands)")
        box(self.g(wood), (x0, y0, 0), (x1, y1, h), 0.8)
        eps = 0.005
        if front == "+y":
            quad(self.g(bk), (x0 + 0.03, y1 + eps, 0.05), (x1 - x0 - 0.06, 0, 0), (0, 0, h - 0.1),
                 uv_unit=True, flip=True)
        elif front == "-y":
            quad(self.g(bk), (x1 - 0.03, y0 - eps, 0.05), (-(x1 - x0 - 0.06), 0, 0),
                 (0, 0, h - 0.1), uv_unit=True, flip=True)
        elif front == "+x":
            quad(self.g(bk), (x1 + eps, y1 - 0.03, 0.05), (0, -(y1 - y0 - 0.06), 0),
                 (0, 0, h - 0.1), uv_unit=True, flip=True)
        else:
            quad(self.g(bk), (x0 - eps, y0 + 0.03, 0.05), (0, y1 - y0 - 0.06, 0), (0, 0, h - 0.1),
                 uv_unit=True, flip=True)
        self.content.append(f"bookshelf x∈[{x0:g},{x1:g}] y∈[{y0:g},{y1:g}] h={h:g}")

    def crate(self, x0, y0, x1, y1, h):
        m = self.mat("cardboard", lambda: tx.tint(tx.fractal(self.rng, 256, 256, 5, 1.0),
                                                  (190, 150, 100), 0.8),
                     what="cardboard brown, multi-scale noise")
        box(self.g(m), (x0, y0, 0), (x1, y1, h), 0.4)

    def floor(self, node, x0, y0, x1, y1, material, scale=2.0):
        quad(self.g(material, node), (x0, y0, 0), (x1 - x0, 0, 0), (0, y1 - y0, 0), scale)

    def ceiling(self, x0, y0, x1, y1, h):
        m = self.mat("ceiling_tiles", lambda: tx.ceiling_tiles(self.rng),
                     what="0.6 m acoustic tiles with speckle")
        quad(self.g(m), (x0, y1, h), (x1 - x0, 0, 0), (0, -(y1 - y0), 0), 0.6)

    def ceiling_lights(self, points, h, intensity):
        fix = self.mat("light_fixture", color=(0.1, 0.1, 0.1), emissive=(0.95, 0.95, 0.9))
        # Light names must be unique: the loader finds each light's node by name.
        for i, (x, y) in enumerate(points, start=len(self.b.lights)):
            # Downward spots with a wide cone: the ceiling itself gets only the ambient term
            # instead of saturated rings around each fixture.
            self.b.light(f"ceiling_light_{i}", (x, y, h - 0.05), intensity, kind="spot",
                         direction=(0, 0, -1), inner_deg=55.0, outer_deg=85.0)
            quad(self.g(fix), (x - 0.3, y + 0.3, h - 0.005), (0.6, 0, 0), (0, -0.6, 0), 1.0,
                 cell=1e9)

    def write(self, out_dir, size_text, path_text, path_points, notes=""):
        d = os.path.join(out_dir, self.name)
        os.makedirs(d, exist_ok=True)
        glb = os.path.join(d, f"{self.name}.glb")
        self.b.write(glb)
        lines = [f"# World `{self.name}`", "",
                 f"Generated by `tools/worldgen/worldgen.py` (seed {self.seed}); do not edit the "
                 f"`.glb` by hand, change the generator and run "
                 f"`/usr/bin/python3 tools/worldgen/worldgen.py --only {self.name}`.", "",
                 "Frame: x forward, y left, z up, metres (the glTF file is y-up as glTF "
                 "requires; minav converts at load). The floor nodes are named `floor_*` and "
                 "are left out of the collision triangles (a plane in the physics).", "",
                 f"**Size:** {size_text}", "",
                 f"**Lights:** {len(self.b.lights)} KHR_lights_punctual lights "
                 "(wide downward spot lights, 55°/85° cones, under the emissive ceiling "
                 "fixtures; intensity I gives I/d² on a white surface facing the light).", "",
                 "**Content:**", ""] + [f"- {c}" for c in self.content] + [
                 "", "**Taught path** (robot poses x, y in metres; " + path_text + "):", "",
                 "| waypoint | x | y |", "|---|---|---|"] + [
                 f"| {i} | {p[0]:g} | {p[1]:g} |" for i, p in enumerate(path_points)] + [
                 "", notes, "", "## Preview", "",
                 "![what the robot camera sees](preview.png)", "",
                 "`preview.png` (colour; the robot camera sees the gray version) was rendered "
                 "with", "", "```",
                 f"build/bin/minav render worlds/{self.name}/{self.name}.glb --pose "
                 f"{self.preview_pose} --color --out worlds/{self.name}/preview.png",
                 "```", "", "## Textures: licences and attribution", "",
                 "Photographs from scikit-image's sample data (`skimage/data`, as shipped by "
                 "Debian's python3-skimage), with the licences scikit-image states:", ""] + [
                 f"- `{p}`: {tx.PHOTO_LICENCES[p]}" for p in sorted(self.photos)] + [
                 "", "Procedural textures (generated from seeded multi-scale noise by "
                 "tools/worldgen/textures.py; no third-party content):", ""] + [
                 f"- {p}" for p in self.procedural] + [""]
        with open(os.path.join(d, "README.md"), "w") as f:
            f.write("\n".join(lines))
        return glb


def room(out):
    w = World("room", 101)
    w.preview_pose = "0.8,1.5,20"
    L, W, H = 8.0, 6.0, 2.7
    fl = w.mat("floor_vinyl", lambda: tx.floor_tiles(w.rng, base=(150, 148, 140)),
               what="0.5 m vinyl tiles: per-tile tone, two-scale mottling, grout lines")
    w.floor("floor_room", 0, 0, L, W, fl)
    w.ceiling(0, 0, L, W, H)
    br = w.mat("wall_brick", lambda: tx.brick(), photo="brick.png")
    pl = w.mat("wall_plaster", lambda: tx.plaster(w.rng),
               what="painted plaster: low-frequency blotches and fine grain")
    wall(w.g(br), (0, 0), (L, 0), H, uv_scale=1.2)
    wall(w.g(pl), (L, 0), (L, W), H, uv_scale=2.0)
    wall(w.g(pl), (L, W), (0, W), H, uv_scale=2.0)
    wall(w.g(pl), (0, W), (0, 0), H, uv_scale=2.0)
    for a, b in [((0, 0), (L, 0)), ((L, 0), (L, W)), ((L, W), (0, W)), ((0, W), (0, 0))]:
        w.skirting(a, b)
    w.content.append("walls: brick (y=0), painted plaster (others); skirting boards")
    w.door("x", L, -1, 1.6)
    w.whiteboard("x", 0.0, +1, 4.0)
    w.content.append("whiteboard on the wall x=0, y∈[3.1,4.9]")
    w.poster("astronaut.png", "y", W, -1, 1.6)
    w.poster("coffee.png", "y", W, -1, 3.6, w=0.9, h=0.6)
    w.poster("rocket.jpg", "y", W, -1, 5.6, w=0.9, h=0.6)
    w.poster("chelsea.png", "y", 0.0, +1, 1.4, w=0.9, h=0.6)
    w.poster("hubble_deep_field.jpg", "x", L, -1, 4.2, w=0.8, h=0.7)
    w.poster("camera.png", "x", 0.0, +1, 1.6, w=0.6, h=0.6)
    w.content.append("posters: astronaut, coffee, rocket (y=6 wall), chelsea (brick wall), "
                     "hubble (x=8 wall), camera (x=0 wall)")
    w.shelf(2.8, 0.0, 4.0, 0.4, 1.9, "+y")
    w.shelf(4.4, 0.0, 5.6, 0.4, 1.9, "+y")
    w.shelf(0.3, 5.6, 1.9, 6.0, 1.2, "-y")
    w.table(2.6, 2.5, 5.0, 3.5)
    w.monitor(3.2, 3.0, -1)
    w.monitor(4.4, 3.0, +1)
    w.table(6.6, 5.1, 7.9, 5.95)
    w.crate(7.3, 0.1, 7.9, 0.6, 0.5)
    w.crate(7.35, 0.65, 7.85, 1.05, 0.35)
    w.content.append("two monitors on the central table, cardboard crates in the corner x≈7.6, "
                     "y≈0.5")
    w.ceiling_lights([(x, y) for x in (1.5, 4.0, 6.5) for y in (1.5, 4.5)], H, 3.2)
    w.b.light("whiteboard_spot", (1.2, 4.0, H - 0.1), 4.0, kind="spot",
              direction=(-0.6, 0.0, -0.8), inner_deg=25, outer_deg=45)
    return w.write(out, f"{L:g} m (x) × {W:g} m (y) × {H:g} m, x∈[0,{L:g}], y∈[0,{W:g}]",
                   "start heading +x (yaw 0), two left turns, about 13 m",
                   [(1.0, 1.5), (6.5, 1.5), (6.5, 4.5), (2.0, 4.5)])


def corridor_walls(w, x0, x1, y_r, y_l, H, low=None, windows=None):
    """Side walls with painted plaster, a low-texture stretch [low] and optional windows on
    the left wall (openings list)."""
    pl = w.mat("wall_paint", lambda: tx.plaster(w.rng, color=(196, 204, 192), contrast=0.45),
               what="painted wall (low-frequency blotches, fine grain)")
    lowm = w.mat("wall_low_texture", lambda: tx.painted_low_texture(w.rng),
                 what="deliberately low-texture paint: faint very-low-frequency shading only")
    segments = [(x0, x1, pl)] if low is None else [(x0, low[0], pl), (low[0], low[1], lowm),
                                                   (low[1], x1, pl)]
    for a, b, m in segments:
        wall(w.g(m), (a, y_r), (b, y_r), H, uv_scale=2.0)
        if windows is None:
            wall(w.g(m), (b, y_l), (a, y_l), H, uv_scale=2.0)
    w.skirting((x0, y_r), (x1, y_r))
    if windows is None:
        w.skirting((x1, y_l), (x0, y_l))


def corridor(out):
    w = World("corridor", 202)
    w.preview_pose = "1,0,0"
    L, Y, H = 30.0, 1.1, 2.6
    fl = w.mat("floor_vinyl", lambda: tx.floor_tiles(w.rng, base=(135, 130, 120)),
               what="0.5 m vinyl tiles: per-tile tone, two-scale mottling, grout lines")
    w.floor("floor_corridor", 0, -Y, L, Y, fl)
    w.ceiling(0, -Y, L, Y, H)
    corridor_walls(w, 0, L, -Y, Y, H, low=(16.5, 23.0))
    end = w.mat("wall_brick", lambda: tx.brick(), photo="brick.png")
    wall(w.g(end), (0, Y), (0, -Y), H, uv_scale=1.2)
    wall(w.g(end), (L, -Y), (L, Y), H, uv_scale=1.2)
    w.door("x", L, -1, -0.3)
    w.poster("rocket.jpg", "x", L, -1, 0.65, w=0.6, h=0.8)
    w.poster("astronaut.png", "x", 0.0, +1, 0.0, w=0.6, h=0.8)
    for x in (3.0, 9.5, 14.5, 25.5):
        w.door("y", -Y, +1, x)
    for x in (6.0, 12.0, 27.5):
        w.door("y", Y, -1, x)
    for x in (8.0, 24.5):
        w.notice_board("y", Y, -1, x)
    for x in (12.0, 28.0):
        w.notice_board("y", -Y, +1, x)
    w.poster("coffee.png", "y", -Y, +1, 6.0, w=0.9, h=0.6)
    w.poster("chelsea.png", "y", Y, -1, 14.5, w=0.9, h=0.6)
    w.content.append("low-texture stretch x∈[16.5,23]: both walls plain paint, no doors or "
                     "boards (the floor tiles continue)")
    w.content.append("end walls: brick; poster at x=0; door and poster at x=30")
    w.ceiling_lights([(x, 0.0) for x in [0.7, *np.arange(1.5, L, 3.0), L - 0.7]], H, 2.5)
    return w.write(out, f"{L:g} m (x) × {2 * Y:g} m (y) × {H:g} m, x∈[0,{L:g}], "
                   f"y∈[-{Y:g},{Y:g}]", "straight along the centre line, yaw 0, 28 m",
                   [(1.0, 0.0), (29.0, 0.0)])


def corridor_windows(out):
    w = World("corridor_windows", 303)
    w.preview_pose = "1,-0.3,15"
    L, Y, H = 31.0, 1.2, 2.7
    fl = w.mat("floor_vinyl", lambda: tx.floor_tiles(w.rng, base=(140, 135, 150)),
               what="0.5 m vinyl tiles: per-tile tone, two-scale mottling, grout lines")
    w.floor("floor_corridor", 0, -Y, L, Y, fl)
    w.ceiling(0, -Y, L, Y, H)
    corridor_walls(w, 0, L, -Y, Y, H, windows=True)
    # Left wall (y = +Y) with 14 large windows, 1.6 m wide, sill 0.6 m, top 2.3 m.
    pl = "wall_paint"
    openings = [(1.5 + 2 * i, 3.1 + 2 * i, 0.6, 2.3) for i in range(14)]
    # The wall runs from x = 0 to L, facing the corridor on its right.
    wall(w.g(pl), (0, Y), (L, Y), H, openings=openings, uv_scale=2.0, facing="right")
    w.skirting((0, Y), (L, Y))
    fr = w.mat("window_frame", color=(0.85, 0.86, 0.88))
    for s0, s1, z0, z1 in openings:
        box(w.g(fr), (s0 - 0.05, Y - 0.06, z0 - 0.05), (s1 + 0.05, Y + 0.06, z0), 0.5)
        box(w.g(fr), (s0 - 0.05, Y - 0.06, z1), (s1 + 0.05, Y + 0.06, z1 + 0.05), 0.5)
        box(w.g(fr), (s0 - 0.05, Y - 0.06, z0), (s0, Y + 0.06, z1), 0.5)
        box(w.g(fr), (s1, Y - 0.06, z0), (s1 + 0.05, Y + 0.06, z1), 0.5)
        m = 0.5 * (s0 + s1)
        box(w.g(fr), (m - 0.025, Y - 0.03, z0), (m + 0.025, Y + 0.03, z1), 0.5)
        box(w.g(fr), (s0, Y - 0.03, 1.55), (s1, Y + 0.03, 1.6), 0.5)
    w.content.append("left wall y=1.2: 14 windows x∈[1.5+2i, 3.1+2i], z∈[0.6,2.3], frames and "
                     "mullions")
    out_tex = tx.outdoor(w.rng)
    od = w.mat("outdoor_view", None, photo="grass.png", color=(0, 0, 0), emissive=(1, 1, 1),
               what="outdoor view (emissive): sky gradient, multi-scale clouds, tree line "
                    "(grass photo foliage), lawn, distant buildings")
    idx = w.b.add_image(out_tex)
    w.b.materials[w.b.material_index[od]]["emissiveTexture"] = {"index": idx}
    g = w.g(od, "outdoor_backdrop")
    # Emissive surfaces need no lighting vertices: one quad each.
    quad(g, (-12.0, 7.0, -1.0), (55.0, 0, 0), (0, 0, 15.0), uv_unit=True, cell=1e9)
    g.uvs[-1][:, 0] *= 2.0
    sky = w.mat("outdoor_sky", None, color=(0, 0, 0), emissive=(0.85, 0.9, 1.0),
                what="sky above the backdrop (emissive, clouds)")
    sky_tex = tx.tint(tx.fractal(w.rng, 256, 256, 5, 2.0), (235, 238, 245), 0.3)
    w.b.materials[w.b.material_index[sky]]["emissiveTexture"] = {"index": w.b.add_image(sky_tex)}
    quad(w.g(sky, "outdoor_sky"), (-12.0, 7.0, 14.0), (55.0, 0, 0), (0, -7.0, 0), 8.0, cell=1e9)
    w.content.append("outdoor (emissive, no lights needed): backdrop plane at y=7 from z=-1 to "
                     "14 and a sky plane at z=14; brightness set by the renderer's emissive "
                     "scale")
    end = w.mat("wall_brick", lambda: tx.brick(), photo="brick.png")
    wall(w.g(end), (0, Y), (0, -Y), H, uv_scale=1.2)
    wall(w.g(end), (L, -Y), (L, Y), H, uv_scale=1.2)
    w.poster("hubble_deep_field.jpg", "x", L, -1, 0.3, w=0.8, h=0.7)
    w.poster("chelsea.png", "x", 0.0, +1, 0.0, w=0.9, h=0.6)
    for x in (4.0, 12.0, 20.0, 27.0):
        w.door("y", -Y, +1, x)
    for x in (8.0, 16.0, 24.0):
        w.notice_board("y", -Y, +1, x)
    w.shelf(29.0, -Y, 30.2, -Y + 0.35, 1.2, "+y")
    # Furniture at irregular places, at the camera's height (0.45 m): the windows repeat every
    # 2 m, and without something that does not, a view is much like the view 2 m further on.
    for x0, x1, h in [(5.2, 6.4, 0.9), (9.3, 10.1, 1.2), (13.0, 14.6, 0.9), (17.4, 18.2, 1.9),
                      (21.5, 23.0, 0.9), (25.0, 25.8, 1.2)]:
        w.shelf(x0, -Y, x1, -Y + 0.35, h, "+y")
    for x0, x1, h in [(6.1, 6.7, 0.5), (11.2, 12.4, 0.45), (15.3, 15.8, 0.35), (19.6, 20.5, 0.5),
                      (26.2, 26.6, 0.4)]:
        w.crate(x0, Y - 0.4, x1, Y - 0.05, h)
        w.content.append(f"crate x∈[{x0:g},{x1:g}] under the windows, h={h:g}")
    # Along the corridor, plus one close to each end wall so that the ends are not dim.
    w.ceiling_lights([(x, 0.0) for x in [0.7, *np.arange(2.0, L, 3.0), L - 0.7]], H, 2.5)
    return w.write(out, f"{L:g} m (x) × {2 * Y:g} m (y) × {H:g} m, x∈[0,{L:g}], "
                   f"y∈[-{Y:g},{Y:g}]", "straight along the centre line, yaw 0, 28.5 m",
                   [(1.0, 0.0), (29.5, 0.0)],
                   "The outdoor view is emissive: the lighting scale dims the corridor but "
                   "not the view (set the emissive scale separately).")


def room_corridor(out):
    w = World("room_corridor", 404)
    w.preview_pose = "5,3,90"
    H = 2.7
    fl = w.mat("floor_vinyl", lambda: tx.floor_tiles(w.rng, base=(150, 148, 140)),
               what="0.5 m vinyl tiles: per-tile tone, two-scale mottling, grout lines")
    fc = w.mat("floor_vinyl_corridor", lambda: tx.floor_tiles(w.rng, 512, 2, (120, 125, 135)),
               what="1 m vinyl tiles, darker")
    w.floor("floor_room", 0, 0, 6, 6, fl)
    w.floor("floor_corridor", -8, 6, 8, 8.2, fc, scale=2.0)
    w.ceiling(0, 0, 6, 6, H)
    w.ceiling(-8, 6, 8, 8.2, H)
    br = w.mat("wall_brick", lambda: tx.brick(), photo="brick.png")
    pl = w.mat("wall_plaster", lambda: tx.plaster(w.rng),
               what="painted plaster: low-frequency blotches and fine grain")
    # Double-sided: the wall y=6 is seen from the corridor and, through the opening, from the room.
    cp = w.mat("wall_paint", lambda: tx.plaster(w.rng, color=(196, 204, 192), contrast=0.45),
               what="painted wall (corridor)", double_sided=True)
    wall(w.g(br), (0, 0), (6, 0), H, uv_scale=1.2)
    wall(w.g(pl), (6, 0), (6, 6), H, uv_scale=2.0)
    wall(w.g(pl), (0, 6), (0, 0), H, uv_scale=2.0)
    opening = [(12.4, 13.6, 0.0, 2.1)]
    wall(w.g(cp), (-8, 6), (8, 6), H, openings=opening, uv_scale=2.0)
    wall(w.g(cp), (8, 8.2), (-8, 8.2), H, uv_scale=2.0)
    wall(w.g(br), (-8, 8.2), (-8, 6), H, uv_scale=1.2)
    wall(w.g(br), (8, 6), (8, 8.2), H, uv_scale=1.2)
    for a, b, o in [((0, 0), (6, 0), ()), ((6, 0), (6, 6), ()), ((0, 6), (0, 0), ()),
                    ((-8, 6), (8, 6), opening), ((8, 8.2), (-8, 8.2), ())]:
        w.skirting(a, b, o)
    fr = w.mat("door_frame", lambda: tx.wood(w.rng, 256, (95, 70, 50), 30), what="dark wood")
    box(w.g(fr), (4.32, 5.95, 0), (4.4, 6.05, 2.18), 0.5)
    box(w.g(fr), (5.6, 5.95, 0), (5.68, 6.05, 2.18), 0.5)
    box(w.g(fr), (4.32, 5.95, 2.1), (5.68, 6.05, 2.18), 0.5)
    w.content.append("room x∈[0,6], y∈[0,6] opening (1.2 m, no door) at x∈[4.4,5.6] onto a "
                     "corridor x∈[-8,8], y∈[6,8.2]")
    w.whiteboard("x", 6.0, -1, 2.5)
    w.content.append("whiteboard on the room wall x=6, y∈[1.6,3.4]")
    w.door("x", 0.0, +1, 4.6)
    w.poster("astronaut.png", "x", 0.0, +1, 1.8)
    w.poster("coffee.png", "y", 6.0, -1, 1.5, w=0.9, h=0.6)
    w.poster("chelsea.png", "y", 6.0, -1, 3.2, w=0.9, h=0.6)
    w.shelf(1.0, 0.0, 2.2, 0.4, 1.9, "+y")
    w.shelf(3.0, 0.0, 4.2, 0.4, 1.9, "+y")
    # What the camera (0.45 m up) faces through the first turn: the wall x=6 below 1.1 m. Bare
    # plaster there leaves the floor tiles' period as the only horizontal structure, and MI
    # registration between the turn's key images becomes ambiguous.
    w.shelf(5.65, 1.7, 6.0, 3.3, 0.9, "-x")
    w.shelf(5.6, 3.6, 6.0, 5.5, 1.9, "-x")
    w.table(1.2, 4.0, 3.4, 5.0)
    w.monitor(2.3, 4.5, +1)
    w.crate(5.2, 0.1, 5.8, 0.6, 0.5)
    # Corridor.
    w.door("x", -8.0, +1, 7.6)
    w.poster("moon.png", "x", -8.0, +1, 6.6, w=0.5, h=0.5)
    w.poster("rocket.jpg", "x", 8.0, -1, 7.1, w=0.6, h=0.8)
    for x in (-5.5, -1.0, 3.5):
        w.door("y", 8.2, -1, x)
    for x in (-6.0, 1.0):
        w.door("y", 6.0, +1, x)
    w.notice_board("y", 8.2, -1, -3.2)
    w.notice_board("y", 6.0, +1, -3.5)
    w.poster("hubble_deep_field.jpg", "y", 8.2, -1, 1.2, w=0.8, h=0.7)
    w.poster("camera.png", "y", 8.2, -1, 6.0, w=0.6, h=0.6)
    w.ceiling_lights([(1.5, 1.5), (4.5, 1.5), (1.5, 4.5), (4.5, 4.5)], H, 3.2)
    w.ceiling_lights([(x, 7.1) for x in (-7.3, -4.5, -1.5, 1.5, 4.5, 7.3)], H, 2.5)
    return w.write(out, "room 6 m × 6 m (x∈[0,6], y∈[0,6]) opening onto a corridor 16 m × 2.2 m "
                   "(x∈[-8,8], y∈[6,8.2]), height 2.7 m",
                   "start in the room heading +x, left turn towards the opening, left turn "
                   "into the corridor; about 20 m",
                   [(1.0, 3.0), (5.0, 3.0), (5.0, 7.1), (-6.5, 7.1)])


BUILDERS = {"room": room, "corridor": corridor, "room_corridor": room_corridor,
            "corridor_windows": corridor_windows}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "..",
                                                  "worlds"))
    ap.add_argument("--only", choices=sorted(BUILDERS), action="append")
    args = ap.parse_args()
    for name in args.only or BUILDERS:
        path = BUILDERS[name](args.out)
        print(f"{path}: {os.path.getsize(path) / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
