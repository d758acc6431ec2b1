#!/usr/bin/python3
"""Write a flume.h5 /interface record (DESIGN.md section 4) for DEM replay tests, and optionally a
coupled run's folder (flume.h5, coupling.h5 with /windows, run.h5 with external links).

usage: make_interface.py OUT_DIR --rect X0 Y0 B H [--dx 0.02] [--dy 0.02] [--edges 0 1 2 3]
         (--hydrostatic FRONT_LEVEL BACK_LEVEL [--rho 1000 --g 9.81] --times T0 T1 ... |
          --front T:P ...)  [--windows DT:SUBSTEPS ...] [--shift DX DY]

Panels: the rectangle's outline counter-clockwise from its top-left corner (edges 0 front, 1
bottom, 2 back, 3 top), each edge cut into round(length / dx or dy) equal panels along it; the
outward normal of the edge e is (e_y, -e_x) / |e|. This is written here independently of the
DEM's own cutting (dem/panels.cpp), so a test compares the two.
--hydrostatic: gauge pressure rho g (level - y) below each face's level (front, back), zero
above; on the bottom linear in x between the two base pressures (a seepage profile), the same at
every time of --times. --front T:P: a pressure P (Pa) on the front panels only, at each time T
(linear in between for the DEM). --windows: also coupling.h5 (/windows/time = the ends of the
windows, dt, substeps) and run.h5 linking /interface and /windows; the record's rows are then
the windows' (the --front times must be the windows' ends). --shift moves the panels (a file
that does not match).
"""
import argparse
import math
import os

import h5py
import numpy as np


def panels(x0, y0, B, H, dx, dy, edges):
    px = [x0, x0, x0 + B, x0 + B]
    py = [y0 + H, y0, y0, y0 + H]
    out = []
    for e in edges:
        ax, ay, bx, by = px[e], py[e], px[(e + 1) % 4], py[(e + 1) % 4]
        ex, ey = bx - ax, by - ay
        L = math.hypot(ex, ey)
        n = max(1, round(L / (dx if abs(ex) >= abs(ey) else dy)))
        for k in range(n):
            s = (k + 0.5) / n
            out.append([ax + s * ex, ay + s * ey, ey / L, -ex / L, L / n])
    return np.array(out)


def main():
    p = argparse.ArgumentParser()
    p.add_argument('out')
    p.add_argument('--rect', nargs=4, type=float, required=True)
    p.add_argument('--dx', type=float, default=0.02)
    p.add_argument('--dy', type=float, default=0.02)
    p.add_argument('--edges', nargs='+', type=int, default=[0, 1, 2, 3])
    p.add_argument('--hydrostatic', nargs=2, type=float)
    p.add_argument('--rho', type=float, default=1000.0)
    p.add_argument('--g', type=float, default=9.81)
    p.add_argument('--times', nargs='+', type=float)
    p.add_argument('--front', nargs='+')
    p.add_argument('--windows', nargs='+')
    p.add_argument('--shift', nargs=2, type=float, default=[0.0, 0.0])
    a = p.parse_args()
    x0, y0, B, H = a.rect
    P = panels(x0, y0, B, H, a.dx, a.dy, a.edges)
    if a.hydrostatic:
        h1, h2 = a.hydrostatic
        t = np.array(a.times)
        row = np.zeros(len(P))
        for i, (x, y, nx, ny, L) in enumerate(P):
            if nx < -0.5:
                row[i] = a.rho * a.g * max(h1 - y, 0.0)
            elif nx > 0.5:
                row[i] = a.rho * a.g * max(h2 - y, 0.0)
            elif ny < -0.5:
                w = (x - x0) / B
                row[i] = a.rho * a.g * ((1 - w) * max(h1 - y0, 0.0) + w * max(h2 - y0, 0.0))
        pressure = np.tile(row, (len(t), 1))
    else:
        pairs = [s.split(':') for s in a.front]
        t = np.array([float(u) for u, _ in pairs])
        front = P[:, 2] < -0.5
        pressure = np.array([[float(v) if f else 0.0 for f in front] for _, v in pairs])
    P[:, 0] += a.shift[0]
    P[:, 1] += a.shift[1]
    os.makedirs(a.out, exist_ok=True)
    case = '# synthetic interface record (tests/dem/make_interface.py)\n'
    with h5py.File(os.path.join(a.out, 'flume.h5'), 'w') as f:
        f.attrs['case'] = case
        f.attrs['version'] = 'test'
        f.attrs['created'] = '2026-01-01T00:00:00Z'
        f['/interface/panels'] = P
        f['/interface/time'] = t
        f['/interface/pressure'] = pressure
    if not a.windows:
        return
    dt = np.array([float(w.split(':')[0]) for w in a.windows])
    sub = np.array([int(w.split(':')[1]) for w in a.windows])
    with h5py.File(os.path.join(a.out, 'coupling.h5'), 'w') as f:
        f.attrs['case'] = case
        f['/windows/time'] = np.cumsum(dt)
        f['/windows/dt'] = dt
        f['/windows/substeps'] = sub
    with h5py.File(os.path.join(a.out, 'run.h5'), 'w') as f:
        f.attrs['case'] = case
        f['/flume'] = h5py.ExternalLink('flume.h5', '/')
        f['/coupling'] = h5py.ExternalLink('coupling.h5', '/')
        f['/interface'] = h5py.ExternalLink('flume.h5', '/interface')
        f['/windows'] = h5py.ExternalLink('coupling.h5', '/windows')


if __name__ == '__main__':
    main()
