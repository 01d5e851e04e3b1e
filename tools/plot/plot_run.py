#!/usr/bin/env python3
"""Plots one minav run folder (what `minav run` writes) in the style of the paper's Fig. 5-9.

Reads from RUN_DIR:
  teach.tum         taught ground-truth trajectory (TUM: t x y z qx qy qz qw)   required
  repeat.tum        repeat ground-truth trajectory (TUM)
  keyimages.csv     index,frame,t_s,x_m,y_m,yaw_rad,image   (taught pose of each key image)
  walkers.csv       t_s,walker,x_m,y_m                      (walkers' positions during the repeat)
  drift.csv         t_s,travelled_m,along_m,lateral_m       (signed lateral drift, + = left)
  localization.csv  key_image,mi,role                       (role: P, N or empty)
  events.csv        t_s,phase,event,frame,key_p,key_n,key_nn,mi_p,mi_n,mi_nn,detail
  metrics.json      scenario, passed, lateral_drift_m, thresholds, ...
Writes to RUN_DIR (or --out):
  trajectory.png      taught path red with * at key images, repeat blue, start green dot,
                      walkers' paths dashed
  lateral_drift.png   lateral drift vs distance travelled, with the pass thresholds, the
                      key-image switches and the repeat's faults (events.csv) shaded
  localization_mi.png MI of the first repeat image with every key image, I_P and I_N highlighted
A figure whose inputs are missing is skipped with a note on stderr; a malformed file is an error
(exit code 2) naming the file and line.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


class InputError(Exception):
    pass


def read_tum(path):
    """Returns (t, x, y) lists of a TUM trajectory."""
    ts, xs, ys = [], [], []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = line.split()
            if len(fields) != 8:
                raise InputError(f"{path}:{number}: expected 8 numbers 't x y z qx qy qz qw'")
            try:
                ts.append(float(fields[0]))
                xs.append(float(fields[1]))
                ys.append(float(fields[2]))
            except ValueError:
                raise InputError(f"{path}:{number}: expected numbers, got '{line}'") from None
    return ts, xs, ys


def read_csv(path, required):
    """Reads a CSV with a header; returns a list of dicts. Checks the required columns."""
    with open(path, encoding="utf-8", newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in required if c not in (reader.fieldnames or [])]
        if missing:
            raise InputError(f"{path}:1: missing column(s) {', '.join(missing)} "
                             f"(expected {','.join(required)})")
        return list(reader)


def number(row, key, path, line):
    text = row.get(key, "")
    if text == "":
        return None
    try:
        return float(text)
    except ValueError:
        raise InputError(f"{path}:{line}: column {key}: expected a number, got '{text}'") from None


def optional(run_dir, name):
    path = os.path.join(run_dir, name)
    return path if os.path.isfile(path) else None


def note(message):
    print(f"plot_run: {message}", file=sys.stderr)


def load_metrics(run_dir):
    path = optional(run_dir, "metrics.json")
    if not path:
        return {}
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise InputError(f"{path}:{e.lineno}:{e.colno}: {e.msg}") from None


def title_of(metrics, what):
    name = metrics.get("scenario", "")
    if not name:
        return what
    verdict = ""
    if "passed" in metrics:
        verdict = " - passed" if metrics["passed"] else " - FAILED"
    return f"{name}: {what}{verdict}"


def plot_trajectory(run_dir, out_dir, metrics):
    teach_path = optional(run_dir, "teach.tum")
    if not teach_path:
        raise InputError(f"{os.path.join(run_dir, 'teach.tum')}: missing (the taught trajectory)")
    _, tx, ty = read_tum(teach_path)
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot(tx, ty, "-", color="red", linewidth=1.5, label="taught path")

    keys = optional(run_dir, "keyimages.csv")
    if keys:
        rows = read_csv(keys, ["index", "x_m", "y_m"])
        kx = [number(r, "x_m", keys, i + 2) for i, r in enumerate(rows)]
        ky = [number(r, "y_m", keys, i + 2) for i, r in enumerate(rows)]
        ax.plot(kx, ky, "*", color="red", markersize=10, linestyle="none",
                label=f"key images ({len(rows)})")
    else:
        note("no keyimages.csv: key images not marked")

    walkers = optional(run_dir, "walkers.csv")
    if walkers:
        paths = {}
        for i, r in enumerate(read_csv(walkers, ["t_s", "walker", "x_m", "y_m"])):
            paths.setdefault(r["walker"], []).append(
                (number(r, "x_m", walkers, i + 2), number(r, "y_m", walkers, i + 2)))
        for k, (walker, points) in enumerate(sorted(paths.items(), key=lambda p: int(p[0]))):
            ax.plot([p[0] for p in points], [p[1] for p in points], "--", color="0.45",
                    linewidth=1.0, label="walkers' paths" if k == 0 else None)

    repeat_path = optional(run_dir, "repeat.tum")
    if repeat_path:
        _, rx, ry = read_tum(repeat_path)
        if rx:
            ax.plot(rx, ry, "-", color="blue", linewidth=1.2, label="repeat path")
            ax.plot(rx[0], ry[0], "o", color="green", markersize=8, label="start")
    else:
        note("no repeat.tum: repeat path not drawn")

    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="best")
    ax.set_title(title_of(metrics, "trajectories"))
    fig.tight_layout()
    out = os.path.join(out_dir, "trajectory.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def switch_times(run_dir):
    events = optional(run_dir, "events.csv")
    if not events:
        return []
    times = []
    for i, r in enumerate(read_csv(events, ["t_s", "phase", "event"])):
        if r["phase"] == "repeat" and r["event"] == "switch":
            times.append(number(r, "t_s", events, i + 2))
    return times


# Shading and legend colour of each fault type on lateral_drift.png.
FAULT_COLORS = {
    "blackout": "0.25",
    "frame_drop": "tab:purple",
    "occlusion": "tab:brown",
    "lights_off": "tab:olive",
    "slip": "tab:cyan",
    "wheel_torque": "tab:green",
    "kidnap": "magenta",
}


def fault_intervals(run_dir):
    """The repeat's faults from events.csv: (type, t_start, t_end) intervals (t_end None while
    the fault lasted to the end of the data) and (type, t) instants (kidnaps).

    A fault line's detail starts with its type and its edge: "<type> start...", "<type> end...",
    "blackout (frozen) start", "slip enter: <wheel> wheel ...", "slip leave: <wheel> wheel ...",
    "kidnap: ..." or "kidnap blocked: ...". Starts and ends pair in order per type (per wheel for
    slip): faults of one type do not overlap.
    """
    events = optional(run_dir, "events.csv")
    if not events:
        return [], []
    intervals, instants, open_at = [], [], {}
    for i, r in enumerate(read_csv(events, ["t_s", "phase", "event", "detail"])):
        if r["phase"] != "repeat" or r["event"] != "fault":
            continue
        t = number(r, "t_s", events, i + 2)
        words = r["detail"].replace(":", " ").split()
        if not words:
            continue
        kind = words[0]
        rest = [w for w in words[1:] if w != "(frozen)"]
        edge = rest[0] if rest else ""
        if kind == "kidnap":
            instants.append((kind, t))
            continue
        key = (kind, rest[1]) if kind == "slip" and len(rest) > 1 else (kind,)
        if edge in ("start", "enter"):
            open_at.setdefault(key, t)
        elif edge in ("end", "leave") and key in open_at:
            intervals.append((kind, open_at.pop(key), t))
    for key, t in open_at.items():
        intervals.append((key[0], t, None))
    return intervals, instants


def interpolate(x, xs, ys):
    if not xs:
        return None
    if x <= xs[0]:
        return ys[0]
    for i in range(1, len(xs)):
        if x <= xs[i]:
            span = xs[i] - xs[i - 1]
            f = 0.0 if span <= 0 else (x - xs[i - 1]) / span
            return ys[i - 1] + f * (ys[i] - ys[i - 1])
    return ys[-1]


def plot_drift(run_dir, out_dir, metrics):
    drift = optional(run_dir, "drift.csv")
    if not drift:
        note("no drift.csv: lateral_drift.png skipped")
        return None
    rows = read_csv(drift, ["t_s", "travelled_m", "lateral_m"])
    t = [number(r, "t_s", drift, i + 2) for i, r in enumerate(rows)]
    s = [number(r, "travelled_m", drift, i + 2) for i, r in enumerate(rows)]
    d = [100.0 * number(r, "lateral_m", drift, i + 2) for i, r in enumerate(rows)]
    fig, ax = plt.subplots(figsize=(8, 4.6))
    for k, ts in enumerate(switch_times(run_dir)):
        at = interpolate(ts, t, s)
        if at is not None:
            ax.axvline(at, color="0.75", linewidth=0.8, zorder=0,
                       label="key-image switch" if k == 0 else None)
    # Each fault's interval shaded (a kidnap as a line), one legend entry per fault type.
    intervals, instants = fault_intervals(run_dir)
    labelled = set()
    for kind, t0, t1 in intervals:
        a = interpolate(t0, t, s)
        b = interpolate(t1 if t1 is not None else (t[-1] if t else t0), t, s)
        if a is None or b is None:
            continue
        ax.axvspan(a, max(b, a), color=FAULT_COLORS.get(kind, "0.5"), alpha=0.18, linewidth=0,
                   zorder=0, label=None if kind in labelled else f"fault: {kind}")
        labelled.add(kind)
    for kind, ti in instants:
        at = interpolate(ti, t, s)
        if at is None:
            continue
        ax.axvline(at, color=FAULT_COLORS.get(kind, "0.5"), linestyle="-.", linewidth=1.2,
                   zorder=1, label=None if kind in labelled else f"fault: {kind}")
        labelled.add(kind)
    ax.axhline(0.0, color="0.3", linewidth=0.8)
    ax.plot(s, d, "-", color="blue", linewidth=1.2, label="lateral drift (+ = left)")
    thresholds = metrics.get("thresholds", {})
    if "max_lateral_drift_m" in thresholds:
        m = 100.0 * thresholds["max_lateral_drift_m"]
        ax.axhline(m, color="red", linestyle="--", linewidth=1.0, label=f"max allowed ±{m:.1f} cm")
        ax.axhline(-m, color="red", linestyle="--", linewidth=1.0)
    if "rms_lateral_drift_m" in thresholds:
        r = 100.0 * thresholds["rms_lateral_drift_m"]
        ax.axhline(r, color="orange", linestyle=":", linewidth=1.2, label=f"rms allowed {r:.1f} cm")
        ax.axhline(-r, color="orange", linestyle=":", linewidth=1.2)
    limit = max([abs(v) for v in d] + [100.0 * thresholds.get("max_lateral_drift_m", 0.0), 1.0])
    ax.set_ylim(-1.3 * limit, 1.3 * limit)
    title = title_of(metrics, "lateral drift from the taught path")
    stats = metrics.get("lateral_drift_m", {})
    parts = [f"{k} {100.0 * stats[k]:.1f}" for k in ("max", "rms", "mean", "p95", "final")
             if isinstance(stats.get(k), (int, float))]
    if parts:
        title += "\n" + ", ".join(parts) + " cm"
    ax.set_xlabel("distance travelled [m]")
    ax.set_ylabel("lateral drift [cm]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=4,
              frameon=False)
    ax.set_title(title, fontsize="medium")
    fig.tight_layout()
    out = os.path.join(out_dir, "lateral_drift.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def chosen_from_events(run_dir):
    events = optional(run_dir, "events.csv")
    if not events:
        return None, None
    for i, r in enumerate(read_csv(events, ["event", "key_p", "key_n"])):
        if r["event"] == "localized":
            p = number(r, "key_p", events, i + 2)
            n = number(r, "key_n", events, i + 2)
            return (None if p is None else int(p)), (None if n is None else int(n))
    return None, None


def plot_localization(run_dir, out_dir, metrics):
    loc = optional(run_dir, "localization.csv")
    if not loc:
        note("no localization.csv: localization_mi.png skipped")
        return None
    rows = read_csv(loc, ["key_image", "mi"])
    keys = [int(number(r, "key_image", loc, i + 2)) for i, r in enumerate(rows)]
    mi = [number(r, "mi", loc, i + 2) for i, r in enumerate(rows)]
    p = next((k for k, r in zip(keys, rows) if r.get("role") == "P"), None)
    n = next((k for k, r in zip(keys, rows) if r.get("role") == "N"), None)
    if p is None and n is None:
        p, n = chosen_from_events(run_dir)
    colors = ["orange" if k == p else "red" if k == n else "0.6" for k in keys]
    fig, ax = plt.subplots(figsize=(max(5, 0.25 * len(keys) + 2), 4))
    ax.bar(keys, mi, color=colors, edgecolor="0.3", linewidth=0.5)
    handles = [plt.Rectangle((0, 0), 1, 1, color="0.6", label="key image")]
    if p is not None:
        handles.append(plt.Rectangle((0, 0), 1, 1, color="orange", label=f"$I_P$ = key image {p}"))
    if n is not None:
        handles.append(plt.Rectangle((0, 0), 1, 1, color="red", label=f"$I_N$ = key image {n}"))
    ax.legend(handles=handles, fontsize="small")
    ax.set_xlabel("key image")
    ax.set_ylabel("mutual information with the first image")
    if len(keys) <= 40:
        ax.set_xticks(keys)
    ax.grid(True, axis="y", alpha=0.3)
    ax.set_title(title_of(metrics, "initial localization"))
    fig.tight_layout()
    out = os.path.join(out_dir, "localization_mi.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dir", help="run folder written by `minav run`")
    parser.add_argument("--out", help="folder for the PNGs (default: RUN_DIR)")
    args = parser.parse_args()
    out_dir = args.out or args.run_dir
    try:
        if not os.path.isdir(args.run_dir):
            raise InputError(f"{args.run_dir}: not a folder")
        os.makedirs(out_dir, exist_ok=True)
        metrics = load_metrics(args.run_dir)
        written = [plot_trajectory(args.run_dir, out_dir, metrics),
                   plot_drift(args.run_dir, out_dir, metrics),
                   plot_localization(args.run_dir, out_dir, metrics)]
    except InputError as e:
        print(f"plot_run: error: {e}", file=sys.stderr)
        return 2
    for path in written:
        if path:
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
