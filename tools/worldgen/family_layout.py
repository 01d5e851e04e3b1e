"""Floor plans of the generated world family (tools/worldgen/family.py), in the minav world
frame (x forward, y left, z up, metres).

A plan's free space is one simple polygon, counter-clockwise seen from above: its edges are the
walls and every wall faces in (geometry.wall's "left"). It is tiled by convex quads (floors and
ceilings), and it carries the taught path: straight runs with their end points only, and arcs
sampled as waypoints every 0.1-0.25 m (as scenarios/room.yaml gives its quarter circles).
Checks: the path keeps PATH_CLEARANCE_M from every wall and piece of furniture, and a replica
of minav's teach driver (engine/scenario/teach_driver.cpp, pure pursuit on a unicycle) keeps the
robot's chassis box off them; both raise PlanError when violated."""

import math

import numpy as np

PATH_CLEARANCE_M = 0.5        # taught path to walls and furniture
CHASSIS_CLEARANCE_M = 0.08    # the simulated teach: chassis box to walls and furniture
# Pioneer 3-DX collision box (engine/physics/pioneer_params.hpp): 0.455 x 0.381 m, centred
# 0.045 m behind the axle (the robot's origin).
CHASSIS = dict(length=0.455, width=0.381, centre_x=-0.045)
MAX_ARC_STEP_DEG = 22.5


class PlanError(RuntimeError):
    """A world that would not be fair (path too close to a wall, robot touching one...)."""


# --- 2-D helpers ---------------------------------------------------------------------------

def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def left(d):
    return np.array([-d[1], d[0]], float)


def heading(deg):
    return np.array([math.cos(math.radians(deg)), math.sin(math.radians(deg))])


def cross2(a, b):
    return a[0] * b[1] - a[1] * b[0]


def line_intersection(p, d, q, e):
    """The point p + t d on the line q + s e."""
    m = np.array([[d[0], -e[0]], [d[1], -e[1]]], float)
    t, _ = np.linalg.solve(m, np.asarray(q, float) - np.asarray(p, float))
    return np.asarray(p, float) + t * np.asarray(d, float)


def polygon_area(poly):
    p = np.asarray(poly, float)
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def points_in_polygon(pts, poly):
    """Ray casting, vectorized over pts (k, 2)."""
    pts = np.asarray(pts, float).reshape(-1, 2)
    p = np.asarray(poly, float)
    q = np.roll(p, -1, 0)
    x, y = pts[:, 0:1], pts[:, 1:2]
    cond = (p[None, :, 1] > y) != (q[None, :, 1] > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = p[None, :, 0] + (y - p[None, :, 1]) * (q[None, :, 0] - p[None, :, 0]) / (
            q[None, :, 1] - p[None, :, 1])
    return (np.sum(cond & (x < xi), 1) % 2) == 1


def _pt_seg(p, a, b):
    ab = b - a
    L2 = np.maximum(np.sum(ab * ab, -1), 1e-18)
    t = np.clip(np.sum((p - a) * ab, -1) / L2, 0.0, 1.0)
    return np.linalg.norm(p - (a + t[..., None] * ab), axis=-1)


def segment_distances(a1, b1, a2, b2):
    """Distances (n, m) between the segments a1[i]-b1[i] and a2[j]-b2[j]."""
    a1, b1 = np.asarray(a1, float)[:, None, :], np.asarray(b1, float)[:, None, :]
    a2, b2 = np.asarray(a2, float)[None, :, :], np.asarray(b2, float)[None, :, :]
    d = np.minimum(np.minimum(_pt_seg(a1, a2, b2), _pt_seg(b1, a2, b2)),
                   np.minimum(_pt_seg(a2, a1, b1), _pt_seg(b2, a1, b1)))

    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (
            r[..., 0] - p[..., 0])
    o1, o2 = orient(a1, b1, a2), orient(a1, b1, b2)
    o3, o4 = orient(a2, b2, a1), orient(a2, b2, b1)
    crossing = (o1 * o2 < 0) & (o3 * o4 < 0)
    return np.where(crossing, 0.0, d)


def polyline_segments(pts, closed=False):
    p = np.asarray(pts, float)
    if closed:
        return p, np.roll(p, -1, 0)
    return p[:-1], p[1:]


def arc_lengths(pts):
    p = np.asarray(pts, float)
    return np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])


def point_at(pts, s):
    """Point and unit tangent at arc length s (clamped) along a polyline."""
    p = np.asarray(pts, float)
    arc = arc_lengths(p)
    s = min(max(s, 0.0), arc[-1])
    i = int(np.clip(np.searchsorted(arc, s, side="right") - 1, 0, len(p) - 2))
    d = p[i + 1] - p[i]
    L = np.linalg.norm(d)
    return p[i] + d * ((s - arc[i]) / L), d / L


def rect(x0, y0, x1, y1):
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)


def oriented_rect(c, ex, w, d):
    """Footprint (4, 2), counter-clockwise, of a box of width w along ex and depth d."""
    ex = unit(ex)
    ey = left(ex)
    c = np.asarray(c, float)
    return np.array([c - ex * w / 2 - ey * d / 2, c + ex * w / 2 - ey * d / 2,
                     c + ex * w / 2 + ey * d / 2, c - ex * w / 2 + ey * d / 2])


def offset_chain(C, offsets):
    """The polyline C offset by offsets[i] (left positive) along segment i, mitred."""
    C = np.asarray(C, float)
    n = len(C) - 1
    d = [unit(C[i + 1] - C[i]) for i in range(n)]
    out = [C[0] + left(d[0]) * offsets[0]]
    for i in range(1, n):
        p = C[i - 1] + left(d[i - 1]) * offsets[i - 1]
        q = C[i] + left(d[i]) * offsets[i]
        out.append(line_intersection(p, d[i - 1], q, d[i]))
    out.append(C[n] + left(d[n - 1]) * offsets[n - 1])
    return np.array(out)


