"""What the generated worlds look like (tools/worldgen/family.py): materials, wall items,
furniture, ceiling lights, all planned from a Plan (family_layout.py) with a seeded generator
and no pixels; emit() then writes them through a GlbBuilder or ObjBuilder.

Richness r in [0, 1] sets how much there is to see: at 0 faintly textured paint, doors, skirting
boards and a few posters several metres apart; at 1 textured paint, brick and wood panelling,
photo posters, cork and white boards, shelves of books, cabinets, benches, plants and crates
a few tens of centimetres apart. The palette is bright (light paint, light floors) or dark."""

import math
import zlib

import numpy as np

import textures as tx
from family_layout import (PATH_CLEARANCE_M, left, oriented_rect, points_in_polygon,
                           polyline_segments, segment_distances, unit)
from geometry import obox, patch, quad, wall

Z = np.array([0.0, 0.0, 1.0])
FURNITURE_CLEARANCE_M = PATH_CLEARANCE_M + 0.05
DOOR_H = 2.05
OPENING_H = 2.1

PALETTES = {
    "bright": dict(walls=[(228, 224, 214), (214, 224, 230), (232, 222, 200), (220, 232, 214),
                          (236, 230, 226)],
                   floors=[(175, 170, 160), (160, 165, 176), (186, 176, 152), (168, 172, 160)],
                   ceiling=(236, 236, 232), wood=(178, 132, 88), door=(165, 118, 75),
                   skirting=(95, 80, 70), metal=(0.72, 0.73, 0.75)),
    "dark": dict(walls=[(112, 102, 94), (92, 102, 120), (126, 98, 82), (90, 100, 90),
                        (106, 106, 112)],
                 floors=[(82, 78, 72), (70, 76, 88), (96, 82, 66), (78, 84, 78)],
                 ceiling=(160, 160, 156), wood=(104, 72, 48), door=(96, 66, 44),
                 skirting=(45, 40, 38), metal=(0.35, 0.36, 0.38)),
}

PHOTOS = ["astronaut.png", "coffee.png", "chelsea.png", "camera.png", "rocket.jpg",
          "hubble_deep_field.jpg", "moon.png", "coins.png", "retina.jpg", "cell.png", "ihc.png",
          "clock_motion.png", "page.png", "gravel.png"]
LICENCES = {**tx.PHOTO_LICENCES, **tx.FAMILY_PHOTO_LICENCES}


def _c(rgb, k=1.0):
    return tuple(int(np.clip(v * k, 0, 255)) for v in rgb)


class Style:
    """Materials of one world: name -> spec (what make_texture() draws)."""

    def __init__(self, palette, richness, rng):
        self.p = PALETTES[palette]
        self.palette = palette
        self.r = richness
        self.rng = rng
        self.specs = {}
        self.photos_used = set()
        self.poster_count = 0

    def add(self, name, kind, **kw):
        if name not in self.specs:
            self.specs[name] = dict(kind=kind, **kw)
        return name

    # base surfaces -----------------------------------------------------------------
    def wall_paint(self, tag=""):
        col = self.p["walls"][int(self.rng.integers(len(self.p["walls"])))]
        contrast = 0.05 + 0.4 * self.r + self.rng.uniform(-0.03, 0.03)
        return self.add(f"wall_paint{tag}", "paint", color=col, contrast=round(contrast, 3),
                        sigma=float(self.rng.choice([1.0, 1.5, 2.5])), scale=2.0)

    def blank_paint(self):
        col = self.p["walls"][int(self.rng.integers(len(self.p["walls"])))]
        return self.add("wall_blank", "paint", color=col, contrast=0.035, sigma=10.0, scale=3.0)

    def brick(self):
        k = 1.0 if self.palette == "bright" else 0.6
        return self.add("wall_brick", "brick", tone=k, scale=1.2)

    def panelling(self):
        return self.add("wall_panels", "planks", color=self.p["wood"], planks=5, vertical=True,
                        scale=1.2)

    def floor(self):
        base = self.p["floors"][int(self.rng.integers(len(self.p["floors"])))]
        kind = self.rng.choice(["tiles", "tiles", "carpet", "planks"])
        if kind == "tiles":
            grout = 0.85 - 0.35 * self.r
            return self.add("floor_tiles", "tiles", base=base, tiles=int(self.rng.choice([2, 4])),
                            grout=round(grout, 3), scale=2.0)
        if kind == "carpet":
            return self.add("floor_carpet", "carpet", color=base, contrast=0.25 + 0.5 * self.r,
                            scale=1.0)
        return self.add("floor_planks", "planks", color=_c(self.p["wood"], 0.9), planks=6,
                        vertical=False, scale=1.5)

    def ceiling(self):
        if self.rng.random() < 0.6:
            return self.add("ceiling_tiles", "ceiling", color=self.p["ceiling"], scale=0.6)
        return self.add("ceiling_paint", "paint", color=self.p["ceiling"], contrast=0.08,
                        sigma=4.0, scale=2.0)

    def skirting(self):
        return self.add("skirting", "wood", color=self.p["skirting"], rings=40, scale=0.5)

    # items -------------------------------------------------------------------------
    def poster(self):
        name = PHOTOS[self.poster_count % len(PHOTOS)]
        k = self.poster_count // len(PHOTOS)
        self.poster_count += 1
        if k == 0:
            crop = (0.0, 0.0, 1.0, 1.0)
        else:
            u, v = self.rng.uniform(0, 0.45, 2)
            crop = (float(u), float(v), float(u + 0.55), float(v + 0.55))
        self.photos_used.add(name)
        return self.add(f"poster_{len(self.specs):02d}_{name.split('.')[0]}", "poster",
                        photo=name, crop=crop)

    def texture(self, name, kind, **kw):
        return self.add(name, kind, **kw)

    def photos(self):
        """The photographs the world's textures use (for the licences)."""
        used = set()
        for spec in self.specs.values():
            used.update({"poster": [spec.get("photo")], "screen": [spec.get("photo")],
                         "cork": ["page.png", "text.png", "coins.png"], "whiteboard": ["text.png"],
                         "sign": ["text.png"], "foliage": ["grass.png"],
                         "brick": ["brick.png"]}.get(spec["kind"], []))
        return sorted(used)

    def colour(self, name, rgb):
        return self.add(name, None, color=rgb)


