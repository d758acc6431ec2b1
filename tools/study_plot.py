#!/usr/bin/python3
"""Error against wall time of a study (DIR/study.csv of `coupler study`), log-log, the Pareto
front marked and joined; each point labelled with its run.

usage: study_plot.py DIR/study.csv [--out DIR/study.png] [--title TEXT]
"""
import argparse
import csv
import os
import textwrap

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('csv')
    ap.add_argument('--out')
    ap.add_argument('--title', default='')
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.csv)))
    pts = [(float(r['wall_s']), float(r['error']), r['run'], r['pareto'] == '1') for r in rows
           if r['error'] not in ('', 'nan') and float(r['error']) > 0]
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    if pts:
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], 'o', color='tab:gray', mfc='none', label='runs')
        front = sorted(p for p in pts if p[3])
        ax.loglog([p[0] for p in front], [p[1] for p in front], 'o-', color='tab:red', label='Pareto front')
        for w, e, name, _ in pts:
            ax.annotate(name, (w, e), textcoords='offset points', xytext=(4, 4), fontsize=6)
    # no error: the reference run of a 'finest' study (ok), or a run refused or failed
    others = [r['run'] + (' (reference)' if r['status'] == 'ok' else ': ' + r['status']) for r in rows
              if r['error'] in ('', 'nan')]
    if others:
        ax.text(0.02, 0.02, 'not plotted: ' + ', '.join(others), transform=ax.transAxes, fontsize=7, va='bottom',
                wrap=True)
    ax.set_xlabel('wall time of the run (s)')
    ax.set_ylabel('error')
    ax.grid(alpha=0.3, which='both')
    ax.legend(fontsize=8)
    ax.set_title(textwrap.fill(a.title, 60), fontsize=9)
    fig.tight_layout()
    out = a.out or os.path.join(os.path.dirname(a.csv), 'study.png')
    fig.savefig(out, dpi=110)


if __name__ == '__main__':
    main()