# --- The taught path --------------------------------------------------------------------

def fillet_path(P, radii, ds):
    """Waypoints of the polyline P with its inner vertices rounded by arcs of the given radii,
    sampled every ds at most (and at most MAX_ARC_STEP_DEG per step). A closed path (P[-1] ==
    P[0]) stays closed. Returns (waypoints (k, 2), corners: one dict per inner vertex with
    turn_deg (signed, left positive), radius, the waypoint index range of its arc)."""
    P = np.asarray(P, float)
    pts = [P[0]]
    corners = []
    tangents = []
    for i in range(1, len(P) - 1):
        d1, d2 = unit(P[i] - P[i - 1]), unit(P[i + 1] - P[i])
        th = math.atan2(cross2(d1, d2), float(np.dot(d1, d2)))
        R = float(radii[i - 1])
        T = R * math.tan(abs(th) / 2)
        tangents.append(T)
        A = P[i] - d1 * T
        sgn = 1.0 if th > 0 else -1.0
        O = A + left(d1) * R * sgn
        n = max(math.ceil(R * abs(th) / ds - 1e-9), math.ceil(math.degrees(abs(th)) /
                                                               MAX_ARC_STEP_DEG - 1e-9), 1)
        r0 = A - O
        first = len(pts) if np.linalg.norm(A - pts[-1]) > 1e-3 else len(pts) - 1
        for k in range(n + 1):
            a = th * k / n
            c, s = math.cos(a), math.sin(a)
            q = O + np.array([c * r0[0] - s * r0[1], s * r0[0] + c * r0[1]])
            if np.linalg.norm(q - pts[-1]) > 1e-3:
                pts.append(q)
        # Waypoint indices of the arc's first (A) and last (B) points.
        corners.append({"turn_deg": math.degrees(th), "radius": R, "first": first,
                        "last": len(pts) - 1})
    # The arcs must fit on their segments.
    for i in range(len(P) - 1):
        L = float(np.linalg.norm(P[i + 1] - P[i]))
        t_in = tangents[i - 1] if i >= 1 else 0.0
        t_out = tangents[i] if i < len(tangents) else 0.0
        if t_in + t_out > L + 1e-6:
            raise PlanError(f"arcs of {t_in:.2f} + {t_out:.2f} m do not fit on a {L:.2f} m "
                            f"segment of the path")
    if np.linalg.norm(P[-1] - pts[-1]) > 1e-3:
        pts.append(P[-1])
    wp = np.round(np.array(pts), 3)
    keep = [0] + [k for k in range(1, len(wp)) if np.linalg.norm(wp[k] - wp[k - 1]) > 1e-9]
    new_index = np.cumsum(np.isin(np.arange(len(wp)), keep)) - 1
    for c in corners:
        c["first"] = int(new_index[c["first"]])
        c["last"] = int(new_index[c["last"]])
    return wp[keep], corners


def straight_runs(wp, min_len=0.3):
    """(arc_start, arc_end) of the path's straight segments (longer than min_len)."""
    arc = arc_lengths(wp)
    return [(arc[i], arc[i + 1]) for i in range(len(wp) - 1) if arc[i + 1] - arc[i] > min_len]


# --- Plans ------------------------------------------------------------------------------

