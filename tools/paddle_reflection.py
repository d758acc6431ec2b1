#!/usr/bin/python3
"""A wave maker's reflection against kh, from a released hump: one line per flume.h5.

usage: paddle_reflection.py --depth h --gauges i j k --end t1 --series LABEL FILE.h5 [--series ...]
                            [--theory LABEL kh:R,kh:R,...] [--half-width 0.04] [--out R_kh.png]

The run releases a packet that passes the gauges left-going, meets the wave maker and comes back
right-going, all before t1 (test flume_paddle_reflection). tools/waves_analysis.py's
transient_split splits each frequency bin of the gauges' records over 0-t1 into the two
directions; the reflection at a kh is sqrt(right-going energy / left-going energy) over the bins
within half-width (Hz) of that kh's frequency (energy_ratio). Prints a table at kh 0.5, 0.75, 0.96,
1.25, 1.5, 1.75, 2, 2.5; --out draws R (%) against kh from 0.4 to 2.6. --theory adds points given
as numbers (open markers). Exit 2 on bad input.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import waves_analysis as wa  # noqa: E402

TABLE_KH = (0.5, 0.75, 0.96, 1.25, 1.5, 1.75, 2.0, 2.5)


def fail(message):
    print(f'paddle_reflection.py: error: {message}', file=sys.stderr)
    sys.exit(2)


def frequency(kh, h):
    return math.sqrt(wa.G * kh / h * math.tanh(kh)) / (2 * math.pi)


def reflection_of(t, eta, x, depth, t1, half_width=0.04):
    """R(kh), as a function of kh, of the records eta (nt, ng) at gauges x over 0-t1."""
    fr, Zi, Zr = wa.transient_split(t, eta, x, depth, t1)
    return lambda kh: wa.energy_ratio(fr, Zi, Zr, frequency(kh, depth), half_width)


def reflection(name, a):
    """R(kh) of one file, as a function of kh."""
    try:
        t, eta, x = wa.gauge_records(name)
    except ValueError as e:
        fail(str(e))
    if max(a.gauges) >= eta.shape[1]:
        fail(f'{name}: gauge index {max(a.gauges)} out of range (the file has {eta.shape[1]} gauges)')
    if t[-1] < a.end:
        fail(f'{name}: the record ends at {t[-1]:g} s, before --end {a.end:g} s')
    return reflection_of(t, eta[:, a.gauges], x[a.gauges], a.depth, a.end, a.half_width)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--depth', type=float, required=True)
    ap.add_argument('--gauges', type=int, nargs='+', required=True)
    ap.add_argument('--end', type=float, required=True)
    ap.add_argument('--series', nargs=2, action='append', required=True, metavar=('LABEL', 'FILE'))
    ap.add_argument('--theory', nargs=2, action='append', default=[], metavar=('LABEL', 'KH:R,...'))
    ap.add_argument('--half-width', type=float, default=0.04)
    ap.add_argument('--out')
    a = ap.parse_args()
    if not 2 <= len(a.gauges) <= 3:
        fail('--gauges takes two or three indices')
    if not (a.depth > 0 and a.end > 0 and a.half_width > 0):
        fail('--depth, --end and --half-width must be > 0')
    curves = []
    print('| label | ' + ' | '.join(f'kh {kh:g}' for kh in TABLE_KH) + ' |')
    print('|---|' + '---|' * len(TABLE_KH))
    for label, name in a.series:
        R = reflection(name, a)
        print(f'| {label} | ' + ' | '.join(f'{100 * R(kh):.2f} %' for kh in TABLE_KH) + ' |')
        kh = np.arange(0.4, 2.6001, 0.025)
        curves.append((label, kh, [100 * R(k) for k in kh]))
    theory = []
    for label, text in a.theory:
        try:
            pts = [tuple(float(v) for v in p.split(':')) for p in text.split(',')]
        except ValueError:
            fail(f'--theory {label}: give kh:R,kh:R,... (R in %)')
        theory.append((label, pts))
    if a.out:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 4.2))
        for label, kh, r in curves:
            ax.plot(kh, r, label=label)
        for label, pts in theory:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], 'o', mfc='none', label=label)
        ax.axvspan(0.5, 2.0, color='0.9', zorder=0)
        ax.set_xlabel('kh')
        ax.set_ylabel('reflection (%)')
        ax.set_yscale('log')
        wa.finish_figure(fig, ax, "A wave maker's reflection against kh (released hump)", a.out)


if __name__ == '__main__':
    main()
