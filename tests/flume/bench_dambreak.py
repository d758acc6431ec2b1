#!/usr/bin/python3
"""Dam-break benchmark of the flume (cases/verification/dambreak.toml) at a/10, a/20, a/40.

usage: bench_dambreak.py [--bin build/bin] [--n 10 20 40] [--threads 1 2] [--work DIR]
env:   INTERFOAM_RUN=path/to/run_openfoam.sh  also times OpenFOAM's interFoam on the same tank,
       cells and Courant number (the runner takes N = a/dx and writes dambreak_cost.csv to $RESULTS)
       OMP_WAIT_POLICY for the flume runs (default: the runtime's, threads spin briefly at a barrier,
       then sleep; 'passive' costs a wake-up per parallel loop, measured 1.6x slower at a/40)

The runs are the study cases/studies/dambreak_refine.toml (`coupler study`: its sweep of
flume.grid.refine and its metric, the front against Martin & Moyce), once per thread count, in
WORK/threads-N/; a rerun reuses the runs that are done. Prints per run: cells, steps, wall and CPU
seconds (user + sys of the whole process, output included), microseconds per cell-update (CPU s /
(cells x steps); with 2 threads the wall-clock figure too), the share of wall time in the pressure
solve and in the state checks, the front error (the study's), and the load average when the table
was printed.
"""
import argparse
import csv
import os
import subprocess
import sys
import tempfile

import h5py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, '..', '..'))
sys.path.insert(0, os.path.join(ROOT, 'tools'))
import study_metric  # noqa: E402
import flume_dambreak as fd  # noqa: E402

STUDY = os.path.join(ROOT, 'cases', 'studies', 'dambreak_refine.toml')
DATA = os.path.join(fd.DATA, 'martin_moyce_1952_n2_2.csv')


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--bin', default=os.path.join(ROOT, 'build', 'bin'))
    ap.add_argument('--n', type=int, nargs='+', default=[10, 20, 40])
    ap.add_argument('--threads', type=int, nargs='+', default=[1, 2])
    ap.add_argument('--work', default=None)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix='flume_bench_')
    if any(n % 10 for n in a.n):
        sys.exit('N must be a multiple of 10 (the case is written at a/10 and refined)')
    print('| code | a/dx | threads | cells | steps | wall s | CPU s | us/cell-update (CPU) | us/cell-update (wall) '
          '| pressure solve | state checks | front RMS at best shift | load avg |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for th in a.threads:
        out = os.path.join(work, 'threads-%d' % th)
        # threads that spin at the smoother's barriers while the other core is busy cost more
        # than they gain: measure on a quiet machine (the load average is printed)
        env = dict(os.environ, OMP_NUM_THREADS=str(th))
        subprocess.run([os.path.join(a.bin, 'coupler'), 'study', STUDY, '--quiet', '--out', out,
                        '--set', 'study.set="flume.solver.threads=%d"' % th,
                        '--set', 'study.sweep[0].values=[%s]' % ', '.join(str(n // 10) for n in a.n)],
                       check=True, env=env)
        for r in csv.DictReader(open(os.path.join(out, 'study.csv'))):
            n = 10 * int(r['flume.grid.refine'])
            with h5py.File(os.path.join(out, r['run'], 'flume.h5'), 'r') as f:
                d = f['/diagnostics']
                steps, cells = int(d.attrs['steps']), int(d.attrs['cells'])
                share = float(d.attrs['poisson_seconds_total']) / float(d.attrs['wall_seconds'])
                checks = float(d.attrs['state_check_seconds']) / float(d.attrs['wall_seconds'])
            wall, cpu, cu = float(r['wall_s']), float(r['cpu_s']), cells * steps
            print('| flume | %d | %d | %d | %d | %.2f | %.2f | %.3f | %.3f | %.0f %% | %.2f %% | %.2f %% | %.2f |'
                  % (n, th, cells, steps, wall, cpu, 1e6 * cpu / cu, 1e6 * wall / cu, 100 * share, 100 * checks,
                     100 * float(r['error']), os.getloadavg()[0]), flush=True)
    runner = os.environ.get('INTERFOAM_RUN')
    if runner:
        res = os.path.join(work, 'interfoam')
        os.makedirs(res, exist_ok=True)
        for n in a.n:
            env = dict(os.environ, RESULTS=res, WORKDIR=os.path.join(work, 'of_cases'))
            subprocess.run(['bash', runner, str(n)], check=True, env=env, stdout=subprocess.DEVNULL)
            cost = list(csv.DictReader(open(os.path.join(res, 'dambreak_cost.csv'))))[-1]
            fr = list(csv.DictReader(open(os.path.join(res, 'dambreak_front_openfoam_N%d.csv' % n))))
            T = [float(r['T']) for r in fr]
            Z = [float(r['Z_lead']) for r in fr]
            err = study_metric.front_error(T, Z, DATA)
            cu = int(cost['cells']) * int(cost['steps'])
            print('| interFoam | %d | 1 | %s | %s | %s | %s | %.3f | %.3f | | | %.2f %% | %.2f |'
                  % (n, cost['cells'], cost['steps'], cost['wall_s'], cost['cpu_s'], 1e6 * float(cost['cpu_s']) / cu,
                     1e6 * float(cost['wall_s']) / cu, 100 * err, os.getloadavg()[0]), flush=True)
    print('work folder: %s' % work)


if __name__ == '__main__':
    main()
