#!/usr/bin/python3
"""Reflection against kh: the Kr of regular-wave runs, one point per flume.h5, one line per label.

usage: reflection_kh.py --depth h --gauges i j [k] [--window t0 t1] --series LABEL FILE.h5 [FILE.h5 ...]
                        [--series LABEL FILE.h5 ...] [--theory LABEL kh:Kr,kh:Kr,...] [--out kr_kh.png]

Each file's period is its case's flume.wave.period (the case text kept in the file's `case`
attribute); kh from linear dispersion at the depth h. Kr from tools/waves_analysis.py's split
(Mansard & Funke with three gauges, Goda & Suzuki with two) over the window. --theory adds
points given as numbers (e.g. a linear theory's values) drawn as open markers. Prints a table;
--out draws Kr (%) against kh. Exit 2 on bad input.
"""
import argparse
import math
import os
import sys
import tomllib

import h5py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import waves_analysis as wa  # noqa: E402


def fail(message):
    print(f'reflection_kh.py: error: {message}', file=sys.stderr)
    sys.exit(2)


def period_of(f, name):
    try:
        case = tomllib.loads(f.attrs['case'])
        return float(case['flume']['wave']['period'])
    except (KeyError, tomllib.TOMLDecodeError, TypeError, ValueError):
        fail(f'{name}: no flume.wave.period in the case text the file holds')


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--depth', type=float, required=True)
    ap.add_argument('--gauges', type=int, nargs='+', required=True)
    ap.add_argument('--window', type=float, nargs=2)
    ap.add_argument('--series', nargs='+', action='append', required=True, metavar='LABEL FILE')
    ap.add_argument('--theory', nargs=2, action='append', default=[], metavar=('LABEL', 'KH:KR,...'))
    ap.add_argument('--out')
    a = ap.parse_args()
    if not 2 <= len(a.gauges) <= 3:
        fail('--gauges takes two or three indices')
    lines = []
    print('| label | file | T s | kh | Hi m | Kr % |\n|---|---|---|---|---|---|')
    for s in a.series:
        if len(s) < 2:
            fail(f'--series {s[0]}: give the label and at least one file')
        points = []
        for name in s[1:]:
            if not os.path.exists(name):
                fail(f'{name}: no such file')
            with h5py.File(name, 'r') as f:
                T = period_of(f, name)
                t, eta, x = f['/probes/time'][:], f['/probes/eta'][:], f['/probes/x'][:]
            if max(a.gauges) >= len(x):
                fail(f'{name}: gauge {max(a.gauges)} not among its {len(x)} probes')
            try:
                r = wa.reflection(t, eta[:, a.gauges], x[a.gauges], T, a.depth, window=a.window)
            except ValueError as e:
                fail(f'{name}: {e}')
            kh = wa.wavenumber(2 * math.pi / T, a.depth) * a.depth
            points.append((kh, 100 * r.Kr))
            print(f'| {s[0]} | {os.path.basename(name)} | {T:.4g} | {kh:.3f} | {r.Hi:.5f} | {100 * r.Kr:.2f} |')
        lines.append((s[0], sorted(points)))
    theory = []
    for label, text in a.theory:
        try:
            pts = sorted((float(p.split(':')[0]), float(p.split(':')[1])) for p in text.split(','))
        except (ValueError, IndexError):
            fail(f'--theory {label}: give kh:Kr pairs separated by commas, Kr in %')
        theory.append((label, pts))
    if a.out:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for k, (label, pts) in enumerate(lines):
            ax.plot([p[0] for p in pts], [p[1] for p in pts], 'o-', color=f'C{k}', label=label)
        for k, (label, pts) in enumerate(theory):
            ax.plot([p[0] for p in pts], [p[1] for p in pts], 's--', mfc='none', color=f'C{k + len(lines)}',
                    label=label)
        ax.axhline(5.0, color='0.6', lw=0.8, ls=':')
        ax.set_xlabel('kh')
        ax.set_ylabel('Kr (%)')
        ax.set_ylim(bottom=0)
        wa.finish_figure(fig, ax, 'Reflection against kh', a.out)


if __name__ == '__main__':
    main()
