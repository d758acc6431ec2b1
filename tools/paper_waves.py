#!/usr/bin/python3
"""The paper's scene with waves (cases/takayama2004.toml, the flume alone): a picture like
the paper's Fig. 5, the wave force and uplift on the caisson beside Goda's design values, the
overtopping per wave and the water on each side of the caisson.

- Fig. 5-like: the whole flume at the last snapshot (water, the bed, the porous mound, the
  caisson, the damping zone) and the caisson's neighbourhood at the instant of the largest
  shoreward force.
- Force: the largest Fx of every wave period and the uplift (Fy less the still-water buoyancy) at
  that instant, against Goda's P and U for the case's wave and structure (REFERENCES.md 3.1; the
  caisson's h, d, h', hc, B from /interface/panels and the still level; an envelope, not a
  prediction); the bottom panels' wave pressure at that instant against Goda's triangle.
- Overtopping: /diagnostics/overtopping (the water crossing the vertical line through the
  caisson's back above its top, shoreward +) summed per wave period; the water seaward of the
  caisson's front and shoreward of its back from /fields.

  tools/paper_waves.py flume.h5 --height 0.25 --period 2.0 [--still 0.7] [--bed 0.3] [--plot out.png]
"""
import argparse
import math
import sys

import h5py
import numpy as np

from wall_pressure import goda
from waves_analysis import wavenumber