class Plan:
    """Free space, pieces, path and everything placed in it (no pixels)."""

    def __init__(self, shape):
        self.shape = shape
        self.polygon = None      # (n, 2) CCW
        self.edge_tags = []      # per edge: dict(kind=side|end|start|jamb|niche|room, ...)
        self.pieces = []         # convex quads (4, 2) CCW, tiling the free space
        self.openings = []       # doorways: dict(a, b, into (unit), depth)
        self.light_lines = []    # polylines along which ceiling lights go
        self.light_rects = []    # rectangles covered by a grid of ceiling lights
        self.rooms = []          # rectangles where free-standing furniture may go
        self.corner_points = None
        self.radii = []
        self.path = None
        self.corners = []
        self.closed = False
        self.furniture = []      # footprints (4, 2) of everything standing on the floor
        self.niche_arcs = []     # arc lengths of the path where niches face each other
        self.notes = []

    # walls ---------------------------------------------------------------------------
    def walls(self):
        return polyline_segments(self.polygon, closed=True)

    def edge(self, i):
        p = self.polygon
        return p[i], p[(i + 1) % len(p)]

    def path_length(self):
        return float(arc_lengths(self.path)[-1])

    def set_polygon(self, poly, tags):
        poly = np.asarray(poly, float)
        # Drop repeated vertices and merge collinear edges of the same kind.
        keep_p, keep_t = [], []
        n = len(poly)
        for i in range(n):
            if np.linalg.norm(poly[i] - poly[(i + 1) % n]) < 1e-9:
                continue
            keep_p.append(poly[i])
            keep_t.append(tags[i])
        poly, tags = np.array(keep_p), keep_t
        changed = True
        while changed:
            changed = False
            n = len(poly)
            for i in range(n):
                a, b, c = poly[i - 1], poly[i], poly[(i + 1) % n]
                if abs(cross2(unit(b - a), unit(c - b))) < 1e-9 and np.dot(b - a, c - b) > 0 \
                        and tags[i - 1] == tags[i]:
                    poly = np.delete(poly, i, 0)
                    del tags[i]
                    changed = True
                    break
        if polygon_area(poly) <= 0:
            raise PlanError("the free space polygon is not counter-clockwise")
        self.polygon, self.edge_tags = poly, tags

    def add_niche(self, edge_index, s0, s1, depth, kind="niche"):
        """Cuts a doorway [s0, s1] (along the edge from its first vertex) into the wall and puts
        a small room of that width and depth behind it. Returns its floor piece, or None if it
        would overlap the rest of the free space."""
        a, b = self.edge(edge_index)
        e = unit(b - a)
        n = left(e)  # into the free space
        p0, p1 = a + e * s0, a + e * s1
        q0, q1 = p0 - n * depth, p1 - n * depth
        # The niche (and a wall's thickness around it) must lie outside the free space.
        margin = 0.15
        u = np.linspace(-margin, (s1 - s0) + margin, 12)
        v = np.linspace(0.05, depth + margin, 8)
        U, V = np.meshgrid(u, v)
        probe = p0[None, :] + U.reshape(-1, 1) * e[None, :] - V.reshape(-1, 1) * n[None, :]
        if np.any(points_in_polygon(probe, self.polygon)):
            return None
        box = np.array([p0, p1, q1, q0])
        wa, wb = self.walls()
        keep = np.ones(len(wa), bool)
        keep[edge_index] = False
        if np.min(segment_distances(box, np.roll(box, -1, 0), wa[keep], wb[keep])) < margin:
            return None
        tag = self.edge_tags[edge_index]
        poly = list(self.polygon)
        tags = list(self.edge_tags)
        ins = [p0, q0, q1, p1]
        poly[edge_index + 1:edge_index + 1] = ins
        tags[edge_index:edge_index + 1] = [tag, {"kind": "jamb"}, {"kind": kind},
                                           {"kind": "jamb"}, tag]
        self.set_polygon(poly, tags)
        piece = np.array([q0, q1, p1, p0]) if polygon_area([q0, q1, p1, p0]) > 0 else \
            np.array([p0, p1, q1, q0])
        self.pieces.append(piece)
        self.openings.append({"a": p0, "b": p1, "into": -n, "depth": depth, "wall_depth": 0.0,
                              "kind": kind})
        return piece

    # checks --------------------------------------------------------------------------
    def clearances(self):
        """Per path segment: distance to the nearest wall, and to the nearest furniture."""
        pa, pb = polyline_segments(self.path)
        wa, wb = self.walls()
        dw = segment_distances(pa, pb, wa, wb).min(1)
        df = np.full(len(pa), np.inf)
        for f in self.furniture:
            fa, fb = polyline_segments(f, closed=True)
            df = np.minimum(df, segment_distances(pa, pb, fa, fb).min(1))
        return dw, df

    def check_path(self):
        if not points_in_polygon(self.path[:1], self.polygon)[0]:
            raise PlanError("the taught path starts outside the free space")
        dw, df = self.clearances()
        d = np.minimum(dw, df)
        if d.min() < PATH_CLEARANCE_M - 1e-6:
            k = int(np.argmin(d))
            what = "a wall" if dw[k] <= df[k] else "furniture"
            raise PlanError(f"{self.shape}: the taught path passes {d.min():.3f} m from {what} "
                            f"near ({self.path[k][0]:.2f}, {self.path[k][1]:.2f}); at least "
                            f"{PATH_CLEARANCE_M} m is required")
        return float(d.min())

    def obstacle_segments(self):
        wa, wb = self.walls()
        A, B = [wa], [wb]
        for f in self.furniture:
            fa, fb = polyline_segments(f, closed=True)
            A.append(fa)
            B.append(fb)
        return np.concatenate(A), np.concatenate(B)


def fit_radii(build, radii, min_radius=0.5):
    """build(radii) -> Plan. Shrinks a corner's radius (by 8 % steps, down to min_radius) while
    its arc comes closer than the clearance to a wall: a large radius cuts the inner corner."""
    radii = list(radii)
    for _ in range(60):
        plan = build(radii)
        dw, _ = plan.clearances()
        # Segment k joins waypoints k and k + 1; an arc's own segments are first..last - 1.
        arc_of = {}
        for i, c in enumerate(plan.corners):
            for k in range(c["first"], c["last"]):
                arc_of[k] = i
        shrink = set()
        for k in np.nonzero(dw < PATH_CLEARANCE_M + 0.02)[0]:
            if int(k) in arc_of:
                shrink.add(arc_of[int(k)])
            elif dw[k] < PATH_CLEARANCE_M:
                raise PlanError(f"{plan.shape}: a straight part of the path passes "
                                f"{dw[k]:.3f} m from a wall")
        if not shrink:
            return plan
        if all(radii[i] <= min_radius + 1e-9 for i in shrink):
            raise PlanError(f"{plan.shape}: corner(s) {sorted(shrink)} too close to a wall even "
                            f"at radius {min_radius} m")
        for i in shrink:
            radii[i] = max(min_radius, round(radii[i] * 0.92, 3))
    raise PlanError("radii did not converge")


# --- The teach driver, replicated -------------------------------------------------------

class _Polyline:
    def __init__(self, pts):
        self.p = np.asarray(pts, float)
        self.arc = arc_lengths(self.p)
        self.length = float(self.arc[-1])
        d = np.diff(self.p, axis=0)
        self.t = d / np.linalg.norm(d, axis=1)[:, None]

    def turn(self, i):
        a, b = self.t[i - 1], self.t[i]
        return math.atan2(cross2(a, b), float(np.dot(a, b)))

    def point_at(self, s):
        i = int(np.clip(np.searchsorted(self.arc, s, side="right") - 1, 0, len(self.t) - 1))
        return self.p[i] + self.t[i] * (s - self.arc[i])

    def project(self, q, lo, hi):
        a, b = self.p[:-1], self.p[1:]
        ab = b - a
        t = np.clip(np.sum((q - a) * ab, 1) / np.sum(ab * ab, 1), 0, 1)
        s = self.arc[:-1] + t * np.linalg.norm(ab, axis=1)
        d = np.linalg.norm(q - (a + t[:, None] * ab), axis=1)
        ok = (self.arc[1:] >= lo) & (self.arc[:-1] <= hi)
        d = np.where(ok, d, np.inf)
        k = int(np.argmin(d))
        return float(np.clip(s[k], lo, hi))


