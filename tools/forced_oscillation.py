#!/usr/bin/python3
"""The caisson's forced oscillation (the paper's 3.2, cases/forced_oscillation.toml): the waves it
radiates from its two faces and the work its walls do.

- Heights: the gauges on each side (three seaward, three shoreward of the caisson) are split into
  the waves running to +x and -x (Mansard & Funke 1980, tools/waves_analysis.py); the radiated wave
  is the one running away from the caisson (-x seaward, +x shoreward). The two heights should
  agree (a symmetric mound and caisson).
- Power: the mean power the walls put into the water, -<F_x u> over whole periods (F_x the panels'
  force on the caisson, u its velocity), against the energy flux the two radiated waves carry
  away, sum E c_g with E = rho g H^2 / 8 (linear theory; what the mound's pores dissipate is the
  difference).
- --plot: the water and the velocity round the caisson at four phases of the motion (like the
  paper's Fig. 6), and the force and the gauges against time.

  tools/forced_oscillation.py flume.h5 --period 2.0 --u-max 0.15 --depth 0.4 [--window T0 T1]
                              [--plot out.png] [--check-heights 0.05] [--check-power-range 0 0.2]
"""
import argparse
import math
import sys

import h5py
import numpy as np

from waves_analysis import reflection, wavenumber