def make_texture(spec, rng):
    """The texture image of a material spec (None: untextured)."""
    k = spec["kind"]
    if k is None:
        return None
    if k == "paint":
        return tx.paint(rng, 256, spec["color"], spec["contrast"], spec["sigma"])
    if k == "brick":
        a = tx.brick(512).astype(float) * spec["tone"]
        return np.clip(a, 0, 255).astype(np.uint8)
    if k == "planks":
        return tx.wood_planks(rng, 512, spec["color"], spec["planks"], spec["vertical"])
    if k == "tiles":
        return tx.floor_tiles(rng, 512, spec["tiles"], spec["base"], spec["grout"])
    if k == "carpet":
        return tx.carpet(rng, 256, spec["color"], spec["contrast"])
    if k == "ceiling":
        return tx.ceiling_tiles(rng, 256, spec["color"])
    if k == "wood":
        return tx.wood(rng, 256, spec["color"], spec.get("rings", 18.0),
                       spec.get("vertical", False))
    if k == "door":
        a = tx.door(rng).astype(float) * (np.asarray(spec["color"], float) / (150, 105, 65))
        return np.clip(a, 0, 255).astype(np.uint8)
    if k == "books":
        return tx.books(rng)
    if k == "cork":
        return tx.cork_board(rng)
    if k == "whiteboard":
        return tx.whiteboard(rng)
    if k == "poster":
        return tx.poster_crop(spec["photo"], spec["crop"], (384, 512))
    if k == "radiator":
        return tx.radiator(rng)
    if k == "cabinet":
        return tx.cabinet_front(rng, (256, 256), spec["rows"], spec["color"])
    if k == "fabric":
        return tx.fabric(rng, 256, spec["color"])
    if k == "cardboard":
        return tx.tint(tx.fractal(rng, 256, 256, 5, 1.0), (190, 150, 100), 0.8)
    if k == "foliage":
        g = tx.photo("grass.png", (256, 256)).astype(float)
        return np.clip(g * np.array([0.55, 0.85, 0.45]), 0, 255).astype(np.uint8)
    if k == "sign":
        return tx.sign(rng, (384, 128), spec["color"])
    if k == "screen":
        return tx.photo(spec["photo"], (256, 160))
    raise ValueError(k)


# --- Planning --------------------------------------------------------------------------

def _interior_angles(poly):
    """Interior angle (radians) of the free space at each vertex."""
    n = len(poly)
    out = []
    for i in range(n):
        a, b, c = poly[i - 1], poly[i], poly[(i + 1) % n]
        d1, d2 = unit(b - a), unit(c - b)
        turn = math.atan2(d1[0] * d2[1] - d1[1] * d2[0], float(np.dot(d1, d2)))
        out.append(math.pi - turn)
    return out


def _corner_margin(angle):
    """How far from a corner of the free space (interior angle in radians) an item along one of
    its walls starts: in an acute corner a 0.5 m deep one would poke into the other wall."""
    if angle < math.pi / 2 + 1e-6:
        return 0.12 + max(0.0, 0.5 / math.tan(max(angle, 0.2)))
    return 0.12