G = 9.81


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("h5")
    ap.add_argument("--height", type=float, default=0.25)
    ap.add_argument("--period", type=float, default=2.0)
    ap.add_argument("--still", type=float, default=0.7)
    ap.add_argument("--bed", type=float, default=0.3, help="bed level in front of the mound (m)")
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--plot")
    a = ap.parse_args()
    H, T, rho = a.height, a.period, a.rho
    with h5py.File(a.h5, "r") as f:
        P = f["/interface/panels"][:]
        ti = f["/interface/time"][:]
        pr = f["/interface/pressure"][:]
        F = f["/interface/force"][:]
        dt = f["/diagnostics/time"][:]
        over = f["/diagnostics/overtopping"][:]
        xf, yf = f["/grid/xf"][:], f["/grid/yf"][:]
        open_ = f["/grid/open"][:]
        por = f["/grid/porosity"][:] if "/grid/porosity" in f else np.ones_like(open_)
        ft = f["/fields/time"][:]
        Fw = f["/fields/F"]
        front_x, back_x = P[P[:, 2] < 0, 0].min(), P[P[:, 2] > 0, 0].max()
        base, top = P[P[:, 3] < 0, 1].min(), P[P[:, 3] > 0, 1].max()
        dx, dy = np.diff(xf), np.diff(yf)
        area = open_ * np.outer(dy, dx)
        xc = 0.5 * (xf[1:] + xf[:-1])
        sea, shore = xc < front_x, xc > back_x
        vol_sea = np.array([float(np.sum(Fw[k][:, sea] * area[:, sea])) for k in range(len(ft))])
        vol_shore = np.array([float(np.sum(Fw[k][:, shore] * area[:, shore])) for k in range(len(ft))])
        k_last = len(ft) - 1
    # the structure as Goda sees it
    h = a.still - a.bed              # depth in front of the mound
    hp = a.still - base              # h': to the caisson's base
    d = hp                           # above the berm (the caisson stands on the crest)
    hc = top - a.still
    B = back_x - front_x
    L = 2 * math.pi / wavenumber(2 * math.pi / T, h)
    p1, p3, p4, pu, Pg, Ug = goda(H, L, h, d, hp, hc, h, B, rho)
    buoy = F[0, 1]  # at rest (t = 0): the still-water uplift less the air on the top
    n_per = int(ti[-1] // T)
    rows = []
    for m in range(n_per):
        s = (ti >= m * T) & (ti < (m + 1) * T)
        if not s.any():
            continue
        k = np.flatnonzero(s)[np.argmax(F[s, 0])]
        o = (dt >= m * T) & (dt < (m + 1) * T)
        rows.append((m, ti[k], F[k, 0], F[k, 1] - buoy, float(np.sum(over[o]))))
    print(f"structure: h {h:.3f} m, d = h' {hp:.3f} m, hc {hc:.3f} m, B {B:.3f} m; L {L:.3f} m at h; Goda (H_D = {H} m): "
          f"P {Pg:.1f} N/m, U {Ug:.1f} N/m (p1 {p1:.0f}, p3 {p3:.0f}, pu {pu:.0f} Pa)")
    print(f"{'wave':>4} {'t (s)':>7} {'Fx max':>8} {'uplift':>8} {'overtop (m^2)':>14}")
    for m, t, fx, up, ov in rows:
        print(f"{m:4d} {t:7.2f} {fx:8.1f} {up:8.1f} {ov:14.5f}")
    late = [r for r in rows if r[1] > ti[-1] - 5 * T]
    if late:
        print(f"last {len(late)} waves: Fx max {np.mean([r[2] for r in late]):.1f} N/m ({np.mean([r[2] for r in late]) / Pg:.2f} P), "
              f"uplift {np.mean([r[3] for r in late]):.1f} N/m ({np.mean([r[3] for r in late]) / Ug:.2f} U), "
              f"overtopping {np.mean([r[4] for r in late]):.4f} m^2 per wave")
    print(f"water seaward of the caisson {vol_sea[0]:.4f} -> {vol_sea[-1]:.4f} m^2, shoreward {vol_shore[0]:.4f} -> "
          f"{vol_shore[-1]:.4f} m^2; overtopping in all {float(np.sum(over)):.4f} m^2")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        with h5py.File(a.h5, "r") as f:
            Fw = f["/fields/F"]
            k_peak = int(np.argmin(np.abs(ft - rows[-1][1]))) if rows else k_last
            last, peak = Fw[k_last][:], Fw[k_peak][:]
        fig = plt.figure(figsize=(12, 9))
        solid = np.where(open_ == 0, 1.0, np.nan)
        stones = np.where((por < 1) & (open_ > 0), 1.0, np.nan)
        ax = fig.add_subplot(3, 1, 1)
        ax.pcolormesh(xf, yf, np.where(open_ > 0, last, np.nan), cmap="Blues", vmin=0, vmax=1.3, shading="flat")
        ax.pcolormesh(xf, yf, solid, cmap="Greys", vmin=0, vmax=1.5, shading="flat")
        ax.pcolormesh(xf, yf, stones, cmap="copper", vmin=0, vmax=2, shading="flat")
        ax.set_title(f"the paper's scene with waves, t = {ft[k_last]:.1f} s (water blue, bed and caisson grey, mound brown)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax = fig.add_subplot(3, 2, 3)
        ix = (xc > front_x - 1.5) & (xc < back_x + 1.5)
        xs = np.r_[xf[:-1][ix], xf[1:][ix][-1]]
        ax.pcolormesh(xs, yf, np.where(open_ > 0, peak, np.nan)[:, ix], cmap="Blues", vmin=0, vmax=1.3, shading="flat")
        ax.pcolormesh(xs, yf, solid[:, ix], cmap="Greys", vmin=0, vmax=1.5, shading="flat")
        ax.pcolormesh(xs, yf, stones[:, ix], cmap="copper", vmin=0, vmax=2, shading="flat")
        ax.set_ylim(a.bed - 0.05, top + 0.5)
        ax.set_title(f"largest shoreward force, t = {ft[k_peak]:.2f} s", fontsize=9)
        ax = fig.add_subplot(3, 2, 4)
        kp = int(np.argmin(np.abs(ti - (rows[-1][1] if rows else ti[-1]))))
        bot = P[:, 3] < 0
        xb = P[bot, 0]
        ax.plot(xb, pr[kp, bot] - pr[0, bot], "bo", ms=3, label="flume: bottom panels, wave pressure")
        ax.plot([front_x, back_x], [pu, 0], "r-", label=f"Goda's uplift triangle (pu {pu:.0f} Pa)")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("p - p_still (Pa)")
        ax.legend(fontsize=7)
        ax = fig.add_subplot(3, 2, 5)
        ax.plot(ti, F[:, 0], "b-", lw=0.7, label="Fx")
        ax.plot(ti, F[:, 1] - buoy, "g-", lw=0.7, label="Fy - buoyancy (uplift)")
        ax.axhline(Pg, color="b", ls="--", lw=0.8, label="Goda P")
        ax.axhline(Ug, color="g", ls="--", lw=0.8, label="Goda U")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("N/m")
        ax.legend(fontsize=7, ncol=2)
        ax = fig.add_subplot(3, 2, 6)
        ax.plot(ft, vol_shore - vol_shore[0], "m-", label="water shoreward of the caisson - start")
        ax.plot(dt, np.cumsum(over), "k-", lw=0.8, label="overtopping, cumulative")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("m^2 per m")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
        print(f"wrote {a.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
