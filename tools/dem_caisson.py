#!/usr/bin/python3
"""The caisson's motion against time from a dem.h5: sliding, settlement and tilt (and the force
on it), for any DEM run with a caisson (the rigid or the particle mound, prescribed forces, the
model wave, a --replay).

usage: dem_caisson.py DEM.h5 [DEM2.h5 ...] --plot OUT.png [--label NAME ...] [--no-force]
                      [--waves PERIOD [--table OUT.md]]

Reads /caisson/time and /caisson/position (x, y, theta from the initial state) and
/caisson/force (Fx, Fy, moment: every force on the caisson but its weight and the contacts):
  sliding     x (mm), shoreward +
  settlement  -y (mm), downward +
  tilt        theta (mrad), counter-clockwise + (a caisson facing waves from -x tilts shoreward
              with theta < 0)
  force       Fx, Fy (N per dem.thickness)
Several files are drawn over each other (one label each; default the run's title). Prints each
file's end values and extremes.

--waves PERIOD splits each run into waves (like the paper's Fig. 7 discussion) and prints a table
per wave: a wave starts where Fx crosses its median upward (the push begins) and reaches a fifth
of the run's largest excess before it falls back (so a breaking impact's second peak starts no wave);
from the first such start the waves are one PERIOD each (regular waves). Per wave k from t_k to t_k+1:
  peak sliding      max x over [t_k, t_k+1] - x(t_k)
  residual sliding  x(t_k+1) - x(t_k)
An unfinished last wave is left out. --table writes the tables as Markdown.
"""
import argparse
import tomllib

import h5py
import numpy as np


def read(path):
    with h5py.File(path, 'r') as f:
        t = f['/caisson/time'][:]
        pos = f['/caisson/position'][:]
        force = f['/caisson/force'][:]
        case = tomllib.loads(f.attrs['case'])
    return t, pos, force, case.get('run', {}).get('title', path)


def wave_starts(t, fx, period):
    """Indices where a wave's push begins: Fx up-crossings of zero that reach a fifth of max Fx."""
    fx = fx - np.median(fx)  # about the still-water force (a tilted caisson's Fx is not zero at rest)
    thr = 0.2 * max(fx.max(), 1e-30)
    up = np.nonzero((fx[:-1] <= 0) & (fx[1:] > 0))[0] + 1
    down = np.nonzero((fx[:-1] > 0) & (fx[1:] <= 0))[0] + 1
    starts = []
    for i in up:
        later = down[down > i]
        j = later[0] if len(later) else len(fx)
        if fx[i:j].max() < thr:
            continue
        if starts and t[i] - t[starts[-1]] < 0.5 * period:
            continue
        starts.append(i)
    return starts


def per_wave(t, pos, force, period):
    """Rows (k, t_k, t_k+1, peak, residual) in metres, one a finished wave."""
    s = wave_starts(t, force[:, 0], period)
    if s:  # regular waves: from the first push on, one wave a period
        t0 = t[s[0]]
        s = [int(np.searchsorted(t, t0 + k * period)) for k in range(int((t[-1] - t0) / period + 1e-9) + 1)]
    rows = []
    for k in range(len(s) - 1):
        a, b = s[k], s[k + 1]
        x0 = pos[a, 0]
        rows.append((k + 1, t[a], t[b], pos[a:b + 1, 0].max() - x0, pos[b, 0] - x0))
    return rows


def wave_table(label, rows):
    out = [f'**{label}**', '', '| wave | from (s) | to (s) | peak sliding (mm) | residual sliding (mm) |',
           '|---|---|---|---|---|']
    for k, t0, t1, peak, res in rows:
        out.append(f'| {k} | {t0:.2f} | {t1:.2f} | {1e3 * peak:.2f} | {1e3 * res:.2f} |')
    if rows:
        out.append(f'| all | {rows[0][1]:.2f} | {rows[-1][2]:.2f} | largest {1e3 * max(r[3] for r in rows):.2f} | '
                   f'sum {1e3 * sum(r[4] for r in rows):.2f} |')
    return '\n'.join(out) + '\n'


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('files', nargs='+')
    ap.add_argument('--plot', help='write a PNG figure')
    ap.add_argument('--label', nargs='*', default=[])
    ap.add_argument('--no-force', action='store_true', help='leave out the force panel')
    ap.add_argument('--waves', type=float, metavar='PERIOD', help='per-wave peak and residual sliding')
    ap.add_argument('--table', help='with --waves: write the tables as Markdown')
    a = ap.parse_args()
    runs = [read(p) for p in a.files]
    if a.waves:
        tables = []
        for k, (t, pos, force, title) in enumerate(runs):
            label = a.label[k] if k < len(a.label) else title
            tables.append(wave_table(label, per_wave(t, pos, force, a.waves)))
        print('\n'.join(tables))
        if a.table:
            with open(a.table, 'w') as f:
                f.write('\n'.join(tables))
    for p, (t, pos, force, title) in zip(a.files, runs):
        print(f'{p}: t = {t[-1]:.4g} s: sliding {1e3 * pos[-1, 0]:.3f} mm (largest {1e3 * pos[:, 0].max():.3f}, '
              f'smallest {1e3 * pos[:, 0].min():.3f}), settlement {-1e3 * pos[-1, 1]:.4f} mm (largest '
              f'{-1e3 * pos[:, 1].min():.4f}), tilt {1e3 * pos[-1, 2]:.4f} mrad (extremes {1e3 * pos[:, 2].min():.4f}, '
              f'{1e3 * pos[:, 2].max():.4f}); largest Fx {force[:, 0].max():.1f} N, smallest {force[:, 0].min():.1f} N')
    if not a.plot:
        return
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    rows = 3 if a.no_force else 4
    fig, ax = plt.subplots(rows, 1, figsize=(8, 2.2 * rows), sharex=True)
    for k, (t, pos, force, title) in enumerate(runs):
        label = a.label[k] if k < len(a.label) else title
        ax[0].plot(t, 1e3 * pos[:, 0], label=label)
        ax[1].plot(t, -1e3 * pos[:, 1], label=label)
        ax[2].plot(t, 1e3 * pos[:, 2], label=label)
        if not a.no_force:
            ax[3].plot(t, force[:, 0], label=f'Fx {label}' if len(runs) > 1 else 'Fx')
            ax[3].plot(t, force[:, 1], '--', label=f'Fy {label}' if len(runs) > 1 else 'Fy')
    ax[0].set_ylabel('sliding (mm)')
    ax[1].set_ylabel('settlement (mm)')
    ax[2].set_ylabel('tilt (mrad)')
    if not a.no_force:
        ax[3].set_ylabel('force (N)')
        ax[3].legend(fontsize=8)
    ax[0].legend(fontsize=8)
    ax[-1].set_xlabel('t (s)')
    ax[0].set_title('Caisson motion')
    for x in ax:
        x.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.plot, dpi=120)
    print(f'wrote {a.plot}')


if __name__ == '__main__':
    main()
