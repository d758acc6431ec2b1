#!/usr/bin/python3
"""Plot time series of a flume.h5, dem.h5, coupling.h5 or run.h5 to PNG.

usage:
  plot_series.py FILE.h5                      list the time series (datasets beside a `time`)
  plot_series.py FILE.h5 SERIES [SERIES ...]  plot them, e.g. /probes/eta /diagnostics/volume
      [-c COL ...]   columns of a (nt, n) series to draw (default: all, up to 12)
      [-o OUT.png]   output file (default: FILE_<series>.png beside FILE)
  plot_series.py FILE.h5 --all [-o DIR]       one PNG per series

Each series is drawn against the `time` dataset of its own group; a unit attribute labels the axis.
Needs Debian's python3-h5py, python3-numpy and python3-matplotlib.
"""
import argparse
import os
import sys

import h5py
import matplotlib
import numpy as np

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def series_in(f):
    """Paths of datasets whose group holds a `time` of matching length."""
    found = []

    def visit(name, obj):
        if not isinstance(obj, h5py.Dataset) or name.endswith('/time') or name == 'time':
            return
        group = obj.parent
        if 'time' in group and obj.ndim >= 1 and obj.shape[0] == group['time'].shape[0] and obj.ndim <= 2:
            found.append('/' + name)

    f.visititems(visit)
    return sorted(set(found))


def label(ds, name):
    unit = ds.attrs.get('unit')
    if isinstance(unit, bytes):
        unit = unit.decode()
    return f'{name} ({unit})' if unit else name


def plot(f, paths, columns, out, title):
    fig, axes = plt.subplots(len(paths), 1, figsize=(9, 2.6 * len(paths) + 0.6), sharex=True, squeeze=False)
    for ax, path in zip(axes[:, 0], paths):
        if path not in f:
            sys.exit(f'{path}: not in the file (list them: plot_series.py FILE)')
        ds = f[path]
        t = ds.parent['time'][()]
        y = ds[()]
        if y.shape[0] != t.shape[0]:
            sys.exit(f'{path}: {y.shape[0]} rows but {t.shape[0]} times')
        if y.ndim == 1:
            ax.plot(t, y, lw=1.0)
        else:
            cols = columns or list(range(min(y.shape[1], 12)))
            for c in cols:
                ax.plot(t, y[:, c], lw=1.0, label=f'[{c}]')
            if len(cols) > 1:
                ax.legend(fontsize=7, ncol=min(len(cols), 6))
        ax.set_ylabel(label(ds, path.rsplit('/', 1)[1]))
        ax.set_title(path, fontsize=9, loc='left')
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel('time (s)')
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)
    print(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('file')
    ap.add_argument('series', nargs='*')
    ap.add_argument('-c', '--column', type=int, action='append', default=[])
    ap.add_argument('-o', '--out')
    ap.add_argument('--all', action='store_true')
    a = ap.parse_args()
    with h5py.File(a.file, 'r') as f:
        title = f.attrs.get('case', '')
        title = os.path.basename(a.file)
        available = series_in(f)
        if not a.series and not a.all:
            for s in available:
                print(s, f[s].shape)
            return
        base = os.path.splitext(a.file)[0]
        if a.all:
            outdir = a.out or os.path.dirname(os.path.abspath(a.file))
            os.makedirs(outdir, exist_ok=True)
            for s in available:
                name = os.path.basename(base) + s.replace('/', '_') + '.png'
                plot(f, [s], a.column, os.path.join(outdir, name), title)
            return
        out = a.out or base + '_'.join(s.replace('/', '_') for s in a.series) + '.png'
        plot(f, a.series, a.column, out, title)


if __name__ == '__main__':
    main()
