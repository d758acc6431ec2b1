#!/usr/bin/python3
"""Two flume runs of one moving caisson, with and without re-cuts (flume.caisson.recut): the panel
force against each other, the re-cuts, the volume budget and the state.

- Force: Fx, Fy and the moment of /interface/force, the re-cut run interpolated to the other's
  times, over the window (default the last 4 periods): the RMS of the difference over the RMS of
  the small-displacement run's (Fx, Fy taken about their means), and the difference of the means.
- Re-cuts: the number (the summary's `recuts`) and the offsets /interface/offset reached.
- Budget: the summary's volume_budget_residual of both runs; NaN anywhere in the force: failure.

  tools/recut_compare.py RECUT.h5 FIXED.h5 [--window T0 T1] [--check-force 0.1] [--check-budget 1e-12]
                         [--min-recuts N]
"""
import argparse
import sys

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("recut")
    ap.add_argument("fixed")
    ap.add_argument("--window", type=float, nargs=2)
    ap.add_argument("--period", type=float, default=2.0)
    ap.add_argument("--check-force", type=float, help="largest RMS difference of Fx relative to the fixed run's")
    ap.add_argument("--check-budget", type=float, help="largest |volume budget residual| of the re-cut run")
    ap.add_argument("--min-recuts", type=int, default=0)
    a = ap.parse_args()
    fr, ff = h5py.File(a.recut, "r"), h5py.File(a.fixed, "r")
    tr, Fr = fr["/interface/time"][:], fr["/interface/force"][:]
    tf, Ff = ff["/interface/time"][:], ff["/interface/force"][:]
    t1 = min(tr[-1], tf[-1])
    t0, t1 = a.window if a.window else (t1 - 4 * a.period, t1)
    m = (tf >= t0) & (tf <= t1)
    ok = True
    if not (np.isfinite(Fr).all() and np.isfinite(Ff).all()):
        print("FAIL: a force is not finite")
        ok = False
    rel = []
    for k, name in enumerate(("Fx", "Fy", "M")):
        f = Ff[m, k]
        g = np.interp(tf[m], tr, Fr[:, k])
        ref = np.sqrt(np.mean((f - f.mean()) ** 2))
        d = np.sqrt(np.mean((g - f) ** 2))
        rel.append(d / ref if ref > 0 else 0.0)
        print(f"{name}: RMS difference {d:.4g} ({rel[-1]:.3%} of the small-displacement run's RMS {ref:.4g}), "
              f"means {g.mean():.6g} / {f.mean():.6g}, amplitudes {np.ptp(g) / 2:.5g} / {np.ptp(f) / 2:.5g}")
    off = fr["/interface/offset"][:] if "offset" in fr["/interface"] else np.zeros((len(tr), 2))
    recuts = int(fr["/diagnostics"].attrs.get("recuts", 0))
    br = float(fr["/diagnostics"].attrs["volume_budget_residual"])
    bf = float(ff["/diagnostics"].attrs["volume_budget_residual"])
    print(f"re-cuts {recuts}, offsets x {off[:, 0].min():+.4g} .. {off[:, 0].max():+.4g} m, "
          f"y {off[:, 1].min():+.4g} .. {off[:, 1].max():+.4g} m; window {t0:g}-{t1:g} s")
    print(f"volume budget residual: re-cut run {br:.2e}, small-displacement run {bf:.2e}")
    if recuts < a.min_recuts:
        print(f"FAIL: {recuts} re-cuts, fewer than {a.min_recuts}")
        ok = False
    if a.check_force is not None and rel[0] > a.check_force:
        print(f"FAIL: Fx differs by {rel[0]:.3%}, above {a.check_force:.1%}")
        ok = False
    if a.check_budget is not None and not abs(br) <= a.check_budget:
        print(f"FAIL: budget residual {br:.2e} above {a.check_budget:.0e}")
        ok = False
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