def simulate_teach(plan, speed=0.3, corner_speed=0.08, lookahead=0.4, min_lookahead=0.12,
                   max_w=0.8, max_acc=0.3, tol=0.03, creep=0.02, dt=1.0 / 60.0):
    """Drives the plan's path as engine/scenario/teach_driver.cpp does (a unicycle instead of
    the wheel dynamics) and returns (the smallest distance from the chassis box to a wall or
    furniture, the duration). Raises PlanError if the driver does not finish."""
    path = _Polyline(plan.path)
    wa, wb = plan.obstacle_segments()
    turns = [(path.arc[i], abs(path.turn(i))) for i in range(1, len(path.p) - 1)]
    corners = []
    for arc_i, turn in turns:
        if turn < 1e-6:
            continue
        v_c = min(speed, corner_speed * (math.pi / 2) / turn)
        corners.append((arc_i, v_c, float(np.clip(lookahead * v_c / speed, min_lookahead,
                                                  lookahead))))
    corners = np.array(corners) if corners else np.zeros((0, 3))

    def limit(progress):
        lim = speed
        if len(corners):
            arc_i, v_c, l_c = corners[:, 0], corners[:, 1], corners[:, 2]
            before = progress < arc_i - l_c
            during = (~before) & (progress <= arc_i + l_c)
            d = arc_i - l_c - progress
            lims = np.where(before, np.sqrt(v_c ** 2 + 2 * max_acc * np.maximum(d, 0)),
                            np.where(during, v_c, np.inf))
            lim = min(lim, float(lims.min()))
        to_end = path.length - progress - tol
        v_end = math.sqrt(2 * max_acc * max(0.0, to_end))
        return float(np.clip(min(lim, v_end), creep, speed))

    d0 = plan.path[1] - plan.path[0]
    x, y, yaw = float(plan.path[0][0]), float(plan.path[0][1]), math.atan2(d0[1], d0[0])
    progress, v_prev = 0.0, 0.0
    L, Wd, cx = CHASSIS["length"], CHASSIS["width"], CHASSIS["centre_x"]
    body = np.array([[cx - L / 2, -Wd / 2], [cx + L / 2, -Wd / 2], [cx + L / 2, Wd / 2],
                     [cx - L / 2, Wd / 2]])
    best = np.inf
    t = 0.0
    end = plan.path[-1]
    for step in range(int(1200 / dt)):
        window = lookahead + speed * dt + 0.5
        progress = max(progress, path.project(np.array([x, y]), progress - window,
                                              progress + window))
        to_goal = math.hypot(end[0] - x, end[1] - y)
        if (progress >= path.length - window and to_goal <= tol) or progress >= path.length:
            return best, t
        v = min(limit(progress), v_prev + max_acc * dt)
        v = max(v, min(creep, speed))
        la = float(np.clip(lookahead * v / speed, min_lookahead, lookahead))
        target = path.point_at(progress + la)
        dx, dy = target[0] - x, target[1] - y
        c, s = math.cos(yaw), math.sin(yaw)
        xr, yr = c * dx + s * dy, -s * dx + c * dy
        if xr <= 0.0:
            v, w = 0.0, math.copysign(max_w, yr)
        else:
            curv = 2.0 * yr / max(xr * xr + yr * yr, 1e-12)
            w = v * curv
            if abs(w) > max_w:
                w = math.copysign(max_w, w)
                v = max_w / abs(curv)
        v_prev = v
        x += v * math.cos(yaw) * dt
        y += v * math.sin(yaw) * dt
        yaw += w * dt
        t += dt
        if step % 3 == 0:
            c, s = math.cos(yaw), math.sin(yaw)
            pts = body @ np.array([[c, s], [-s, c]]) + np.array([x, y])
            d = segment_distances(pts, np.roll(pts, -1, 0), wa, wb).min()
            best = min(best, float(d))
            if d < CHASSIS_CLEARANCE_M:
                raise PlanError(f"{plan.shape}: the simulated teach brings the chassis "
                                f"{d:.3f} m from a wall or furniture at ({x:.2f}, {y:.2f})")
    raise PlanError(f"{plan.shape}: the simulated teach did not reach the end")


# --- Shapes -----------------------------------------------------------------------------

def corridor_plan(shape, C, half_widths, delta, start_gap, end_gap, radii, ds, end_blank):
    """A corridor along the centreline C (segment i half as wide as half_widths[i]), closed by a
    wall at each end; the path runs delta to the left of the centreline from start_gap after
    the start wall to end_gap before the end wall, its corners rounded by radii."""
    C = np.asarray(C, float)
    n = len(C) - 1
    plan = Plan(shape)
    right = offset_chain(C, [-h for h in half_widths])
    lft = offset_chain(C, list(half_widths))
    poly = list(right) + list(lft[::-1])
    tags = [{"kind": "side", "seg": i, "side": "right"} for i in range(n)]
    tags.append({"kind": "end", "blank": end_blank})
    tags += [{"kind": "side", "seg": i, "side": "left"} for i in reversed(range(n))]
    tags.append({"kind": "start"})
    plan.set_polygon(poly, tags)
    for i in range(n):
        q = np.array([right[i], right[i + 1], lft[i + 1], lft[i]])
        if not _convex(q):
            raise PlanError(f"{shape}: corridor segment {i} is too short for its corners")
        plan.pieces.append(q)
    P = offset_chain(C, [delta] * n)
    d0, d1 = unit(C[1] - C[0]), unit(C[n] - C[n - 1])
    P[0] = P[0] + d0 * start_gap
    P[-1] = P[-1] - d1 * end_gap
    plan.corner_points = P
    plan.radii = list(radii)
    plan.path, plan.corners = fillet_path(P, radii, ds)
    plan.light_lines = [C]
    plan.centreline = C
    return plan


def _convex(q):
    q = np.asarray(q, float)
    s = [cross2(q[(i + 1) % 4] - q[i], q[(i + 2) % 4] - q[(i + 1) % 4]) for i in range(4)]
    return all(v > 1e-9 for v in s)


