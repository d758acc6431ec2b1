#!/usr/bin/python3
"""Standing-wave force and pressure on a vertical wall against Sainflou (and Goda beside it).

Reads /interface of a flume.h5 (the caisson's front panels, n = -x), takes the force on the front
over whole wave periods of a window (default: the last 8 periods), and compares
- the largest and smallest total horizontal force (wave + hydrostatic, per metre) with Sainflou's
  force under the crest and under the trough at the wall (REFERENCES.md 3.4: Sainflou 1928 as in
  USACE ACES, parametric in the still-water level y0 of a particle line), and
- the pressure profile at the crest instant with Sainflou's crest profile (RMS over the wetted
  panels, relative to rho g H),
and prints Goda's design wave force (REFERENCES.md 3.1, a plain vertical wall on a flat bed,
beta = 0, H_D = H: an envelope, not a prediction) beside them.

  tools/wall_pressure.py flume.h5 --height 0.06 --period 1.5 --depth 0.4 [--window T0 T1]
                         [--plot out.png] [--check 0.15]

--check fails (exit 1) when the crest or trough force or the profile misses Sainflou by more than
the fraction given.
"""
import argparse
import sys

import h5py
import numpy as np

from waves_analysis import wavenumber

G = 9.81


def sainflou(H, L, d, rho, sign=+1, n=2001):
    """Sainflou's pressure along the wall: (elevation above the bed, gauge pressure), and the
    force (total, integrated over the wetted wall). sign +1: crest at the wall, -1: trough."""
    k = 2 * np.pi / L
    y0 = np.linspace(-d, 0.0, n)  # still-water level of the particle lines (0 at SWL)
    Hs = sign * H
    yc = y0 + Hs * np.sinh(k * (d + y0)) / np.sinh(k * d) \
        + np.pi * H * (H / L) * np.sinh(k * (d + y0)) * np.cosh(k * (d + y0)) / np.sinh(k * d) ** 2
    p = rho * G * (-y0 - Hs * np.sinh(k * y0) / (np.sinh(k * d) * np.cosh(k * d)))
    y = yc + d
    force = float(np.trapz(p, y))
    return y, p, force


def goda(H, L, h, d, hp, hc, hb, B, rho):
    """Goda's design pressures (REFERENCES.md 3.1, beta = 0, lambda = 1): h depth in front of the
    mound, d above the berm, hp (h') to the caisson's base, hc its crest above SWL, hb the depth
    5 H_1/3 seaward, B its width. Returns p1, p3, p4, pu, the horizontal force P and the uplift U."""
    kh = 2 * np.pi * h / L
    a1 = 0.6 + 0.5 * (2 * kh / np.sinh(2 * kh)) ** 2
    a2 = min((hb - d) / (3 * hb) * (H / d) ** 2, 2 * d / H)
    a3 = 1 - hp / h * (1 - 1 / np.cosh(kh))
    eta = 0.75 * 2 * H
    p1 = (a1 + a2) * rho * G * H
    p3 = a3 * p1
    p4 = p1 * (1 - hc / eta) if eta > hc else 0.0
    hcs = min(eta, hc)
    pu = a1 * a3 * rho * G * H
    return p1, p3, p4, pu, 0.5 * (p1 + p3) * hp + 0.5 * (p1 + p4) * hcs, 0.5 * pu * B


