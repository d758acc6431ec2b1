#!/usr/bin/python3
"""Error against wall time of a study (DIR/study.csv of `coupler study`), log-log, the Pareto
front marked and joined; each point labelled with its run. With --ensemble QUANTITY (a study
against its mean: realisations, not settings) the runs' quantities instead, sorted, with the
ensemble's mean and one standard deviation either side.

usage: study_plot.py DIR/study.csv [--out DIR/study.png] [--title TEXT] [--ensemble QUANTITY]
"""
import argparse
import csv
import os
import textwrap

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402


def ensemble(rows, a, out):
    """The finished runs' quantities, sorted, as bars; the mean and +- one standard deviation."""
    ok = sorted((float(r['quantity']), r['run']) for r in rows if r['status'] == 'ok' and r['quantity'] != 'nan')
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    if ok:
        q = [v for v, _ in ok]
        mean = sum(q) / len(q)
        sd = (sum((v - mean) ** 2 for v in q) / (len(q) - 1)) ** 0.5 if len(q) > 1 else 0.0
        ax.bar(range(len(q)), q, color='tab:blue', alpha=0.7)
        ax.set_xticks(range(len(q)), [n for _, n in ok], rotation=30, fontsize=7)
        ax.axhline(mean, color='k', label='mean %.4g' % mean)
        ax.axhspan(mean - sd, mean + sd, color='k', alpha=0.1, label='+- one standard deviation %.3g' % sd)
        ax.legend(fontsize=8)
    left = [r['run'] + ': ' + r['status'] for r in rows if r['status'] != 'ok']
    if left:
        ax.text(0.02, 0.98, 'not plotted: ' + ', '.join(left), transform=ax.transAxes, fontsize=7, va='top')
    ax.set_ylabel(a.ensemble)
    ax.set_xlabel('run (sorted by %s)' % a.ensemble)
    ax.grid(alpha=0.3, axis='y')
    ax.set_title(textwrap.fill(a.title, 60), fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('csv')
    ap.add_argument('--out')
    ap.add_argument('--title', default='')
    ap.add_argument('--ensemble', metavar='QUANTITY')
    a = ap.parse_args()
    rows = list(csv.DictReader(open(a.csv)))
    out = a.out or os.path.join(os.path.dirname(a.csv), 'study.png')
    if a.ensemble:
        ensemble(rows, a, out)
        return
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
    fig.savefig(out, dpi=110)


if __name__ == '__main__':
    main()