def junction_plan(shape, arms, w_x, w_y, entry, exit_, start_gap, end_gap, radius, ds,
                  end_blank, delta=0.0):
    """A T or + junction at the origin: arms maps a direction in degrees (0, 90, 180, 270) to
    its length from the junction's edge; the arms along x are w_x wide, along y w_y. The path
    starts start_gap from the end wall of arm `entry` and ends end_gap before that of `exit_`
    (straight on, or turning at the junction with the given radius)."""
    hx, hy = w_y / 2, w_x / 2   # half-extent of the junction square along x and y
    sq = {"SE": (hx, -hy), "NE": (hx, hy), "NW": (-hx, hy), "SW": (-hx, -hy)}
    poly, tags = [], []

    def arm_pts(k):
        L = arms[k]
        if k == 0:
            return [(hx + L, -hy), (hx + L, hy)]
        if k == 90:
            return [(hx, hy + L), (-hx, hy + L)]
        if k == 180:
            return [(-hx - L, hy), (-hx - L, -hy)]
        return [(-hx, -hy - L), (hx, -hy - L)]

    order = [("SE", 0), ("NE", 90), ("NW", 180), ("SW", 270)]
    for corner, k in order:
        poly.append(sq[corner])
        tags.append({"kind": "side"})
        if k in arms:
            a, b = arm_pts(k)
            poly += [a, b]
            tags += [{"kind": "end", "blank": end_blank and k == exit_, "arm": k},
                     {"kind": "side"}]
    # The tags are per edge starting at each vertex; fix the sides of the arms' ends.
    plan = Plan(shape)
    plan.set_polygon(poly, tags)
    plan.pieces.append(rect(-hx, -hy, hx, hy))
    for k, L in arms.items():
        if k == 0:
            plan.pieces.append(rect(hx, -hy, hx + L, hy))
        elif k == 90:
            plan.pieces.append(rect(-hx, hy, hx, hy + L))
        elif k == 180:
            plan.pieces.append(rect(-hx - L, -hy, -hx, hy))
        else:
            plan.pieces.append(rect(-hx, -hy - L, hx, -hy))

    def arm_axis(k, dist):
        return heading(k) * dist

    reach = {k: (hx if k in (0, 180) else hy) + L for k, L in arms.items()}
    d_in = -heading(entry)   # travel direction in the entry arm
    side_in = left(d_in) * delta
    start = arm_axis(entry, reach[entry] - start_gap) + side_in
    end = arm_axis(exit_, reach[exit_] - end_gap)
    if (exit_ - entry) % 360 == 180:
        P = np.array([start, end + side_in])
        radii = []
    else:
        d_out = heading(exit_)
        corner = line_intersection(start, d_in, end + left(d_out) * delta, d_out)
        P = np.array([start, corner, end + left(d_out) * delta])
        radii = [radius]
    plan.corner_points = P
    plan.radii = radii
    plan.path, plan.corners = fillet_path(P, radii, ds)
    plan.light_lines = [np.array([arm_axis(k, reach[k] - 0.6), [0.0, 0.0]]) for k in arms]
    plan.centreline = None
    return plan


def room_corridor_plan(shape, room, door_x, door_w, wall_t, corr_w, corr_x0, corr_x1, start,
                       turn2_left, leg_out, end_gap, radii, ds, end_blank):
    """A room [0, Lx] x [0, Ly] with a doorway (door_w wide, centred at door_x) in its wall
    y = Ly, through a wall wall_t thick, onto a corridor y in [Ly + t, Ly + t + corr_w] that
    runs from x = corr_x0 to corr_x1. The path starts in the room at `start` heading along x
    towards door_x, turns towards the doorway, goes through it and turns left or right into
    the corridor, which it follows for leg_out metres; the corridor's end wall is end_gap
    further on."""
    Lx, Ly = room
    y_c0 = Ly + wall_t
    y_c1 = y_c0 + corr_w
    a, b = door_x - door_w / 2, door_x + door_w / 2
    poly = [(0, 0), (Lx, 0), (Lx, Ly), (b, Ly), (b, y_c0), (corr_x1, y_c0), (corr_x1, y_c1),
            (corr_x0, y_c1), (corr_x0, y_c0), (a, y_c0), (a, Ly), (0, Ly)]
    end_right = not turn2_left  # the path leaves along +x (right turn when coming up +y)
    tags = [{"kind": "room"}, {"kind": "room"}, {"kind": "room"}, {"kind": "jamb"},
            {"kind": "side"}, {"kind": "end", "blank": end_blank and end_right},
            {"kind": "side"}, {"kind": "end", "blank": end_blank and not end_right},
            {"kind": "side"}, {"kind": "jamb"}, {"kind": "room"}, {"kind": "room"}]
    plan = Plan(shape)
    plan.set_polygon(poly, tags)
    plan.pieces += [rect(0, 0, Lx, Ly), rect(a, Ly, b, y_c0), rect(corr_x0, y_c0, corr_x1, y_c1)]
    plan.openings.append({"a": np.array([a, Ly]), "b": np.array([b, Ly]),
                          "into": np.array([0.0, 1.0]), "depth": wall_t, "wall_depth": wall_t,
                          "kind": "doorway"})
    y_mid = (y_c0 + y_c1) / 2
    x_end = (corr_x1 - end_gap) if end_right else (corr_x0 + end_gap)
    P = np.array([start, (door_x, start[1]), (door_x, y_mid), (x_end, y_mid)])
    plan.corner_points = P
    plan.radii = list(radii)
    plan.path, plan.corners = fillet_path(P, radii, ds)
    plan.light_rects = [(0, 0, Lx, Ly)]
    plan.light_lines = [np.array([(corr_x0 + 0.6, y_mid), (corr_x1 - 0.6, y_mid)])]
    plan.rooms = [(0, 0, Lx, Ly)]
    plan.centreline = None
    return plan