def goda_plain_wall(H, L, h, hc, rho):
    """Goda's wave force on a plain vertical wall standing on the bed (d = h' = h_b = h)."""
    p1, p3, _, _, P, _ = goda(H, L, h, h, h, hc, h, 0.0, rho)
    return P, p1, p3


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("h5")
    ap.add_argument("--height", type=float, required=True)
    ap.add_argument("--period", type=float, required=True)
    ap.add_argument("--depth", type=float, required=True)
    ap.add_argument("--bed", type=float, default=0.0, help="bed level at the wall (m)")
    ap.add_argument("--rho", type=float, default=1000.0)
    ap.add_argument("--window", type=float, nargs=2)
    ap.add_argument("--plot")
    ap.add_argument("--check", type=float)
    a = ap.parse_args()
    H, T, d, rho = a.height, a.period, a.depth, a.rho
    L = 2 * np.pi / wavenumber(2 * np.pi / T, d)
    with h5py.File(a.h5, "r") as f:
        P = f["/interface/panels"][:]
        t = f["/interface/time"][:]
        p = f["/interface/pressure"][:]
    front = P[:, 2] < 0
    yf, lf = P[front, 1] - a.bed, P[front, 4]
    order = np.argsort(yf)
    yf, lf = yf[order], lf[order]
    pf = p[:, front][:, order]
    # the air's weight on the front at rest (gauge p = 0 at the open top), taken off: Sainflou's
    # pressure is zero above the surface
    still = rho * G * np.clip(d - yf, 0, None)
    air0 = float(np.sum((pf[0] - still) * lf))
    Fx = pf @ lf - air0
    t1 = a.window[1] if a.window else t[-1]
    t0 = a.window[0] if a.window else t1 - 8 * T
    w = (t >= t0) & (t <= t1)
    k_max = np.flatnonzero(w)[np.argmax(Fx[w])]
    k_min = np.flatnonzero(w)[np.argmin(Fx[w])]
    # the largest and smallest force of every period, averaged
    n_per = int(round((t1 - t0) / T))
    peaks, troughs = [], []
    for m in range(n_per):
        s = (t >= t0 + m * T) & (t < t0 + (m + 1) * T)
        if s.any():
            peaks.append(Fx[s].max())
            troughs.append(Fx[s].min())
    F_crest, F_trough = float(np.mean(peaks)), float(np.mean(troughs))
    ys_c, ps_c, Fs_c = sainflou(H, L, d, rho, +1)
    ys_t, ps_t, Fs_t = sainflou(H, L, d, rho, -1)
    hc = float(P[:, 1].max() - a.bed - d) if (P[:, 3] > 0).any() else 2 * H
    Fg, p1, p3 = goda_plain_wall(H, L, d, hc, rho)
    hydro = 0.5 * rho * G * d * d
    # profile at the crest instant against Sainflou's crest profile, over the wetted panels
    wet = yf < np.interp(0.0, ps_c[::-1], ys_c[::-1])
    prof = np.interp(yf[wet], ys_c, ps_c)
    rms = float(np.sqrt(np.mean((pf[k_max][wet] - prof) ** 2)) / (rho * G * H))
    e_c, e_t = F_crest / Fs_c - 1, F_trough / Fs_t - 1
    print(f"L {L:.4f} m (linear), H {H} m, T {T} s, d {d} m; window {t0:.2f}-{t1:.2f} s ({len(peaks)} periods)")
    print(f"total force under the crest : flume {F_crest:8.2f} N/m (spread {np.ptp(peaks):.2f}), Sainflou {Fs_c:8.2f} ({100 * e_c:+.2f} %)")
    print(f"total force under the trough: flume {F_trough:8.2f} N/m (spread {np.ptp(troughs):.2f}), Sainflou {Fs_t:8.2f} ({100 * e_t:+.2f} %)")
    print(f"wave force (total - rho g d^2 / 2 = {hydro:.2f}): flume {F_crest - hydro:.2f} / {F_trough - hydro:.2f}, "
          f"Sainflou {Fs_c - hydro:.2f} / {Fs_t - hydro:.2f}, Goda (design, H_D = H) {Fg:.2f} N/m (p1 {p1:.1f}, p3 {p3:.1f} Pa)")
    print(f"pressure profile at the crest instant t = {t[k_max]:.3f} s: RMS {100 * rms:.2f} % of rho g H against Sainflou")
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
        ax1.plot(t, Fx, "b-", lw=1, label="flume (front panels)")
        ax1.axhline(Fs_c, color="r", ls="--", label="Sainflou crest / trough")
        ax1.axhline(Fs_t, color="r", ls="--")
        ax1.axhline(hydro + Fg, color="g", ls=":", label="hydrostatic + Goda (design)")
        ax1.axhline(hydro, color="k", lw=0.5)
        ax1.axvspan(t0, t1, color="0.9")
        ax1.set_xlabel("t (s)")
        ax1.set_ylabel("Fx (N/m)")
        ax1.legend(fontsize=8, loc="lower left")
        ax1.set_title("horizontal force on the wall")
        ax2.plot(pf[k_max], yf, "bo", ms=3, label=f"flume, crest (t {t[k_max]:.2f} s)")
        ax2.plot(pf[k_min], yf, "co", ms=3, label=f"flume, trough (t {t[k_min]:.2f} s)")
        ax2.plot(ps_c, ys_c, "r-", label="Sainflou crest")
        ax2.plot(ps_t, ys_t, "m-", label="Sainflou trough")
        ax2.set_xlabel("p (Pa)")
        ax2.set_ylabel("height above the bed (m)")
        ax2.set_ylim(0, d + 3 * H)
        ax2.legend(fontsize=7)
        ax2.set_title("pressure on the wall")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"wrote {a.plot}")
    if a.check is not None:
        bad = [n for n, e in (("crest force", e_c), ("trough force", e_t), ("profile", rms)) if abs(e) > a.check]
        if bad:
            print(f"FAIL: {', '.join(bad)} beyond {a.check}", file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
