#!/usr/bin/python3
"""Dam-break surge front from flume.h5 files against Martin & Moyce (1952), n^2 = 2.

usage: flume_dambreak.py FLUME.h5 [FLUME.h5 ...] [--out dambreak_front.png] [--csv front.csv] [--peers]

Front (as in the comparisons with interFoam and Gerris): in the bottom cell row of /fields/F, the
run of cells with F >= 0.5 that starts at the left wall; the front is the 0.5 crossing
interpolated linearly between the centre of its last cell and the next one. Z = x / a against
T = t sqrt(2 g / a), a = 0.146 m. Metric: at the Martin & Moyce points with T >= 0.8 and Z <= 3.5,
e = (Z_sim(T - s) - Z_MM(T)) / Z_MM(T); RMS over the points, raw (s = 0) and at the best s in
[0, 0.4]. --peers adds the interFoam and Gerris curves stored in cases/verification/data/.
"""
import argparse
import csv
import math
import os

import h5py
import numpy as np

A, G = 0.146, 9.81
HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'cases', 'verification', 'data')


def rows(path):
    return [r for r in csv.DictReader(l for l in open(path) if not l.startswith('#'))]


def front_series(h5):
    with h5py.File(h5, 'r') as f:
        xf = f['/grid/xf'][:]
        t = f['/fields/time'][:]
        F = f['/fields/F'][:, 0, :]
    xc = 0.5 * (xf[1:] + xf[:-1])
    T, Z = [], []
    for k in range(len(t)):
        al = F[k]
        i = -1
        while i + 1 < len(al) and al[i + 1] >= 0.5:
            i += 1
        if i < 0:
            x = 0.0
        elif i == len(al) - 1:
            x = xf[-1] - xf[0]
        else:
            x = xc[i] + (xc[i + 1] - xc[i]) * (al[i] - 0.5) / (al[i] - al[i + 1]) - xf[0]
        T.append(t[k] * math.sqrt(2 * G / A))
        Z.append(x / A)
    return np.array(T), np.array(Z), round(A / (xf[1] - xf[0]))


def rms(T, Z, ref, s):
    e = [(np.interp(Tm - s, T, Z) - Zm) / Zm for Tm, Zm in ref]
    return math.sqrt(sum(x * x for x in e) / len(e))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('files', nargs='+')
    ap.add_argument('--out', default='dambreak_front.png')
    ap.add_argument('--csv')
    ap.add_argument('--peers', action='store_true')
    a = ap.parse_args()
    mm = rows(os.path.join(DATA, 'martin_moyce_1952_n2_2.csv'))
    ref = [(float(r['T']), float(r['Z'])) for r in mm if float(r['T']) >= 0.8 and float(r['Z']) <= 3.5]
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 5))
    for series, mk in (('mm1', 'o'), ('mm2', 's')):
        pts = [(float(r['T']), float(r['Z'])) for r in mm if r['series'] == series and float(r['Z']) <= 6.4]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], mk, mfc='none', color='k',
                label='Martin & Moyce 1952, a = %s in' % ('1.125' if series == 'mm1' else '2.25'))
    out = []
    if a.peers:
        for code, ls in (('openfoam', ':'), ('gerris', '-.')):
            for n in (20, 40):
                p = os.path.join(DATA, 'dambreak_front_%s_N%d.csv' % (code, n))
                if not os.path.exists(p):
                    continue
                r = rows(p)
                T = np.array([float(x['T']) for x in r]); Z = np.array([float(x['Z_lead']) for x in r])
                name = {'openfoam': 'interFoam', 'gerris': 'Gerris'}[code]
                ax.plot(T, Z, ls, lw=1, color='tab:gray' if n == 20 else 'k', label='%s a/%d' % (name, n))
                best = min((rms(T, Z, ref, s), s) for s in np.arange(0, 0.4001, 0.005))
                out.append((name, n, rms(T, Z, ref, 0.0), best[1], best[0]))
    for h5 in a.files:
        T, Z, n = front_series(h5)
        ax.plot(T, Z, '-', lw=1.6, label='flume a/%d' % n)
        best = min((rms(T, Z, ref, s), s) for s in np.arange(0, 0.4001, 0.005))
        out.append(('flume', n, rms(T, Z, ref, 0.0), best[1], best[0]))
        if a.csv:
            with open(a.csv if len(a.files) == 1 else a.csv.replace('.csv', '_N%d.csv' % n), 'w') as o:
                o.write('t_s,T,Z_lead\n')
                for Ti, Zi in zip(T, Z):
                    o.write('%.4f,%.4f,%.4f\n' % (Ti / math.sqrt(2 * G / A), Ti, Zi))
    ax.set_xlabel('T = t sqrt(2g/a)')
    ax.set_ylabel('Z = x/a')
    ax.set_xlim(0, 5)
    ax.set_ylim(1, 6.5)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title('Dam break, surge front (a = 0.146 m, n$^2$ = 2)')
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print('code a/dx rms_raw_pct best_shift rms_at_shift_pct  (MM points T >= 0.8, Z <= 3.5: %d)' % len(ref))
    for name, n, raw, s, e in out:
        print('%-9s %3d %6.2f %6.3f %6.2f' % (name, n, 100 * raw, s, 100 * e))
    print(a.out)


if __name__ == '__main__':
    main()