def room_loop_plan(shape, room, loop, start_x, corners, closed, gap, radii, ds, clockwise):
    """A room [0, Lx] x [0, Ly]; the path goes round the rectangle loop = (x0, y0, x1, y1)
    (counter-clockwise, or clockwise mirrored in y), starting at x = start_x on its first side:
    with 4 corners it ends where it started (closed) or gap before; with 3 it ends on the last
    side, gap after... before its last corner would be."""
    Lx, Ly = room
    x0, y0, x1, y1 = loop
    S = np.array([start_x, y0])
    P = [S, (x1, y0), (x1, y1), (x0, y1)]
    if corners == 4:
        P.append((x0, y0))
        P.append(S if closed else (start_x - gap, y0))
    else:
        P.append((x0, y0 + gap))
    P = np.array(P, float)
    if clockwise:
        P[:, 1] = Ly - P[:, 1]
    plan = Plan(shape)
    plan.set_polygon(rect(0, 0, Lx, Ly), [{"kind": "room"}] * 4)
    plan.pieces = [rect(0, 0, Lx, Ly)]
    plan.corner_points = P
    plan.radii = list(radii)
    plan.path, plan.corners = fillet_path(P, radii, ds)
    plan.closed = bool(corners == 4 and closed)
    plan.light_rects = [(0, 0, Lx, Ly)]
    plan.rooms = [(0, 0, Lx, Ly)]
    lo_y, hi_y = (Ly - y1, Ly - y0) if clockwise else (y0, y1)
    plan.island = (x0, lo_y, x1, hi_y)   # the loop's inside
    plan.centreline = None
    return plan


# --- Walkers ----------------------------------------------------------------------------
# A walker is a kinematic capsule (radius 0.25 m): if it meets the robot, the run records a
# collision. So a walker either keeps WALKER_PATH_CLEARANCE_M from the whole path at all times
# (walking alongside it, or standing), or crosses the path while the robot cannot be near:
# by time t the robot (at most REPEAT_MAX_SPEED_MPS) cannot be further than
# REPEAT_MAX_SPEED_MPS * t + 0.3 m along the path.

WALKER_RADIUS_M = 0.25
WALKER_PATH_CLEARANCE_M = 0.9    # walker centre to the path: 0.25 + 0.33 (chassis) + margin
WALKER_WALL_CLEARANCE_M = 0.4
REPEAT_MAX_SPEED_MPS = 0.08


def _dense(pts, step=0.05):
    pts = np.asarray(pts, float)
    out = [pts[0]]
    for a, b in zip(pts[:-1], pts[1:]):
        n = max(1, int(math.ceil(np.linalg.norm(b - a) / step)))
        out += [a + (b - a) * k / n for k in range(1, n + 1)]
    out = np.array(out)
    return out, arc_lengths(out)


