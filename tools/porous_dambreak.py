#!/usr/bin/python3
"""Porous dam break against the measured free-surface profiles (Lin 1998; Liu et al. 1999).

The surface of a column is the water height sum_j F dy (F is the water fraction of the pore space,
so inside the stones too it is the level of the water in the pores); at each measured time the
computed profile is interpolated linearly at the measured x and the RMS of y - y_measured is
printed, with the reservoir level at the left wall and the level downstream of the block.

  tools/porous_dambreak.py flume.h5 DATA.csv [--plot out.png] [--check RMS_MM]

--check fails (exit 1) when the RMS over all measured points of all times exceeds RMS_MM millimetres.
"""
import argparse
import sys

import h5py
import numpy as np


def read_data(path):
    rows = [ln.split(",") for ln in open(path) if ln.strip() and not ln.startswith("#")]
    data = {}
    for r in rows[1:]:
        t, x, y = float(r[0]), float(r[1]), float(r[2])
        data.setdefault(round(t, 6), []).append((x, y))
    return {t: np.array(v) for t, v in data.items() if t > 0}


def surfaces(h5):
    with h5py.File(h5, "r") as f:
        xf = f["/grid/xf"][:]
        yf = f["/grid/yf"][:]
        times = f["/fields/time"][:]
        F = f["/fields/F"][:]
        porosity = f["/grid/porosity"][:] if "/grid/porosity" in f else None
    dy = np.diff(yf)
    xc = 0.5 * (xf[1:] + xf[:-1])
    eta = yf[0] + np.einsum("tji,j->ti", F, dy)
    return xc, times, eta, porosity, xf, yf


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("h5")
    ap.add_argument("data")
    ap.add_argument("--plot")
    ap.add_argument("--check", type=float, help="largest RMS over all points (mm)")
    a = ap.parse_args()
    data = read_data(a.data)
    xc, times, eta, porosity, xf, yf = surfaces(a.h5)
    print(f"{'t (s)':>6} {'points':>6} {'RMS (mm)':>9} {'max (mm)':>9} {'y(0) flume':>11} {'y(0) lab':>9}")
    sq, npts = 0.0, 0
    for t, pts in sorted(data.items()):
        k = int(np.argmin(np.abs(times - t)))
        if abs(times[k] - t) > 1e-6:
            print(f"{t:6.2f}: no snapshot at this time", file=sys.stderr)
            return 2
        y = np.interp(pts[:, 0], xc, eta[k])
        err = y - pts[:, 1]
        sq += float(np.sum(err**2))
        npts += len(err)
        print(f"{t:6.2f} {len(err):6d} {1e3 * np.sqrt(np.mean(err**2)):9.2f} {1e3 * np.max(np.abs(err)):9.2f} "
              f"{eta[k][0]:11.4f} {pts[np.argmin(pts[:, 0]), 1]:9.4f}")
    rms = 1e3 * np.sqrt(sq / npts)
    print(f"all times: RMS {rms:.2f} mm over {npts} points")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        ts = sorted(data)
        fig, axs = plt.subplots(len(ts), 1, figsize=(7, 1.6 * len(ts) + 0.6), sharex=True)
        axs = np.atleast_1d(axs)
        for ax, t in zip(axs, ts):
            k = int(np.argmin(np.abs(times - t)))
            if porosity is not None:
                ax.pcolormesh(xf, yf, np.where(porosity < 1, 1.0, np.nan), cmap="Greys", vmin=0, vmax=3, shading="flat")
            ax.plot(xc, eta[k], "b-", lw=1.2, label="flume")
            ax.plot(data[t][:, 0], data[t][:, 1], "ko", ms=3, label="measured")
            ax.set_ylim(0, max(0.4, float(np.max(eta[0])) * 1.1))
            ax.set_ylabel("y (m)")
            ax.text(0.98, 0.85, f"t = {t:.2f} s", transform=ax.transAxes, ha="right")
        axs[0].legend(loc="upper center", ncol=2, fontsize=8)
        axs[0].set_title(f"porous dam break: RMS {rms:.1f} mm over all times")
        axs[-1].set_xlabel("x (m)")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"wrote {a.plot}")
    if a.check is not None and rms > a.check:
        print(f"FAIL: RMS {rms:.2f} mm above {a.check} mm", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