G = 9.81


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("h5")
    ap.add_argument("--period", type=float, default=2.0)
    ap.add_argument("--u-max", type=float, default=0.15)
    ap.add_argument("--depth", type=float, default=0.4)
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--window", type=float, nargs=2)
    ap.add_argument("--plot")
    ap.add_argument("--check-heights", type=float)
    ap.add_argument("--check-power-range", type=float, nargs=2, metavar=("LO", "HI"),
                    help="fail unless LO <= power / flux - 1 <= HI")
    a = ap.parse_args()
    T, h, rho = a.period, a.depth, a.rho
    with h5py.File(a.h5, "r") as f:
        t = f["/probes/time"][:]
        eta = f["/probes/eta"][:]
        x = f["/probes/x"][:]
        ti = f["/interface/time"][:]
        F = f["/interface/force"][:]
        cog = f["/interface/cog"][:]
        xf, yf = f["/grid/xf"][:], f["/grid/yf"][:]
        ft = f["/fields/time"][:]
        fields = f if a.plot else None
        if a.plot:
            Fw = f["/fields/F"]
            U, V = f["/fields/u"], f["/fields/v"]
            open_ = f["/grid/open"][:]
            porosity = f["/grid/porosity"][:] if "/grid/porosity" in f else None
            t_end = float(ft[-1])
            # four phases of the last period: u = 0 rising, u max, u = 0 falling, u min
            phases = [t_end - T + q * T / 4 for q in range(4)]
            snaps = [int(np.argmin(np.abs(ft - tp))) for tp in phases]
            snap = [(ft[k], Fw[k], U[k], V[k]) for k in snaps]
    t1 = a.window[1] if a.window else min(t[-1], ti[-1])
    t0 = a.window[0] if a.window else t1 - 4 * T
    sea, shore = x < cog[0], x > cog[0]
    r_sea = reflection(t, eta[:, sea], x[sea], T, h, window=(t0, t1))
    r_shore = reflection(t, eta[:, shore], x[shore], T, h, window=(t0, t1))
    H_sea, H_shore = r_sea.Hr, r_shore.Hi  # the waves running away from the caisson
    k = wavenumber(2 * math.pi / T, h)
    c = 2 * math.pi / T / k
    cg = 0.5 * c * (1 + 2 * k * h / math.sinh(2 * k * h))
    flux = sum(rho * G * H * H / 8 * cg for H in (H_sea, H_shore))
    u = a.u_max * np.sin(2 * math.pi * ti / T)
    w = (ti >= t0) & (ti <= t1)
    power = -np.trapz(F[w, 0] * u[w], ti[w]) / (ti[w][-1] - ti[w][0])
    dH = H_sea / H_shore - 1
    dP = power / flux - 1
    S = 2 * a.u_max * T / (2 * math.pi)
    print(f"T {T} s, u_max {a.u_max} m/s (stroke {S:.4f} m), h {h} m: L {2 * math.pi / k:.4f} m, kh {k * h:.3f}, "
          f"c_g {cg:.4f} m/s; window {t0:.2f}-{t1:.2f} s")
    print(f"radiated heights: seaward {H_sea:.5f} m (the other way {r_sea.Hi:.5f}), shoreward {H_shore:.5f} m "
          f"(the other way {r_shore.Hr:.5f}): {100 * dH:+.2f} %")
    print(f"power: walls -<F_x u> {power:.4f} W/m, radiated flux {flux:.4f} W/m ({100 * dP:+.2f} %); "
          f"largest |F_x| {np.max(np.abs(F[w, 0])):.2f} N/m")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig = plt.figure(figsize=(11, 8))
        xc, yc = 0.5 * (xf[1:] + xf[:-1]), 0.5 * (yf[1:] + yf[:-1])
        ix = (xc > cog[0] - 1.4) & (xc < cog[0] + 1.4)
        for q, (tq, Fq, Uq, Vq) in enumerate(snap):
            ax = fig.add_subplot(3, 2, q + 1)
            ax.pcolormesh(xf[np.r_[ix, False] | np.r_[False, ix]], yf, np.where(open_ == 0, np.nan, Fq)[:, ix],
                          cmap="Blues", vmin=0, vmax=1.3, shading="flat")
            if porosity is not None:
                ax.contour(xc[ix], yc, porosity[:, ix], levels=[0.99], colors="saddlebrown", linewidths=0.8)
            ax.contourf(xc[ix], yc, (open_ == 0)[:, ix].astype(float), levels=[0.5, 1.5], colors="0.4")
            s = (slice(None, None, 2), np.flatnonzero(ix)[::3])
            Xq, Yq = np.meshgrid(xc, yc)
            m = Fq[s] > 0.5
            ax.quiver(Xq[s][m], Yq[s][m], Uq[s][m], Vq[s][m], scale=2.0, width=0.003)
            ax.set_ylim(0, 0.6)
            ua = a.u_max * math.sin(2 * math.pi * tq / T)
            ax.set_title(f"t = {tq:.2f} s, caisson u = {ua:+.3f} m/s", fontsize=9)
            ax.set_aspect("equal")
        ax = fig.add_subplot(3, 2, 5)
        ax.plot(ti, F[:, 0], "b-", lw=0.8, label="F_x on the caisson (N/m)")
        ax.plot(ti, 1000 * u, "r-", lw=0.8, label="1000 u (m/s)")
        ax.axvspan(t0, t1, color="0.9")
        ax.set_xlabel("t (s)")
        ax.legend(fontsize=7)
        ax = fig.add_subplot(3, 2, 6)
        for g in range(len(x)):
            ax.plot(t, eta[:, g] + (0.0 if x[g] < cog[0] else 0.12), lw=0.6)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("eta (m): seaward, shoreward + 0.12")
        fig.suptitle(f"forced oscillation: H seaward {H_sea * 1e3:.1f} mm, shoreward {H_shore * 1e3:.1f} mm; "
                     f"power {power:.2f} W/m against the radiated flux {flux:.2f} W/m")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=100)
        print(f"wrote {a.plot}")
    bad = []
    if a.check_heights is not None and abs(dH) > a.check_heights:
        bad.append(f"the heights differ by {100 * dH:+.2f} %")
    if a.check_power_range is not None and not a.check_power_range[0] <= dP <= a.check_power_range[1]:
        bad.append(f"the power is the flux {100 * dP:+.2f} %, outside {a.check_power_range}")
    if bad:
        print("FAIL: " + "; ".join(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