class WalkerPlanner:
    def __init__(self, plan, rng):
        self.plan = plan
        self.rng = rng
        self.dense, self.dense_arc = _dense(plan.path)
        self.length = float(self.dense_arc[-1])
        self.wa, self.wb = plan.walls()
        fa, fb = [], []
        for f in plan.furniture:
            a, b = polyline_segments(f, closed=True)
            fa.append(a)
            fb.append(b)
        self.fa = np.concatenate(fa) if fa else np.zeros((0, 2))
        self.fb = np.concatenate(fb) if fb else np.zeros((0, 2))
        self.walkers = []   # dicts: waypoints, speed_mps, loop, start_time_s, kind

    # geometry --------------------------------------------------------------------------
    def _wall_dist(self, a, b):
        a, b = np.atleast_2d(a), np.atleast_2d(b)
        d = segment_distances(a, b, self.wa, self.wb).min(1)
        if len(self.fa):
            d = np.minimum(d, segment_distances(a, b, self.fa, self.fb).min(1))
        return d

    def _path_dist(self, p, max_arc=None):
        p = np.atleast_2d(p)
        pts = self.dense if max_arc is None else self.dense[self.dense_arc <= max_arc + 1e-9]
        return np.min(np.linalg.norm(p[:, None, :] - pts[None, :, :], axis=2), 1)

    def spot_ok(self, p):
        p = np.atleast_2d(p)
        return bool(points_in_polygon(p, self.plan.polygon)[0] and
                    self._wall_dist(p, p)[0] >= WALKER_WALL_CLEARANCE_M and
                    self._path_dist(p)[0] >= WALKER_PATH_CLEARANCE_M)

    def segment_ok(self, a, b):
        return bool(self._wall_dist(np.atleast_2d(a), np.atleast_2d(b))[0] >=
                    WALKER_WALL_CLEARANCE_M - 0.05)

    def extent(self, p, d, max_d=3.5, step=0.05):
        """How far one can go from p along d inside the free space, clear of furniture."""
        s = 0.0
        while s < max_d:
            q = p + d * (s + step)
            if not points_in_polygon(q[None], self.plan.polygon)[0]:
                break
            if len(self.fa) and segment_distances(q[None], q[None], self.fa, self.fb).min() < 0.02:
                break
            s += step
        return s

    def safe_in_time(self, wps, speed, t0, loop=False):
        """The walk keeps its distance from every place the robot may have reached by then."""
        pts, arc = _dense(wps, 0.05)
        if loop:
            return bool(self._path_dist(pts).min() >= WALKER_PATH_CLEARANCE_M)
        t = t0 + arc / speed
        reach = np.minimum(self.length, 0.3 + REPEAT_MAX_SPEED_MPS * t)
        for p, r in zip(pts[::2], reach[::2]):
            if self._path_dist(p, r)[0] < WALKER_PATH_CLEARANCE_M:
                return False
        return bool(self._path_dist(pts[-1])[0] >= WALKER_PATH_CLEARANCE_M)

    def _other_walkers_ok(self, cand):
        """No two walkers at one place at one time (they would pass through each other)."""
        def pos(w, t):
            pts, arc = _dense(w["waypoints"], 0.05)
            s = (t - w["start_time_s"]) * w["speed_mps"]
            if s <= 0:
                return pts[0]
            if w["loop"]:
                s = s % arc[-1]
            k = int(np.clip(np.searchsorted(arc, s), 0, len(pts) - 1))
            return pts[k]
        for w in self.walkers:
            for t in np.arange(0.0, 900.0, 0.5):
                if np.linalg.norm(pos(w, t) - pos(cand, t)) < 0.7:
                    return False
        return True

    # candidates ------------------------------------------------------------------------
    def crossing_arcs(self, before=3.0):
        """Arc lengths where the path runs straight for `before` metres: a person crossing
        there is seen ahead for a while."""
        out = []
        for s0, s1 in straight_runs(self.plan.path, 1.0):
            lo = max(s0 + before, 4.5, 0.25 * self.length)
            hi = min(s1 - 0.3, self.length - 1.0)
            if hi > lo:
                out.append((lo, hi))
        return out

    def crossing(self, s_c, angle_deg=0.0, see_ahead=None, speed=None):
        p, t = point_at(self.plan.path, s_c)
        a = math.radians(angle_deg)
        n = left(t)
        d = np.array([math.cos(a) * n[0] - math.sin(a) * n[1],
                      math.sin(a) * n[0] + math.cos(a) * n[1]])
        ea = self.extent(p, d) - WALKER_WALL_CLEARANCE_M - 0.05
        eb = self.extent(p, -d) - WALKER_WALL_CLEARANCE_M - 0.05
        if self.rng.random() < 0.5:
            d, ea, eb = -d, eb, ea
        if max(ea, eb) < WALKER_PATH_CLEARANCE_M + 0.1 or min(ea, eb) < 0.3:
            return None
        if ea < eb:
            d, ea, eb = -d, eb, ea
        da, db = min(ea, 2.5), min(eb, 2.5)
        A, B = p + d * da, p - d * db
        speed = speed or float(self.rng.uniform(0.7, 1.2))
        see_ahead = see_ahead or float(self.rng.uniform(2.5, 4.0))
        t_cross = (s_c - see_ahead) / REPEAT_MAX_SPEED_MPS
        t0 = t_cross - da / speed
        if t0 < 5.0:
            return None
        if db >= WALKER_PATH_CLEARANCE_M + 0.1 and self.spot_ok(B):
            wps, kind = [A, B], "crossing"          # from one side to the other
        else:
            wps, kind = [A, B, A], "crossing and back"  # nowhere to stay on the far side
        if not (self.spot_ok(A) and self.segment_ok(A, B)):
            return None
        w = dict(kind=kind, waypoints=wps, speed_mps=round(speed, 2), loop=False,
                 start_time_s=round(t0, 1), arc_m=s_c)
        if not self.safe_in_time(w["waypoints"], w["speed_mps"], w["start_time_s"]):
            return None
        return w

    def alongside(self):
        """A walker alongside the path (towards the robot or overtaking it), always at least
        WALKER_PATH_CLEARANCE_M from it: needs a wide corridor."""
        path = self.plan.path
        side = 1.0 if self.rng.random() < 0.5 else -1.0
        for sgn in (side, -side):
            pts = []
            ok = True
            offs = float(self.rng.uniform(0.95, 1.25))
            for s in np.arange(0.3, self.length - 0.2, 0.5):
                p, t = point_at(path, s)
                q = p + left(t) * sgn * offs
                if not self.spot_ok(q):
                    ok = False
                    break
                pts.append(q)
            if not ok or len(pts) < 6:
                continue
            # Keep the corners of the polyline only (and its ends).
            wps = [pts[0]]
            for k in range(1, len(pts) - 1):
                d1, d2 = unit(pts[k] - pts[k - 1]), unit(pts[k + 1] - pts[k])
                if abs(cross2(d1, d2)) > 0.02:
                    wps.append(pts[k])
            wps.append(pts[-1])
            if not all(self.segment_ok(a, b) for a, b in zip(wps[:-1], wps[1:])):
                continue
            towards = self.rng.random() < 0.6
            if towards:
                wps = wps[::-1]
            w = dict(kind="towards" if towards else "overtaking",
                     waypoints=[np.round(p, 3) for p in wps],
                     speed_mps=round(float(self.rng.uniform(0.6, 1.1)), 2), loop=False,
                     start_time_s=round(float(self.rng.uniform(15, 120)), 1), arc_m=0.0)
            if self.safe_in_time(w["waypoints"], w["speed_mps"], w["start_time_s"], loop=True):
                return w
        return None

    def pair_walk(self, tries=200):
        """Between two places off the path (untaken arms of a junction, the far side of a
        room), timed to pass in front of the robot before it gets there."""
        plan, rng = self.plan, self.rng
        spots = []
        for q in plan.pieces:
            lo, hi = q.min(0), q.max(0)
            xs = np.arange(lo[0] + 0.2, hi[0], 0.4)
            ys = np.arange(lo[1] + 0.2, hi[1], 0.4)
            for x in xs:
                for y in ys:
                    p = np.array([x, y])
                    if self.spot_ok(p):
                        spots.append(p)
        if len(spots) < 2:
            return None
        spots = np.array(spots)
        for _ in range(tries):
            i, j = rng.choice(len(spots), 2, replace=False)
            A, B = spots[i], spots[j]
            L = float(np.linalg.norm(B - A))
            if not 2.0 <= L <= 7.0 or not self.segment_ok(A, B):
                continue
            mids, _ = _dense([A, B], 0.1)
            dist = np.linalg.norm(mids[:, None, :] - self.dense[None, :, :], axis=2)
            k = np.unravel_index(np.argmin(dist), dist.shape)
            if dist[k] > 2.5:
                continue   # out of sight most of the time
            s_near = float(self.dense_arc[k[1]])
            speed = float(rng.uniform(0.7, 1.2))
            t0 = (s_near - float(rng.uniform(2.5, 4.0))) / REPEAT_MAX_SPEED_MPS - \
                float(np.linalg.norm(mids[k[0]] - A)) / speed
            if t0 < 5.0:
                continue
            w = dict(kind="walk", waypoints=[A, B], speed_mps=round(speed, 2), loop=False,
                     start_time_s=round(t0, 1), arc_m=s_near)
            if self.safe_in_time(w["waypoints"], w["speed_mps"], w["start_time_s"]):
                return w
        return None

    def seen_standing_m(self, p, after_arc):
        """How many metres of the path from after_arc on see the point p (a walker standing
        there once its walk is done): within the camera's field of view (+-32 deg), nearer
        than 5 m, and not behind a wall."""
        p = np.asarray(p, float)
        sel = self.dense_arc >= after_arc
        pts, arc = self.dense[sel][::2], self.dense_arc[sel][::2]
        if len(pts) < 2:
            return 0.0
        tang = np.gradient(pts, axis=0)
        tang /= np.maximum(np.linalg.norm(tang, axis=1), 1e-9)[:, None]
        d = p[None, :] - pts
        dist = np.linalg.norm(d, axis=1)
        cosang = np.sum(d * tang, 1) / np.maximum(dist, 1e-9)
        cand = (dist < 5.0) & (cosang > math.cos(math.radians(32)))
        if not cand.any():
            return 0.0
        idx = np.nonzero(cand)[0]
        blocked = segment_distances(pts[idx], np.repeat(p[None, :], len(idx), 0), self.wa,
                                    self.wb).min(1) < 1e-9
        seen = np.zeros(len(pts), bool)
        seen[idx[~blocked]] = True
        return float(np.sum(seen[:-1] * np.diff(arc)))

    def add(self, w):
        if w is None or not self._other_walkers_ok(w):
            return False
        rest = w["waypoints"][-1]
        if not w["loop"] and self.seen_standing_m(rest, w["arc_m"]) > 1.5:
            return False   # it would stand in view of the robot for metres
        w["waypoints"] = [np.round(np.asarray(p, float), 3) for p in w["waypoints"]]
        self.walkers.append(w)
        return True


