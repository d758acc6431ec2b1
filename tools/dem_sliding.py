#!/usr/bin/python3
"""Sliding-block check and plot for cases/verification/sliding_block.toml.

usage: dem_sliding.py DEM.h5 [--check] [--plot OUT.png] [--tol 0.02]

The caisson's horizontal displacement x(t) (/caisson/position) on its base (the seabed wall, or
the rigid mound's walls) against the rigid-block model
m x'' = P(t) - R sign(x'), sticking while |P| <= R, with R = mu W, W = m |g|, the force P(t)
of the case's force history (REFERENCES 4.3; Newmark 1965). The model is integrated with a fine
step; for a rectangular or a symmetric triangular pulse the closed form is printed beside it:
  rectangle P0, tau:     S = (P0 - R) P0 tau^2 / (2 m R)
  triangle Pmax, tau:    A = Pmax/m, r = R/Pmax, q = 1 - r
                         q <= sqrt2 - 1: S = (1 + sqrt2)^2 q^3 A tau^2 / 12
                         else S = A tau^2 [((1 + q)^3 - 2)/24 + (q^2 + 2q - 1)^2 / (32 r)]
Measured: the permanent displacement at the end minus the one just before the pulse (the
settling). --check exits 1 when it is off by more than --tol (relative) from the model.
"""
import math
import sys
import tomllib

import h5py
import numpy as np

from case_checks import arguments, figure, save


def closed_form(hist, m, R):
    t = [r[0] for r in hist]
    P = [r[1] for r in hist]
    if len(hist) == 4 and t[0] == t[1] and t[2] == t[3] and P[0] == P[3] == 0 and P[1] == P[2]:
        P0, tau = P[1], t[2] - t[0]
        return 'rectangle', (P0 - R) * P0 * tau ** 2 / (2 * m * R) if P0 > R else 0.0
    if len(hist) == 3 and P[0] == P[2] == 0 and abs((t[1] - t[0]) - (t[2] - t[1])) < 1e-12:
        Pm, tau = P[1], t[2] - t[0]
        A, r = Pm / m, R / Pm
        q = 1 - r
        if q <= 0:
            return 'triangle', 0.0
        if q <= math.sqrt(2) - 1:
            return 'triangle', (1 + math.sqrt(2)) ** 2 * q ** 3 * A * tau ** 2 / 12
        return 'triangle', A * tau ** 2 * (((1 + q) ** 3 - 2) / 24 + (q * q + 2 * q - 1) ** 2 / (32 * r))
    return None, None


def rigid_block(hist, m, R, t_end, dt=1e-5):
    t_h = np.array([r[0] for r in hist])
    P_h = np.array([r[1] for r in hist])

    def P(t):
        if t < t_h[0] or t > t_h[-1]:
            return 0.0
        k = np.searchsorted(t_h, t, side='right')
        if k >= len(t_h):
            return P_h[-1]
        w = (t - t_h[k - 1]) / (t_h[k] - t_h[k - 1])
        return (1 - w) * P_h[k - 1] + w * P_h[k]

    ts = np.arange(t_h[0], t_end, dt)
    x, v, xs = 0.0, 0.0, []
    for t in ts:
        p = P(t + 0.5 * dt)
        if v == 0.0 and abs(p) <= R:
            a = 0.0
        else:
            a = (p - R * math.copysign(1.0, v if v != 0 else p)) / m
        v_new = v + a * dt
        if v != 0 and v_new * v < 0:  # friction stops it within the step
            v_new = 0.0
        x += 0.5 * (v + v_new) * dt
        v = v_new
        xs.append(x)
    return ts + dt, np.array(xs)


def main():
    a = arguments(__doc__, 0.02)
    with h5py.File(a.file, 'r') as f:
        case = tomllib.loads(f.attrs['case'])
        t = f['/caisson/time'][:]
        x = f['/caisson/position'][:, 0]
    dem = case['dem']
    body = next(b for b in dem['body'] if b.get('role') == 'caisson')
    hist = body['force_history']
    m = body['mass']
    g = -dem.get('gravity', [0, -9.81])[1]
    mound = dem.get('mound', {})
    base = mound.get('material', 'wall') if mound.get('model') == 'rigid' else 'wall'
    mu = next((p.get('friction', 0.5) for p in dem.get('pair', [])
               if {p['a'], p['b']} == {body.get('material', 'caisson'), base}), 0.5)
    R = mu * m * g
    x_before = np.interp(hist[0][0], t, x)
    S_dem = x[-1] - x_before
    tm, xm = rigid_block(hist, m, R, t[-1])
    S_model = xm[-1]
    kind, S_closed = closed_form(hist, m, R)
    err = S_dem / S_model - 1
    ok = abs(err) <= a.tol
    extra = f', closed form ({kind}) {S_closed:.5f} m' if kind else ''
    print(f'sliding distance: DEM {S_dem:.5f} m, rigid block {S_model:.5f} m{extra}; DEM {err:+.2e}  '
          f'{"ok" if ok else "OFF"}')
    if a.plot:
        fig, ax = figure()
        ax.plot(t, 1e3 * (x - x_before), label='DEM caisson')
        ax.plot(tm, 1e3 * xm, 'k:', label='rigid block (Newmark)')
        save(fig, ax, a.plot, 't (s)', 'sliding distance (mm)', f'Caisson under a {kind or "force"} pulse: R = {R:.0f} N')
    if a.check and not ok:
        sys.exit(1)


if __name__ == '__main__':
    main()
