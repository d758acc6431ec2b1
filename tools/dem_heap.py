#!/usr/bin/python3
"""Angle of repose of the poured heaps of cases/verification/superquadric_heap.toml.

usage: dem_heap.py STONES.h5 DISCS.h5 [--check] [--plot OUT.png] [--tol 3]

From each file's last /particles snapshot: the top of every particle, y + h(0, 1) with h the
support function of its shape (a superquadric of /particles/shape a, b, n turned by theta:
h = (|a u_x|^m + |b u_y|^m)^(1/m), m = n / (n - 1), u = (sin theta, cos theta); a disc: r). The
surface is the highest top in bins 20 mm wide; the heap is the run of occupied bins around the
highest (particles that rolled away beyond an empty bin are counted, not fitted); each flank is
fitted by a straight line over the bins between 20 % and 80 % of the heap's height; the angle is the
mean of the two flanks' (both printed). --check exits 1 unless the stones' heap stands steeper
than the discs' by more than --tol degrees.
"""
import math
import sys

import h5py
import numpy as np

from case_checks import arguments, figure


def snapshot(path):
    with h5py.File(path, 'r') as f:
        shape = f['/particles/shape'][:]
        state = f['/particles/state'][-1]
        body = f['/particles/body'][:]
    free = body < 0
    return shape[free], state[free]


def tops(shape, state):
    a, b, n = shape[:, 0], shape[:, 1], shape[:, 2]
    th = state[:, 2]
    m = n / (n - 1)
    ux, uy = np.abs(a * np.sin(th)), np.abs(b * np.cos(th))
    return state[:, 1] + (ux ** m + uy ** m) ** (1 / m)


def angle(shape, state, width=0.02):
    """Flank angles (deg) of the heap: the contiguous run of occupied bins around the crest."""
    x, top = state[:, 0], tops(shape, state)
    k = np.floor(x / width).astype(int)
    occupied = {b: top[k == b].max() for b in np.unique(k)}
    crest = max(occupied, key=occupied.get)
    lo = hi = crest
    while lo - 1 in occupied:
        lo -= 1
    while hi + 1 in occupied:
        hi += 1
    bins = np.arange(lo, hi + 1)
    centres, heights = (bins + 0.5) * width, np.array([occupied[b] for b in bins])
    H, xc = heights.max(), (crest + 0.5) * width
    band = (heights > 0.2 * H) & (heights < 0.8 * H)
    sides = []
    for side in (centres < xc, centres > xc):
        sel = band & side
        if sel.sum() < 2:
            sides.append((float('nan'), None))
            continue
        s, c = np.polyfit(centres[sel], heights[sel], 1)
        sides.append((math.degrees(math.atan(abs(s))), (s, c, centres[sel])))
    outside = int(((x < lo * width) | (x > (hi + 1) * width)).sum())
    return sides, H, (centres, heights), (lo * width, (hi + 1) * width), outside


def main():
    import argparse
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('stones')
    ap.add_argument('discs')
    ap.add_argument('--check', action='store_true')
    ap.add_argument('--plot')
    ap.add_argument('--tol', type=float, default=3.0, help='degrees the stones must stand steeper by')
    a = ap.parse_args()
    result = {}
    for name, path in (('stones', a.stones), ('discs', a.discs)):
        shape, state = snapshot(path)
        sides, H, profile, extent, outside = angle(shape, state)
        mean = 0.5 * (sides[0][0] + sides[1][0])
        result[name] = (mean, sides, H, profile, shape, state, extent)
        print(f'{name}: heap height {1000 * H:.1f} mm, {extent[0]:.2f} < x < {extent[1]:.2f} m, angle {mean:.1f} deg '
              f'(left {sides[0][0]:.1f}, right {sides[1][0]:.1f}), {len(state)} particles, {outside} rolled off it')
    diff = result['stones'][0] - result['discs'][0]
    print(f'stones stand {diff:.1f} deg steeper than discs (required > {a.tol:g})')
    if a.plot:
        from matplotlib.patches import Circle, Polygon
        fig, axes = figure((9, 5), rows=2)
        for ax, name in zip(axes, ('stones', 'discs')):
            mean, sides, H, (cx, hx), shape, state, extent = result[name]
            t = np.linspace(0, 2 * np.pi, 60)
            for (aa, bb, nn), (x, y, th) in zip(shape, state):
                if nn == 2 and aa == bb:
                    ax.add_patch(Circle((x, y), aa, fc='0.75', ec='0.3', lw=0.4))
                    continue
                c, s = np.cos(t), np.sin(t)
                px = aa * np.sign(c) * np.abs(c) ** (2 / nn)
                py = bb * np.sign(s) * np.abs(s) ** (2 / nn)
                ax.add_patch(Polygon(np.c_[x + np.cos(th) * px - np.sin(th) * py,
                                           y + np.sin(th) * px + np.cos(th) * py], fc='0.75', ec='0.3', lw=0.4))
            ax.plot(cx, hx, 'b.', ms=3, label='surface (bins of 20 mm)')
            for deg, fit in sides:
                if fit:
                    s, c0, xs = fit
                    ax.plot(xs, s * xs + c0, 'r-', lw=1.5)
            ax.set_aspect('equal')
            span = max(max(abs(r[6][0]), abs(r[6][1])) for r in result.values()) + 0.02
            ax.set_xlim(-span, span)
            ax.set_ylim(-0.01, max(r[2] for r in result.values()) * 1.2)
            ax.set_title(f'{name}: angle of repose {mean:.1f} deg (flanks {sides[0][0]:.1f}, {sides[1][0]:.1f})')
            ax.set_ylabel('y (m)')
        axes[-1].set_xlabel('x (m)')
        fig.tight_layout()
        fig.savefig(a.plot, dpi=120)
    if a.check and not diff > a.tol:
        sys.exit(1)


if __name__ == '__main__':
    main()
