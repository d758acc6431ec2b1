#!/usr/bin/python3
"""The caisson's sliding, settlement and tilt against time over an ensemble of runs (a study's run
folders, each with a dem.h5): one thin line a run, the ensemble's mean thick, its mean and standard
deviation at the end in the title.

usage: ensemble_histories.py RUN_DIR [RUN_DIR ...] [--extra LABEL RUN_DIR] [--out packs.png]
                             [--title TEXT]

Each RUN_DIR/dem.h5 gives /caisson/time and /caisson/position (x, y, theta) counted from the settled
start; the runs are resampled on a common 0.01 s grid up to the shortest run's end. --extra draws
one more run (the case's own pack, say) dashed, outside the statistics. Prints a table (run, slide,
settlement and tilt at the end, the largest slide) and the ensemble's mean, standard deviation and
the mean's standard error. Exit 2 on bad input.
"""
import argparse
import math
import os
import sys

import h5py
import numpy as np


def fail(message):
    print(f'ensemble_histories.py: error: {message}', file=sys.stderr)
    sys.exit(2)


def history(run):
    name = os.path.join(run, 'dem.h5')
    if not os.path.exists(name):
        fail(f'{name}: no such file')
    with h5py.File(name, 'r') as f:
        if '/caisson/position' not in f:
            fail(f'{name}: no /caisson/position (a dem.h5 of a run with a caisson)')
        return f['/caisson/time'][:], f['/caisson/position'][:]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('runs', nargs='+')
    ap.add_argument('--extra', nargs=2, metavar=('LABEL', 'RUN_DIR'))
    ap.add_argument('--out')
    ap.add_argument('--title', default='The caisson on an ensemble of packs')
    a = ap.parse_args()
    runs = [(os.path.basename(os.path.normpath(r)), *history(r)) for r in a.runs]
    if len(runs) < 2:
        fail('an ensemble needs at least two runs')
    t_end = min(t[-1] for _, t, _ in runs)
    grid = np.arange(0.0, t_end + 1e-9, 0.01)
    X = np.array([[np.interp(grid, t, p[:, k]) for k in range(3)] for _, t, p in runs])  # run, dof, time
    print('| run | slide (mm) | settlement (mm) | tilt (mrad) | largest slide (mm) |')
    print('|---|---|---|---|---|')
    for (name, _, p), x in zip(runs, X):
        print(f'| {name} | {1000 * x[0, -1]:.1f} | {-1000 * x[1, -1]:.1f} | {1000 * x[2, -1]:.1f} | '
              f'{1000 * p[:, 0].max():.1f} |')
    end = 1000 * X[:, 0, -1]
    mean, sd = end.mean(), end.std(ddof=1)
    se = sd / math.sqrt(len(end))
    summary = (f'{len(end)} runs at {t_end:.1f} s: slide mean {mean:.1f} mm, standard deviation {sd:.1f} mm '
               f'({100 * sd / mean:.0f} %), standard error of the mean {se:.1f} mm, range {end.min():.1f}-{end.max():.1f}')
    print(summary)
    extra = None
    if a.extra:
        t, p = history(a.extra[1])
        extra = (a.extra[0], t, p)
        print(f'{a.extra[0]}: slide {1000 * np.interp(t_end, t, p[:, 0]):.1f} mm at {t_end:.1f} s (outside the statistics)')
    if not a.out:
        return
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    scale = (1000, -1000, 1000)
    labels = ('sliding (mm)', 'settlement (mm)', 'tilt (mrad)')
    for k, ax in enumerate(axes):
        for (name, _, _), x in zip(runs, X):
            ax.plot(grid, scale[k] * x[k], lw=0.7, alpha=0.6, label=name if k == 0 else None)
        ax.plot(grid, scale[k] * X[:, k].mean(axis=0), 'k', lw=2, label='mean' if k == 0 else None)
        if extra:
            ax.plot(extra[1], scale[k] * extra[2][:, k], 'k--', lw=1, label=extra[0] if k == 0 else None)
        ax.set_ylabel(labels[k])
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=4)
    axes[-1].set_xlabel('t (s)')
    axes[0].set_title(f'{a.title}\n' + summary.replace(', standard error', ',\nstandard error'), fontsize=9)
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print(f'wrote {a.out}')


if __name__ == '__main__':
    main()
