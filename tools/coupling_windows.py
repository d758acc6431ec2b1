#!/usr/bin/python3
"""A coupled run's windows from RUN/run.h5 (or RUN/): window size and sub-steps, wall seconds per
window in the flume, the DEM and the exchange, the flume's panel force against the DEM's fluid
force on the caisson, and the interface work balance (the fluid's work on the caisson as each side
computes it, integrated over the windows).

usage: coupling_windows.py RUN/ --plot OUT.png

Reads /windows (coupling.h5), /interface/force (flume.h5) and /caisson (dem.h5) through run.h5's
links. Prints the totals: windows, seconds per side, the exchange's median and 99th percentile
per window and its share of the wall time, and the two work integrals.
"""
import argparse
import os

import h5py
import matplotlib
import numpy as np

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('run', help='RUN/ folder or its run.h5')
    ap.add_argument('--plot', required=True, help='PNG to write')
    a = ap.parse_args()
    path = os.path.join(a.run, 'run.h5') if os.path.isdir(a.run) else a.run
    with h5py.File(path, 'r') as f:
        w = {k: f['/windows/' + k][:] for k in f['/windows'].keys()}
        wall = f['/windows'].attrs.get('wall_seconds', np.nan)
        ti, fi = f['/interface/time'][:], f['/interface/force'][:]
        tc, fc = f['/caisson/time'][:], f['/caisson/force'][:]
    t, dt, ex = w['time'], w['dt'], w['exchange_seconds']
    print(f'{len(t)} windows to {t[-1]:.6g} s; flume {w["flume_seconds"].sum():.3f} s, dem {w["dem_seconds"].sum():.3f} s, '
          f'exchange {ex.sum():.3f} s (median {1e6 * np.median(ex):.0f} us, p99 {1e6 * np.percentile(ex, 99):.0f} us; '
          f'{100 * ex.sum() / wall:.2f} % of {wall:.3f} s wall)')
    if 'flume_power' in w:
        print(f'work of the fluid on the caisson: flume {np.sum(w["flume_power"] * dt):.4g} J/m, '
              f'dem {np.sum(w["dem_power"] * dt):.4g} J/m')
    fig, ax = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
    ax[0].plot(t, 1e3 * dt, lw=0.8)
    ax[0].set_ylabel('window (ms)')
    ax[1].plot(t, 1e3 * w['flume_seconds'], lw=0.6, label='flume')
    ax[1].plot(t, 1e3 * w['dem_seconds'], lw=0.6, label='dem')
    ax[1].plot(t, 1e3 * ex, lw=0.6, label='exchange')
    ax[1].set_ylabel('wall per window (ms)')
    ax[1].legend(fontsize=8)
    for c, name in [(0, 'Fx'), (1, 'Fy')]:
        ax[2].plot(ti, fi[:, c], lw=0.8, label=f'{name} flume /interface')
        ax[2].plot(tc, fc[:, c], lw=0.6, ls='--', label=f'{name} dem /caisson')
    ax[2].set_ylabel('fluid force (N/m)')
    ax[2].legend(fontsize=8)
    if 'flume_power' in w:
        ax[3].plot(t, np.cumsum(w['flume_power'] * dt), label='flume: -sum p (w.n) L')
        ax[3].plot(t, np.cumsum(w['dem_power'] * dt), label='dem: F.v')
        ax[3].legend(fontsize=8)
    ax[3].set_ylabel('work on the caisson (J/m)')
    ax[3].set_xlabel('t (s)')
    fig.tight_layout()
    fig.savefig(a.plot, dpi=110)
    print(f'wrote {a.plot}')


if __name__ == '__main__':
    main()
