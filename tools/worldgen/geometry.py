"""Tessellated quads, boxes and walls with openings, in the minav world frame (z up)."""

import math

import numpy as np

MAX_CELL_M = 0.5  # per-vertex lighting needs vertices at most this far apart


def quad(g, origin, eu, ev, uv_scale=None, uv_unit=False, cell=MAX_CELL_M, flip=False):
    """Adds the parallelogram origin + s*eu + t*ev (s, t in [0, 1]) to Geometry g.
    UVs: uv_unit -> [0,1]^2 over the quad (v down from the top edge, image convention);
    otherwise metric, one texture repeat per uv_scale metres.
    Its front (counter-clockwise winding, the normal) is the side eu x ev points to, or the other
    side with flip: renderers cull the back of single-sided materials (glTF), so the front must
    be the side the quad is seen from. flip keeps the UVs, so the texture reads the same."""
    o, eu, ev = (np.asarray(x, float) for x in (origin, eu, ev))
    lu, lv = np.linalg.norm(eu), np.linalg.norm(ev)
    if lu < 1e-9 or lv < 1e-9:
        return
    nu = max(1, math.ceil(lu / cell))
    nv = max(1, math.ceil(lv / cell))
    n = np.cross(eu, ev)
    n /= np.linalg.norm(n)
    if flip:
        n = -n
    s = np.linspace(0, 1, nu + 1)
    t = np.linspace(0, 1, nv + 1)
    S, T = np.meshgrid(s, t, indexing="ij")
    P = o + S[..., None] * eu + T[..., None] * ev
    if uv_unit:
        U, V = S, 1.0 - T
    else:
        scale = uv_scale or 1.0
        U, V = S * lu / scale, -T * lv / scale
    pos = P.reshape(-1, 3)
    uv = np.stack([U.reshape(-1), V.reshape(-1)], 1)
    idx = []
    for i in range(nu):
        for j in range(nv):
            a = i * (nv + 1) + j
            b = (i + 1) * (nv + 1) + j
            idx += [a, b + 1, b, a, a + 1, b + 1] if flip else [a, b, b + 1, a, b + 1, a + 1]
    g.add(pos, np.tile(n, (len(pos), 1)), uv, idx)


def box(g, lo, hi, uv_scale=1.0, skip_bottom=True):
    """Axis-aligned box from corner lo to corner hi, metric UVs, outward normals."""
    x0, y0, z0 = lo
    x1, y1, z1 = hi
    dx, dy, dz = x1 - x0, y1 - y0, z1 - z0
    quad(g, (x0, y0, z1), (dx, 0, 0), (0, dy, 0), uv_scale)          # top
    if not skip_bottom:
        quad(g, (x0, y1, z0), (dx, 0, 0), (0, -dy, 0), uv_scale)
    quad(g, (x0, y0, z0), (dx, 0, 0), (0, 0, dz), uv_scale)          # -y face (v up: fine)
    quad(g, (x1, y1, z0), (-dx, 0, 0), (0, 0, dz), uv_scale)         # +y face
    quad(g, (x0, y1, z0), (0, -dy, 0), (0, 0, dz), uv_scale)         # -x face
    quad(g, (x1, y0, z0), (0, dy, 0), (0, 0, dz), uv_scale)          # +x face