class Decor:
    """Everything placed in a plan: items (dicts, emitted by emit()) and their footprints."""

    def __init__(self, plan, params, rng):
        self.plan = plan
        self.params = params
        self.rng = rng
        self.style = Style(params["palette"], params["richness"], rng)
        self.items = []
        self.edge_mats = []
        self.lights = []      # dict(type, position, direction, intensity, outer, inner)
        self.fixtures = []    # (x, y)

    # footprints ----------------------------------------------------------------------
    def _fits(self, fp, own_edge=None, clearance=FURNITURE_CLEARANCE_M):
        plan = self.plan
        pa, pb = polyline_segments(plan.path)
        fa, fb = polyline_segments(fp, closed=True)
        if segment_distances(fa, fb, pa, pb).min() < clearance:
            return False
        inner = fp + (np.mean(fp, 0) - fp) * 0.02
        if not np.all(points_in_polygon(inner, plan.polygon)):
            return False
        wa, wb = plan.walls()
        keep = np.ones(len(wa), bool)
        if own_edge is not None:
            keep[own_edge] = False
        if keep.any() and segment_distances(fa, fb, wa[keep], wb[keep]).min() < 0.03:
            return False
        for other in plan.furniture:
            oa, ob = polyline_segments(other, closed=True)
            if segment_distances(fa, fb, oa, ob).min() < 0.05:
                return False
            if np.any(points_in_polygon(fp, other)) or np.any(points_in_polygon(other, fp)):
                return False
        return True

    def _occupy(self, fp):
        self.plan.furniture.append(np.asarray(fp, float))

    # walls ---------------------------------------------------------------------------
    def plan_walls(self):
        st, plan, rng, r = self.style, self.plan, self.rng, self.params["richness"]
        main = st.wall_paint()
        self.main_mat = main
        second = st.wall_paint("_b") if r > 0.3 and rng.random() < 0.7 else main
        self.floor_mat = st.floor()
        self.ceiling_mat = st.ceiling()
        self.skirting_mat = st.skirting()
        angles = _interior_angles(plan.polygon)
        n = len(plan.polygon)
        for i, tag in enumerate(plan.edge_tags):
            a, b = plan.edge(i)
            L = float(np.linalg.norm(b - a))
            kind = tag["kind"]
            wainscot = None
            if tag.get("blank"):
                mat = st.blank_paint()
            elif kind in ("end", "start"):
                mat = second
            elif r > 0.55 and L > 2.0 and rng.random() < 0.25 * r:
                mat = st.brick()
            else:
                mat = main if rng.random() < 0.75 else second
                if r > 0.45 and L > 1.5 and rng.random() < 0.3 * r:
                    wainscot = (st.panelling(), round(float(rng.uniform(0.9, 1.2)), 2))
            self.edge_mats.append((mat, wainscot))
            if tag.get("blank") or kind == "jamb":
                continue
            self.items.append(dict(type="skirting", a=a, b=b))
            if L < 0.8:
                continue
            e = unit(b - a)
            nrm = left(e)
            m0, m1 = _corner_margin(angles[i]), _corner_margin(angles[(i + 1) % n])
            if kind in ("end", "start"):
                self._end_wall_item(i, a, e, nrm, L)
            else:
                self._pack_edge(i, a, e, nrm, L, m0, m1, kind)

    def _end_wall_item(self, i, a, e, n, L):
        rng = self.rng
        choice = rng.choice(["door", "poster", "board", "shelf"], p=[0.35, 0.3, 0.2, 0.15])
        s = L / 2 + float(rng.uniform(-0.2, 0.2)) * L
        s = float(np.clip(s, 0.6, L - 0.6))
        if choice == "shelf" and self._try_furniture(i, a, e, n, s, "shelf", L):
            return
        if choice == "door" and L > 1.4:
            self.items.append(dict(type="door", c=a + e * s, f=n, w=0.9))
        elif choice == "board":
            self.items.append(dict(type="board", c=a + e * s, f=n, w=min(1.2, L - 0.6), h=0.8,
                                   zc=1.35, mat=self.style.texture("notice_board", "cork")))
        else:
            self.items.append(dict(type="poster", c=a + e * s, f=n, w=0.6, h=0.8, zc=1.3,
                                   mat=self.style.poster()))

    def _pack_edge(self, i, a, e, n, L, m0, m1, kind):
        rng, r = self.rng, self.params["richness"]
        kinds = ["door", "poster", "board", "whiteboard", "radiator", "sign", "shelf", "cabinet",
                 "bench", "crates", "plant", "sofa", "table"]
        w = np.array([0.30 + 0.25 * (1 - r), 0.28, 0.15 * r, 0.07 * r, 0.10, 0.05, 0.22 * r,
                      0.12 * r, 0.05 * r, 0.06 * r, 0.05 * r,
                      0.06 * r if kind == "room" else 0.0, 0.08 * r if kind == "room" else 0.0])
        w = w / w.sum()
        gap_lo = 0.25 + 1.2 * (1 - r)
        gap_hi = 0.9 + 4.5 * (1 - r)
        s = m0 + float(rng.uniform(0.0, gap_hi))
        while True:
            k = str(rng.choice(kinds, p=w))
            width = self._width(k)
            if s + width > L - m1:
                # Something narrower may still fit at the end of a sparse wall.
                break
            c = s + width / 2
            if k in ("shelf", "cabinet", "bench", "crates", "plant", "sofa", "table"):
                if not self._try_furniture(i, a, e, n, c, k, L, width):
                    k = "poster"
                    width = 0.6
                    c = s + width / 2
            if k == "door":
                self.items.append(dict(type="door", c=a + e * c, f=n, w=width))
            elif k == "poster":
                hw = float(rng.choice([0.6, 0.8, 0.9]))
                hh = 0.8 if hw <= 0.6 else 0.6
                self.items.append(dict(type="poster", c=a + e * c, f=n, w=hw if hw <= width else
                                       width, h=hh, zc=round(float(rng.uniform(1.05, 1.6)), 2),
                                       mat=self.style.poster()))
            elif k == "board":
                self.items.append(dict(type="board", c=a + e * c, f=n, w=width, h=0.8,
                                       zc=1.4, mat=self.style.texture("notice_board", "cork")))
            elif k == "whiteboard":
                self.items.append(dict(type="whiteboard", c=a + e * c, f=n, w=width, h=0.9,
                                       zc=1.45, mat=self.style.texture("whiteboard", "whiteboard")))
            elif k == "radiator":
                fp = oriented_rect(a + e * c + n * 0.06, e, width, 0.1)
                self._occupy(fp)
                self.items.append(dict(type="radiator", c=a + e * c, f=n, w=width,
                                       mat=self.style.texture("radiator", "radiator")))
            elif k == "sign":
                self.items.append(dict(type="sign", c=a + e * c, f=n, w=width, h=0.14, zc=1.95,
                                       mat=self.style.texture(
                                           f"sign_{int(rng.integers(3))}", "sign",
                                           color=[(30, 90, 60), (40, 60, 140),
                                                  (150, 40, 40)][int(rng.integers(3))])))
            s += width + float(rng.uniform(gap_lo, gap_hi))

    def _width(self, k):
        rng = self.rng
        return {"door": 0.9, "poster": 0.9, "board": float(rng.uniform(0.9, 1.5)),
                "whiteboard": float(rng.uniform(1.2, 2.0)),
                "radiator": float(rng.uniform(0.8, 1.6)),
                "sign": 0.45, "shelf": float(rng.uniform(0.8, 1.6)),
                "cabinet": float(rng.uniform(0.6, 1.2)), "bench": float(rng.uniform(1.2, 2.0)),
                "crates": float(rng.uniform(0.5, 1.0)), "plant": 0.55,
                "sofa": float(rng.uniform(1.6, 2.2)), "table": float(rng.uniform(1.2, 1.8))}[k]

    def _try_furniture(self, i, a, e, n, c, k, L, width=None):
        rng = self.rng
        width = width or self._width(k)
        depth = {"shelf": float(rng.uniform(0.3, 0.4)), "cabinet": 0.45, "bench": 0.4,
                 "crates": float(rng.uniform(0.4, 0.6)), "plant": 0.55, "sofa": 0.85,
                 "table": 0.75}[k]
        centre = a + e * c + n * (depth / 2 + 0.03)
        fp = oriented_rect(centre, e, width, depth)
        if not self._fits(fp, own_edge=i):
            return False
        self._occupy(fp)
        item = dict(type=k, c=centre, f=n, w=width, d=depth)
        st = self.style
        if k == "shelf":
            item["h"] = round(float(rng.uniform(0.9, 2.0)), 2)
            item["mat"] = st.texture("shelf_wood", "wood", color=_c(st.p["wood"], 0.85), rings=22)
            item["books"] = st.texture(f"books_{int(rng.integers(2))}", "books")
        elif k == "cabinet":
            item["h"] = round(float(rng.uniform(0.75, 1.3)), 2)
            item["front"] = st.texture(f"cabinet_{int(rng.integers(2))}", "cabinet",
                                       rows=int(rng.integers(2, 5)),
                                       color=[(150, 155, 160), (170, 140, 100),
                                              (110, 120, 135)][int(rng.integers(3))])
        elif k == "sofa":
            item["mat"] = st.texture("sofa_fabric", "fabric",
                                     color=[(70, 90, 120), (120, 60, 50), (80, 100, 70)][
                                         int(rng.integers(3))])
        elif k == "crates":
            item["mat"] = st.texture("cardboard", "cardboard")
            item["h"] = round(float(rng.uniform(0.35, 0.9)), 2)
        elif k == "plant":
            item["mat"] = st.texture("foliage", "foliage")
        elif k in ("bench", "table"):
            item["mat"] = st.texture("table_wood", "wood", color=st.p["wood"], rings=14)
            item["monitor"] = k == "table" and rng.random() < 0.6
        self.items.append(item)
        return True

    # openings ------------------------------------------------------------------------
    def plan_openings(self):
        frame = self.style.texture("door_frame", "wood", color=_c(self.style.p["wood"], 0.6),
                                   rings=30)
        for o in self.plan.openings:
            self.items.append(dict(type="opening", o=o, mat=frame))
            e = unit(o["b"] - o["a"])
            for p in (o["a"], o["b"]):
                # The frame's posts: 0.08 m wide, centred on the jamb.
                self._occupy(oriented_rect(p + o["into"] * o["wall_depth"] / 2, e, 0.08,
                                           max(o["wall_depth"], 0.1) + 0.06))

    # rooms: free-standing furniture ----------------------------------------------------
    def plan_rooms(self):
        plan, rng, r = self.plan, self.rng, self.params["richness"]
        st = self.style
        island = getattr(plan, "island", None)
        if island is not None:
            x0, y0, x1, y1 = island
            # The largest table that keeps its distance from the loop (the arcs cut corners).
            for inset in np.arange(0.6, 2.5, 0.1):
                fp = np.array([[x0 + inset, y0 + inset], [x1 - inset, y0 + inset],
                               [x1 - inset, y1 - inset], [x0 + inset, y1 - inset]])
                if x1 - x0 - 2 * inset < 0.6 or y1 - y0 - 2 * inset < 0.6:
                    break
                if self._fits(fp):
                    self._island(fp)
                    break
        tries = int(3 + 10 * r)
        for room in plan.rooms:
            rx0, ry0, rx1, ry1 = room
            for _ in range(tries):
                k = str(rng.choice(["table", "shelf_pair", "crates", "sofa"], p=[0.4, 0.25, 0.2,
                                                                                  0.15]))
                w, d = {"table": (rng.uniform(1.2, 2.0), rng.uniform(0.7, 1.0)),
                        "shelf_pair": (rng.uniform(1.0, 1.8), 0.7),
                        "crates": (rng.uniform(0.5, 1.0), rng.uniform(0.4, 0.7)),
                        "sofa": (rng.uniform(1.6, 2.2), 0.85)}[k]
                ex = np.array([[1.0, 0.0], [0.0, 1.0]][int(rng.integers(2))])
                c = np.array([rng.uniform(rx0 + 0.3, rx1 - 0.3), rng.uniform(ry0 + 0.3, ry1 - 0.3)])
                fp = oriented_rect(c, ex, float(w), float(d))
                if not self._fits(fp, clearance=FURNITURE_CLEARANCE_M + 0.1):
                    continue
                self._occupy(fp)
                f = left(ex) * (1 if rng.random() < 0.5 else -1)
                item = dict(type=k, c=c, f=f, w=float(w), d=float(d), ex=ex)
                if k == "table":
                    item["type"] = "table"
                    item["mat"] = st.texture("table_wood", "wood", color=st.p["wood"], rings=14)
                    item["monitor"] = rng.random() < 0.7
                elif k == "shelf_pair":
                    item["h"] = round(float(rng.uniform(1.1, 1.9)), 2)
                    item["mat"] = st.texture("shelf_wood", "wood", color=_c(st.p["wood"], 0.85),
                                             rings=22)
                    item["books"] = st.texture("books_0", "books")
                    item["books2"] = st.texture("books_1", "books")
                elif k == "crates":
                    item["mat"] = st.texture("cardboard", "cardboard")
                    item["h"] = round(float(rng.uniform(0.35, 0.9)), 2)
                else:
                    item["mat"] = st.texture("sofa_fabric", "fabric", color=(80, 90, 110))
                self.items.append(item)

    def _island(self, fp):
        rng, st = self.rng, self.style
        self._occupy(fp)
        c = fp.mean(0)
        w = float(fp[1, 0] - fp[0, 0])
        d = float(fp[3, 1] - fp[0, 1])
        k = "table" if rng.random() < 0.6 or min(w, d) < 0.8 else "shelf_pair"
        ex = np.array([1.0, 0.0])
        item = dict(type=k, c=c, f=np.array([0.0, 1.0]), w=w, d=d, ex=ex, island=True)
        if k == "table":
            item["mat"] = st.texture("table_wood", "wood", color=st.p["wood"], rings=14)
            item["monitor"] = True
        else:
            item["h"] = round(float(rng.uniform(1.1, 1.8)), 2)
            item["mat"] = st.texture("shelf_wood", "wood", color=_c(st.p["wood"], 0.85), rings=22)
            item["books"] = st.texture("books_0", "books")
            item["books2"] = st.texture("books_1", "books")
        self.items.append(item)

    # lights --------------------------------------------------------------------------
    def plan_lights(self, mode, max_lights=32):
        """Ceiling fixture positions and their lights. mode: file (in the mesh), scenario (in
        the scenario file) or none (minav's default lighting)."""
        plan, rng, H = self.plan, self.rng, self.params["height_m"]
        wa, wb = plan.walls()
        spacing = float(rng.uniform(2.6, 3.4))
        for _ in range(20):
            pts = []
            for line in plan.light_lines:
                line = np.asarray(line, float)
                seg_len = np.linalg.norm(np.diff(line, axis=0), axis=1)
                total = float(seg_len.sum())
                count = max(1, int(round(total / spacing)))
                for k in range(count):
                    s = (k + 0.5) * total / count
                    acc = 0.0
                    for j, L in enumerate(seg_len):
                        if s <= acc + L or j == len(seg_len) - 1:
                            pts.append(line[j] + (line[j + 1] - line[j]) * ((s - acc) / L))
                            break
                        acc += L
            for (x0, y0, x1, y1) in plan.light_rects:
                nx = max(1, int(round((x1 - x0) / spacing)))
                ny = max(1, int(round((y1 - y0) / spacing)))
                for i in range(nx):
                    for j in range(ny):
                        pts.append(np.array([x0 + (i + 0.5) * (x1 - x0) / nx,
                                             y0 + (j + 0.5) * (y1 - y0) / ny]))
            # Not at a wall; not two in one place (arms meeting at a junction).
            kept = []
            for p in pts:
                if not points_in_polygon(p[None], plan.polygon)[0]:
                    continue
                if segment_distances(p[None], p[None], wa, wb).min() < 0.45:
                    continue
                if any(np.linalg.norm(p - q) < 1.2 for q in kept):
                    continue
                kept.append(p)
            if len(kept) <= max_lights:
                break
            spacing *= 1.15
        self.fixtures = [np.round(p, 3) for p in kept] if mode != "none" else []
        # About 0.45-0.6 of full white on the floor right below a light, whatever the height.
        base = float(rng.uniform(2.3, 3.3)) * (H / 2.6) ** 2
        if self.params["palette"] == "bright":
            base *= 0.9
        kind = "spot" if mode == "file" or rng.random() < 0.6 else "point"
        self.light_kind = kind
        for p in self.fixtures:
            if kind == "spot":
                self.lights.append(dict(type="spot", position=(float(p[0]), float(p[1]), H - 0.05),
                                        direction=(0.0, 0.0, -1.0), intensity=round(base, 3),
                                        outer=85.0, inner=55.0))
            else:
                z = H - 0.45
                self.lights.append(dict(type="point", position=(float(p[0]), float(p[1]), z),
                                        intensity=round(0.75 * base * (z / (H - 0.05)) ** 2, 3)))