def niche_pair(plan, rng, s_c, width, depth):
    """Open doorways with a small room behind them on both walls, facing each other at the
    path's arc length s_c (for a person to cross from one to the other). Returns how many
    fitted (a wall with another corridor behind it takes none)."""
    p, t = point_at(plan.path, s_c)
    added = 0
    for sgn in (1.0, -1.0):
        d = left(t) * sgn
        wa, wb = plan.walls()
        best = None
        for i, (a, b) in enumerate(zip(wa, wb)):
            e = b - a
            m = np.array([[d[0], -e[0]], [d[1], -e[1]]])
            if abs(np.linalg.det(m)) < 1e-9:
                continue
            u, v = np.linalg.solve(m, a - p)
            if u > 0 and 0 <= v <= 1 and (best is None or u < best[0]):
                best = (u, i, v * np.linalg.norm(e), np.linalg.norm(e))
        if best is None:
            continue
        _, i, s, L = best
        if plan.edge_tags[i]["kind"] != "side" or s - width / 2 < 0.4 or s + width / 2 > L - 0.4:
            continue
        if plan.add_niche(i, s - width / 2, s + width / 2, depth) is not None:
            added += 1
    return added


# --- Lighting estimate ------------------------------------------------------------------

def default_lights(plan, height):
    """minav's default lighting for a world without lights (engine/world/world_loader.cpp,
    default_ceiling_lights): point lights on a grid of about 3 m over the bounding box, at 95 %
    of its height, giving 0.6 of full white on the floor right below."""
    lo, hi = plan.polygon.min(0), plan.polygon.max(0)
    ex, ey = hi - lo
    z = height - 0.05 * max(height, 1.0)
    nx = max(1, math.floor(ex / 3.0 + 0.5))
    ny = max(1, math.floor(ey / 3.0 + 0.5))
    return [dict(type="point", position=(lo[0] + (i + 0.5) * ex / nx, lo[1] + (j + 0.5) * ey / ny,
                                         z), intensity=0.6 * z * z)
            for i in range(nx) for j in range(ny)]


def wall_saturation(plan, lights, albedo, ambient=0.25, heights=(0.3, 0.7, 1.1, 1.5, 1.9)):
    """The fraction of the walls (sampled every 0.25 m, at heights the camera sees) that the
    renderer's diffuse model (engine/render/shaders.cpp: ambient + I cos / d^2, spot cones)
    would draw at full white, for walls of this albedo (0..1, their bright parts)."""
    pts, nrm = [], []
    for i in range(len(plan.polygon)):
        a, b = plan.edge(i)
        L = float(np.linalg.norm(b - a))
        e = (b - a) / L
        n = left(e)
        for s in np.arange(0.125, L, 0.25):
            for z in heights:
                pts.append((a[0] + e[0] * s, a[1] + e[1] * s, z))
                nrm.append((n[0], n[1], 0.0))
    if not pts:
        return 0.0
    P, N = np.array(pts), np.array(nrm)
    E = np.full(len(P), ambient)
    for l in lights:
        d = np.asarray(l["position"], float)[None, :] - P
        d2 = np.maximum(np.sum(d * d, 1), 1e-4)
        lv = d / np.sqrt(d2)[:, None]
        k = np.maximum(np.sum(N * lv, 1), 0.0) / d2
        if l["type"] == "spot":
            c = np.sum(-lv * np.asarray(l.get("direction", (0, 0, -1)), float)[None, :], 1)
            co, ci = math.cos(math.radians(l["outer"])), math.cos(math.radians(l["inner"]))
            t = np.clip((c - co) / max(ci - co, 1e-6), 0, 1)
            k *= t * t * (3 - 2 * t)
        E += k * l["intensity"]
    return float(np.mean(E * albedo >= 1.0))
