#!/usr/bin/python3
"""Draw a packed mound (the last /particles snapshot of a dem.h5 from `dem pack` or `dem run`):
superquadric outlines (|x|/a)^n + (|y|/b)^n = 1 turned by theta, fixed stones grey, free stones
tan, the profile of [dem.mound] from the file's case text when it holds one, and the porosity of
/pack when present.

    tools/dem_mound.py pack.h5 [--png mound.png] [--xlim X0 X1]
"""
import argparse
import re

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402


def outline(a, b, n, theta, x, y, m=48):
    t = np.linspace(0, 2 * np.pi, m, endpoint=False)
    c, s = np.cos(t), np.sin(t)
    u = a * np.sign(c) * np.abs(c) ** (2 / n)
    v = b * np.sign(s) * np.abs(s) ** (2 / n)
    ct, st = np.cos(theta), np.sin(theta)
    return np.column_stack([x + ct * u - st * v, y + st * u + ct * v])


def mound_profile(case_text):
    """[dem.mound] keys from the case text stored in the file (defaults as dem/schema.cpp)."""
    keys = dict(base_level=0.3, crest_level=0.4, crest_x0=34.4, crest_width=1.2, front_slope=3.0, back_slope=3.0)
    block = re.search(r"^\[dem\.mound\]\s*$(.*?)(?=^\[)", case_text + "\n[", re.M | re.S)
    if block:
        for k in keys:
            m = re.search(rf"^\s*{k}\s*=\s*([-+0-9.eE]+)", block.group(1), re.M)
            if m:
                keys[k] = float(m.group(1))
    h = keys["crest_level"] - keys["base_level"]
    x0, x1 = keys["crest_x0"], keys["crest_x0"] + keys["crest_width"]
    xs = [x0 - keys["front_slope"] * h, x0, x1, x1 + keys["back_slope"] * h]
    ys = [keys["base_level"], keys["crest_level"], keys["crest_level"], keys["base_level"]]
    return xs, ys


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("file")
    ap.add_argument("--png", default=None)
    ap.add_argument("--xlim", nargs=2, type=float, default=None)
    a = ap.parse_args()
    with h5py.File(a.file, "r") as f:
        shape = f["/particles/shape"][:]
        state = f["/particles/state"][-1]
        body = f["/particles/body"][:]
        flags = f["/restart/flags"][:] if "/restart/flags" in f else np.zeros(len(shape))
        porosity = float(f["/pack/porosity"][()]) if "/pack/porosity" in f else None
        case = f.attrs.get("case", "")
        if isinstance(case, bytes):
            case = case.decode()
        if not case:
            for k in f.attrs:
                v = f.attrs[k]
                if isinstance(v, (str, bytes)) and "[dem" in (v.decode() if isinstance(v, bytes) else v):
                    case = v.decode() if isinstance(v, bytes) else v
    polys, colours = [], []
    for i in range(len(shape)):
        if body[i] >= 0:
            continue
        polys.append(outline(shape[i, 0], shape[i, 1], shape[i, 2], state[i, 2], state[i, 0], state[i, 1]))
        colours.append("0.6" if int(flags[i]) & 1 else "tan")
    fig, ax = plt.subplots(figsize=(12, 3.2))
    ax.add_collection(PolyCollection(polys, facecolors=colours, edgecolors="k", linewidths=0.3))
    title = f"{a.file}: {len(polys)} stones ({int(sum(1 for c in colours if c != 'tan'))} fixed)"
    if porosity is not None:
        title += f", 2-D area porosity {porosity:.3f}"
    if case:
        xs, ys = mound_profile(case)
        ax.plot(xs, ys, "b-", lw=1, label="profile [dem.mound]")
        ax.legend(loc="lower center", fontsize=8)
    ax.set_title(title)
    ax.set_aspect("equal")
    ax.autoscale_view()
    if a.xlim:
        ax.set_xlim(*a.xlim)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.tight_layout()
    png = a.png or re.sub(r"\.h5$", "", a.file) + "_mound.png"
    fig.savefig(png, dpi=150)
    print(png)


if __name__ == "__main__":
    main()
