#!/usr/bin/python3
"""A piston wave maker's far-field height against Biesel's transfer function, one point per run.

usage: piston_biesel.py FLUME.h5 [FLUME.h5 ...] [--out biesel.png]

Each file is a run of a piston case (cases/verification/piston.toml with
--set flume.wave.period=T and run.end_time past the window below): its stroke S, period T and
depth h from the case text the file holds. The incident first harmonic is split from all the
file's gauges (Mansard & Funke 1980, tools/waves_analysis.py) over the six periods after the
ramped front has passed the last gauge at the group velocity, t0 = T + x_last / c_g + T/2, as
tests/flume/test_piston.cpp takes it. Biesel (REFERENCES.md 2.2; Dean & Dalrymple ch. 6):
H / S = 4 sinh^2(kh) / (sinh 2kh + 2kh). Prints kh, H/S, Biesel's and the error; --out draws
H/S against kh over Biesel's curve. Exit 2 on bad input (no piston case, a record too short).
"""
import argparse
import math
import os
import sys
import tomllib

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import waves_analysis as wa  # noqa: E402


def fail(message):
    print(f'piston_biesel.py: error: {message}', file=sys.stderr)
    sys.exit(2)


def biesel(kh):
    return 4 * np.sinh(kh) ** 2 / (np.sinh(2 * kh) + 2 * kh)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('files', nargs='+')
    ap.add_argument('--out')
    a = ap.parse_args()
    rows = []
    for name in a.files:
        if not os.path.exists(name):
            fail(f'{name}: no such file')
        with h5py.File(name, 'r') as f:
            try:
                case = tomllib.loads(f.attrs['case'])
                wave = case['flume']['wave']
                S, T, h = float(wave['stroke']), float(wave['period']), float(wave['depth'])
            except (KeyError, tomllib.TOMLDecodeError, TypeError, ValueError):
                fail(f'{name}: not a piston run (flume.wave.stroke, period and depth in its case text)')
            t, eta, x = f['/probes/time'][:], f['/probes/eta'][:], f['/probes/x'][:]
        k = wa.wavenumber(2 * math.pi / T, h)
        c = 2 * math.pi / T / k
        cg = 0.5 * c * (1 + 2 * k * h / math.sinh(2 * k * h))
        t0 = T + x.max() / cg + 0.5 * T
        t1 = t0 + 6 * T
        if t[-1] < t1 - 1e-6:
            fail(f'{name}: the record ends at {t[-1]:.3f} s, before the window {t0:.3f}-{t1:.3f} s')
        try:
            r = wa.reflection(t, eta, x, T, h, window=(t0, t1))
        except ValueError as e:
            fail(f'{name}: {e}')
        kh = k * h
        rows.append((kh, r.Hi / S, float(biesel(kh)), r.Kr))
    rows.sort()
    print('| kh | H/S | Biesel | error | Kr |\n|---|---|---|---|---|')
    for kh, hs, b, kr in rows:
        print(f'| {kh:.2f} | {hs:.4f} | {b:.4f} | {100 * (hs / b - 1):+.2f} % | {kr:.3f} |')
    if a.out:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        kk = np.linspace(0.05, max(3.5, max(r[0] for r in rows) * 1.1), 300)
        ax.plot(kk, biesel(kk), 'k-', lw=1, label='Biesel: 4 sinh$^2$kh / (sinh 2kh + 2kh)')
        ax.plot([r[0] for r in rows], [r[1] for r in rows], 'o', color='C0', label='flume (incident, split)')
        for kh, hs, b, _ in rows:
            ax.annotate(f'{100 * (hs / b - 1):+.1f} %', (kh, hs), textcoords='offset points', xytext=(4, -12),
                        fontsize=7)
        ax.set_xlabel('kh')
        ax.set_ylabel('H / S')
        ax.set_ylim(0, 2.1)
        wa.finish_figure(fig, ax, 'Piston wave maker against Biesel', a.out, 'upper left')


if __name__ == '__main__':
    main()