# --- Emission --------------------------------------------------------------------------

class Emitter:
    def __init__(self, builder, decor, seed):
        self.b = builder
        self.d = decor
        self.seed = seed
        self.H = decor.params["height_m"]

    def mat(self, name, **kw):
        if name not in self.b.material_index:
            spec = self.d.style.specs.get(name)
            if spec is None:
                self.b.material(name, None, **kw)
            else:
                rng = np.random.default_rng([self.seed, 7, zlib.crc32(name.encode())])
                tex = make_texture(spec, rng)
                if tex is None:
                    self.b.material(name, None, color=tuple(c / 255 for c in spec["color"]), **kw)
                else:
                    self.b.material(name, tex, **kw)
        return name

    def g(self, name, node=None, **kw):
        return self.b.geom(self.mat(name, **kw), node)

    def colour(self, name, rgb01):
        if name not in self.b.material_index:
            self.b.material(name, None, color=rgb01)
        return self.b.geom(name)

    def flat(self, mat, c, f, w, zc, h, off):
        """A vertical textured rectangle facing f (its image upright, read from in front)."""
        f3 = np.array([f[0], f[1], 0.0])
        r3 = np.array([-f[1], f[0], 0.0])
        c3 = np.array([c[0], c[1], 0.0])
        origin = c3 + f3 * off - r3 * w / 2 + Z * (zc - h / 2)
        quad(self.g(mat), origin, r3 * w, Z * h, uv_unit=True)

    def scale(self, name):
        spec = self.d.style.specs.get(name, {})
        return spec.get("scale", 1.0)

    def emit(self):
        d, plan, H = self.d, self.d.plan, self.H
        for q in plan.pieces:
            patch(self.g(d.floor_mat, f"floor_{d.floor_mat}"), q, 0.0, self.scale(d.floor_mat))
            patch(self.g(d.ceiling_mat), q, H, self.scale(d.ceiling_mat), down=True)
        for i in range(len(plan.polygon)):
            a, b = plan.edge(i)
            mat, wainscot = d.edge_mats[i]
            if wainscot is None:
                wall(self.g(mat), a, b, H, uv_scale=self.scale(mat))
            else:
                wm, hw = wainscot
                wall(self.g(wm), a, b, hw, uv_scale=self.scale(wm))
                wall(self.g(mat), a, b, H, uv_scale=self.scale(mat), z0=hw)
        metal = d.style.p["metal"]
        for it in d.items:
            getattr(self, "_" + it["type"])(it, metal)
        fix = "light_fixture"
        for p in d.fixtures:
            if fix not in self.b.material_index:
                self.b.material(fix, None, color=(0.1, 0.1, 0.1), emissive=(0.95, 0.95, 0.9))
            quad(self.b.geom(fix), (p[0] - 0.3, p[1] + 0.3, H - 0.005), (0.6, 0, 0), (0, -0.6, 0),
                 1.0, cell=1e9)

    # items -------------------------------------------------------------------------
    def _skirting(self, it, metal):
        a, b = it["a"], it["b"]
        e = unit(b - a)
        L = float(np.linalg.norm(b - a))
        obox(self.g(self.d.skirting_mat), a + e * L / 2 + left(e) * 0.01, e, L, 0.02, 0.0, 0.1,
             self.scale(self.d.skirting_mat))

    def _framed(self, it, frame_rgb, depth=0.015):
        c, f = it["c"], it["f"]
        e = -left(f)  # along the wall
        frame = self.colour(f"frame_{'%02x%02x%02x' % tuple(int(v * 255) for v in frame_rgb)}",
                            frame_rgb)
        m = 0.03
        obox(frame, c + f * depth / 2, e, it["w"] + 2 * m, depth, it["zc"] - it["h"] / 2 - m,
             it["zc"] + it["h"] / 2 + m, 1.0)
        self.flat(it["mat"], c, f, it["w"], it["zc"], it["h"], depth + 0.002)

    def _poster(self, it, metal):
        self._framed(it, metal)

    def _board(self, it, metal):
        self._framed(it, (0.42, 0.3, 0.2))

    def _whiteboard(self, it, metal):
        self._framed(it, (0.8, 0.8, 0.82))
        c, f = it["c"], it["f"]
        tray = self.colour("frame_tray", (0.6, 0.6, 0.62))
        obox(tray, c + f * 0.05, -left(f), it["w"], 0.07, it["zc"] - it["h"] / 2 - 0.06,
             it["zc"] - it["h"] / 2 - 0.03, 1.0)

    def _sign(self, it, metal):
        self.flat(it["mat"], it["c"], it["f"], it["w"], it["zc"], it["h"], 0.01)

    def _door(self, it, metal):
        c, f, w = it["c"], it["f"], it["w"]
        door = self.d.style.texture("door_wood", "door", color=self.d.style.p["door"])
        frame = self.d.style.texture("door_frame", "wood", color=_c(self.d.style.p["wood"], 0.6),
                                     rings=30)
        self.flat(door, c, f, w, DOOR_H / 2, DOOR_H, 0.012)
        e = -left(f)
        g = self.g(frame)
        for side in (-1, 1):
            obox(g, c + e * side * (w / 2 + 0.03) + f * 0.025, e, 0.06, 0.05, 0.0, DOOR_H + 0.06,
                 0.5)
        obox(g, c + f * 0.025, e, w + 0.12, 0.05, DOOR_H, DOOR_H + 0.06, 0.5)
        handle = self.colour("handle_metal", (0.75, 0.75, 0.72))
        obox(handle, c + e * (w / 2 - 0.1) + f * 0.04, e, 0.12, 0.05, 0.99, 1.02, 0.2)

    def _radiator(self, it, metal):
        c, f, w = it["c"], it["f"], it["w"]
        body = self.colour("radiator_body", (0.85, 0.85, 0.83))
        obox(body, c + f * 0.06, -left(f), w, 0.08, 0.15, 0.7, 1.0)
        self.flat(it["mat"], c, f, w, 0.425, 0.55, 0.101)

    def _shelf(self, it, metal):
        c, f, w, dd, h = it["c"], it["f"], it["w"], it["d"], it["h"]
        obox(self.g(it["mat"]), c, -left(f), w, dd, 0.0, h, 0.8)
        self.flat(it["books"], c, f, w - 0.06, h / 2, h - 0.1, dd / 2 + 0.005)

    def _shelf_pair(self, it, metal):
        c, w, dd, h = it["c"], it["w"], it["d"], it["h"]
        obox(self.g(it["mat"]), c, it["ex"], w, dd, 0.0, h, 0.8)
        n = left(it["ex"])
        self.flat(it["books"], c, n, w - 0.06, h / 2, h - 0.1, dd / 2 + 0.005)
        self.flat(it["books2"], c, -n, w - 0.06, h / 2, h - 0.1, dd / 2 + 0.005)

    def _cabinet(self, it, metal):
        c, f, w, dd, h = it["c"], it["f"], it["w"], it["d"], it["h"]
        body = self.colour("cabinet_body", metal)
        obox(body, c, -left(f), w, dd, 0.0, h, 1.0)
        self.flat(it["front"], c, f, w - 0.02, h / 2, h - 0.02, dd / 2 + 0.004)

    def _bench(self, it, metal):
        c, f, w, dd = it["c"], it["f"], it["w"], it["d"]
        e = -left(f)
        obox(self.g(it["mat"]), c, e, w, dd, 0.4, 0.45, 1.0, skip_bottom=False)
        legs = self.colour("leg_metal", (0.25, 0.25, 0.27))
        for s in (-1, 1):
            obox(legs, c + e * s * (w / 2 - 0.08), e, 0.05, dd - 0.06, 0.0, 0.4, 1.0)

    def _table(self, it, metal):
        c, w, dd = it["c"], it["w"], it["d"]
        ex = it.get("ex", -left(it["f"]))
        ey = left(ex)
        obox(self.g(it["mat"]), c, ex, w, dd, 0.71, 0.75, 1.0, skip_bottom=False)
        legs = self.colour("leg_metal", (0.25, 0.25, 0.27))
        for sx in (-1, 1):
            for sy in (-1, 1):
                obox(legs, c + ex * sx * (w / 2 - 0.06) + ey * sy * (dd / 2 - 0.06), ex, 0.05,
                     0.05, 0.0, 0.71, 1.0)
        if it.get("monitor"):
            f = it["f"]
            case = self.colour("monitor_case", (0.12, 0.12, 0.13))
            e = -left(f)
            mw = min(0.56, w - 0.2)
            obox(case, c, e, mw, 0.06, 0.76, 1.1, 1.0)
            screen = self.d.style.texture("monitor_screen", "screen", photo="camera.png")
            self.flat(screen, c, f, mw - 0.04, 0.93, 0.3, 0.031)
            self.flat(screen, c, -f, mw - 0.04, 0.93, 0.3, 0.031)

    def _crates(self, it, metal):
        c, f, w, dd, h = it["c"], it["f"], it["w"], it["d"], it["h"]
        e = it.get("ex", -left(f))
        g = self.g(it["mat"])
        obox(g, c, e, w, dd, 0.0, h, 0.4)
        if w > 0.7:
            obox(g, c + e * w * 0.2, e, w * 0.5, dd * 0.8, h, h + 0.3, 0.4)

    def _plant(self, it, metal):
        c = it["c"]
        e = -left(it["f"])
        pot = self.colour("plant_pot", (0.55, 0.3, 0.2))
        obox(pot, c, e, 0.35, 0.35, 0.0, 0.4, 1.0)
        obox(self.g(it["mat"]), c, e, 0.5, 0.5, 0.4, 1.15, 0.5)

    def _sofa(self, it, metal):
        c, f, w, dd = it["c"], it["f"], it["w"], it["d"]
        e = it.get("ex", -left(f))
        g = self.g(it["mat"])
        obox(g, c, e, w, dd, 0.0, 0.42, 0.6)
        obox(g, c - f * (dd / 2 - 0.1), e, w, 0.2, 0.42, 0.82, 0.6)
        for s in (-1, 1):
            obox(g, c + e * s * (w / 2 - 0.08), e, 0.16, dd, 0.42, 0.62, 0.6)

    def _opening(self, it, metal):
        o = it["o"]
        a, b, into = o["a"], o["b"], o["into"]
        depth = o["wall_depth"]
        e = unit(b - a)
        w = float(np.linalg.norm(b - a))
        c = (a + b) / 2
        g = self.g(it["mat"])
        thick = max(depth, 0.1)
        mid = c + into * (depth / 2)
        # Lintel over the doorway, up to the ceiling, seen from both sides and from below.
        lintel = self.d.main_mat
        obox(self.g(lintel), mid, e, w, thick, OPENING_H, self.H, self.scale(lintel),
             skip_bottom=False)
        for p in (a, b):
            obox(g, p + into * (depth / 2), e, 0.08, thick + 0.06, 0.0, OPENING_H + 0.06, 0.5)
        obox(g, mid, e, w + 0.08, thick + 0.06, OPENING_H - 0.06, OPENING_H, 0.5,
             skip_bottom=False)
