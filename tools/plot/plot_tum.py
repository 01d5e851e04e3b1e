#!/usr/bin/env python3
"""Plots one or more TUM trajectories (t x y z qx qy qz qw) seen from above."""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_tum(path):
    xs, ys = [], []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = line.split()
            if len(fields) != 8:
                sys.exit(f"{path}:{number}: expected 8 numbers 't x y z qx qy qz qw'")
            xs.append(float(fields[1]))
            ys.append(float(fields[2]))
    return xs, ys


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("tum", nargs="+", help="TUM trajectory files")
    parser.add_argument("--out", required=True, help="PNG to write")
    parser.add_argument("--title", default="")
    args = parser.parse_args()

    fig, ax = plt.subplots(figsize=(6, 6))
    for path in args.tum:
        xs, ys = read_tum(path)
        ax.plot(xs, ys, label=path)
        if xs:
            ax.plot(xs[0], ys[0], "o", color="green")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    if args.title:
        ax.set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