def wall(g, a, b, height, openings=(), uv_scale=1.0, z0=0.0, facing="left"):
    """Vertical wall from floor point a to b, with rectangular openings given as
    (s0, s1, z_bottom, z_top) along-wall distances from a. It faces the left of a -> b seen
    from above (normal z x (b - a)): the walls of a room go round it counter-clockwise. With
    facing="right" it faces the other side and its texture still runs from a to b. A wall seen
    from both sides needs a double-sided material."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = b - a
    length = np.linalg.norm(d)
    e = np.array([d[0], d[1], 0.0]) / length
    cuts = sorted({0.0, length, *[o[0] for o in openings], *[o[1] for o in openings]})
    for s0, s1 in zip(cuts[:-1], cuts[1:]):
        mid = 0.5 * (s0 + s1)
        spans = [(z0, height)]
        for o in openings:
            if o[0] <= mid <= o[1]:
                spans = [(z0, o[2]), (o[3], height)]
        for za, zb in spans:
            if zb - za < 1e-6:
                continue
            origin = np.array([a[0], a[1], 0.0]) + e * s0 + np.array([0, 0, za])
            _metric_wall_quad(g, origin, e * (s1 - s0), np.array([0, 0, zb - za]), s0, za,
                              uv_scale, facing == "left")


def _metric_wall_quad(g, origin, eu, ev, s_offset, z_offset, uv_scale, flip):
    # UVs continue across the pieces of a wall so the texture does not jump at openings.
    before = g.count
    quad(g, origin, eu, ev, uv_scale, flip=flip)
    uv = g.uvs[-1]
    uv[:, 0] += s_offset / uv_scale
    uv[:, 1] -= z_offset / uv_scale
    assert g.count > before


# --- Additions for the generated world family (tools/worldgen/family.py) ---------------------
# Nothing above uses them: the shipped worlds are unchanged.

def patch(g, pts, z, uv_scale=1.0, cell=MAX_CELL_M, down=False):
    """A horizontal convex quad at height z: pts are its four corners (x, y), counter-clockwise
    seen from above. Tessellated bilinearly into cells of at most `cell` metres; metric UVs in
    world x, y (so floors and ceilings made of several patches tile seamlessly). It faces up
    (a floor), or down with down=True (a ceiling)."""
    p = np.asarray(pts, float).reshape(4, 2)
    nu = max(1, math.ceil(max(np.linalg.norm(p[1] - p[0]), np.linalg.norm(p[2] - p[3])) / cell))
    nv = max(1, math.ceil(max(np.linalg.norm(p[3] - p[0]), np.linalg.norm(p[2] - p[1])) / cell))
    s = np.linspace(0, 1, nu + 1)
    t = np.linspace(0, 1, nv + 1)
    S, T = np.meshgrid(s, t, indexing="ij")
    S, T = S[..., None], T[..., None]
    P = ((1 - S) * (1 - T) * p[0] + S * (1 - T) * p[1] + S * T * p[2] + (1 - S) * T * p[3])
    xy = P.reshape(-1, 2)
    pos = np.concatenate([xy, np.full((len(xy), 1), float(z))], 1)
    uv = np.stack([xy[:, 0] / uv_scale, -xy[:, 1] / uv_scale], 1)
    n = np.array([0.0, 0.0, -1.0 if down else 1.0])
    idx = []
    for i in range(nu):
        for j in range(nv):
            a = i * (nv + 1) + j
            b = (i + 1) * (nv + 1) + j
            idx += [a, b + 1, b, a, a + 1, b + 1] if down else [a, b, b + 1, a, b + 1, a + 1]
    g.add(pos, np.tile(n, (len(pos), 1)), uv, idx)


def obox(g, centre, ex, w, d, z0, z1, uv_scale=1.0, skip_bottom=True):
    """A box standing on its footprint: centre (x, y), its width w along the horizontal unit
    vector ex and its depth d along ey = ex turned 90 degrees to the left; from z0 to z1.
    Outward faces, metric UVs (like box(), which is axis-aligned)."""
    c = np.array([centre[0], centre[1], 0.0])
    ex = np.array([ex[0], ex[1], 0.0]) / math.hypot(ex[0], ex[1])
    ey = np.array([-ex[1], ex[0], 0.0])
    Z = np.array([0.0, 0.0, 1.0])
    h = z1 - z0
    lo = c - ex * w / 2 - ey * d / 2 + Z * z0
    quad(g, lo + Z * h, ex * w, ey * d, uv_scale)                                   # top
    if not skip_bottom:
        quad(g, lo + ey * d, ex * w, -ey * d, uv_scale)                             # bottom
    quad(g, lo, ex * w, Z * h, uv_scale)                                            # -ey
    quad(g, lo + ex * w + ey * d, -ex * w, Z * h, uv_scale)                         # +ey
    quad(g, lo + ey * d, -ey * d, Z * h, uv_scale)                                  # -ex
    quad(g, lo + ex * w, ey * d, Z * h, uv_scale)                                   # +ex
