#!/usr/bin/python3
"""Tests of tools/waves_analysis.py and tools/wave_reflection.py (CTest flume_wave_reflection).

References:
- linear dispersion omega^2 = g k tanh(k h): Goda (2000) table values, ../shared/REFERENCES.md 2.1
  (g = 9.8: T = 2 s, h = 0.2, 1, 2, 11 m: L = 2.706, 5.212, 6.046, 6.239 m; T = 5 s, h = 6 m:
  32.166 m), to 5e-4 m (they are given to 1e-3);
- synthetic records eta = a_i cos(k x - w t) + a_r cos(k x + w t + phi), with white noise of 2 %
  of a_i and a bound second harmonic (Stokes II, REFERENCES.md 2.3) of 15 % of a_i: the two-gauge
  split (Goda & Suzuki 1976) and the three-gauge least squares (Mansard & Funke 1980) recover
  a_i and a_r within 1 % (2 a = H) for spacings L/10 to L/3;
- the singular spacing (L/2, and within 0.05 L of it) is refused.
"""
import math
import os
import re
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOOLS = os.path.join(HERE, '..', '..', 'tools')
sys.path.insert(0, TOOLS)
import waves_analysis as wa  # noqa: E402

failures = []


def check(ok, what):
    print(('ok    ' if ok else 'FAIL  ') + what)
    if not ok:
        failures.append(what)


def record(x, a_i, a_r, phi, T, h, noise=0.0, harmonic=0.0, t_end=40.0, dt=0.01, seed=1):
    w = 2 * math.pi / T
    k = wa.wavenumber(w, h)
    t = np.arange(0, t_end + 1e-9, dt)
    rng = np.random.default_rng(seed)
    eta = np.empty((len(t), len(x)))
    for p, xp in enumerate(x):
        th = k * xp - w * t
        eta[:, p] = (a_i * np.cos(th) + a_r * np.cos(k * xp + w * t + phi) + harmonic * np.cos(2 * th)
                     + noise * rng.standard_normal(len(t)))
    return t, eta


def test_dispersion():
    for T, h, L in [(2, 0.2, 2.706), (2, 1.0, 5.212), (2, 2.0, 6.046), (2, 11, 6.239), (5, 6, 32.166)]:
        got = wa.wavelength(T, h, g=9.8)
        check(abs(got - L) < 5e-4, f'dispersion T {T} s, h {h} m: L = {got:.4f} m (Goda 2000: {L})')


def test_recovery():
    T, h, a_i, a_r = 2.0, 0.4, 0.1, 0.03
    L = wa.wavelength(T, h)
    worst = 0.0
    cases = [[30.0, 30.0 + L * s] for s in (0.1, 1 / 6, 0.25, 1 / 3)]
    cases += [[30.0, 30.0 + 0.1 * L, 30.0 + s * L] for s in (0.18, 0.25, 0.32)]
    for x in cases:
        for phi in (0.0, 1.3, -2.4):
            t, eta = record(x, a_i, a_r, phi, T, h, noise=0.02 * a_i, harmonic=0.15 * a_i)
            r = wa.reflection(t, eta, x, T, h)
            ei, er = r.Hi / (2 * a_i) - 1, r.Hr / (2 * a_r) - 1
            worst = max(worst, abs(ei), abs(er))
            sp = ', '.join(f'{(v - x[0]) / L:.3f}' for v in x[1:])
            check(abs(ei) < 0.01 and abs(er) < 0.01,
                  f'{len(x)} gauges at spacings {sp} L, phi {phi}: Hi error {100 * ei:+.3f} %, '
                  f'Hr error {100 * er:+.3f} %, Kr {r.Kr:.4f} (0.3)')
    print(f'worst recovery error {100 * worst:.3f} % (bound 1 %)')
    # noise-free, no harmonic: the split is exact to round-off and resampling
    x = [30.0, 30.0 + 0.2 * L]
    t, eta = record(x, a_i, a_r, 0.7, T, h)
    r = wa.reflection(t, eta, x, T, h)
    check(abs(r.Hi / (2 * a_i) - 1) < 1e-3 and abs(r.Hr / (2 * a_r) - 1) < 1e-3,
          f'clean record: Hi error {100 * (r.Hi / (2 * a_i) - 1):+.4f} %, Hr {100 * (r.Hr / (2 * a_r) - 1):+.4f} %')
    # a standing wave (Kr = 1) and a progressive one (Kr = 0)
    t, eta = record(x, a_i, a_i, 0.4, T, h)
    check(abs(wa.reflection(t, eta, x, T, h).Kr - 1) < 1e-3, 'standing wave: Kr = 1')
    t, eta = record([30.0, 30.0 + 0.1 * L, 30.0 + 0.25 * L], a_i, 0.0, 0.0, T, h)
    r = wa.reflection(t, eta, [30.0, 30.0 + 0.1 * L, 30.0 + 0.25 * L], T, h)
    check(r.Kr < 1e-3, f'progressive wave: Kr = {r.Kr:.2e}')
    # the direction matters: swapping incident and reflected swaps the heights
    t, eta = record(x, a_r, a_i, 0.7, T, h)
    r = wa.reflection(t, eta, x, T, h)
    check(abs(r.Hi / (2 * a_r) - 1) < 1e-3 and abs(r.Hr / (2 * a_i) - 1) < 1e-3, 'incident and reflected apart')


def test_singular():
    T, h = 2.0, 0.4
    L = wa.wavelength(T, h)
    for s in (0.5, 0.48, 1.0):
        x = [30.0, 30.0 + s * L]
        t, eta = record(x, 0.1, 0.03, 0.0, T, h)
        try:
            wa.reflection(t, eta, x, T, h)
            check(False, f'spacing {s} L refused')
        except ValueError as e:
            check('cannot separate' in str(e), f'spacing {s} L refused: {e}')
    x = [30.0, 30.0 + 0.5 * L, 30.0 + 1.0 * L]  # three gauges, all half wavelengths apart
    t, eta = record(x, 0.1, 0.03, 0.0, T, h)
    try:
        wa.reflection(t, eta, x, T, h)
        check(False, 'three gauges at L/2 refused')
    except ValueError:
        check(True, 'three gauges at L/2 refused')
    x = [30.0, 30.0 + 0.02 * L]
    t, eta = record(x, 0.1, 0.03, 0.0, T, h)
    try:
        wa.reflection(t, eta, x, T, h)
        check(False, 'spacing 0.02 L refused')
    except ValueError:
        check(True, 'spacing 0.02 L refused (below Goda & Suzuki\'s 0.05 L)')


def test_cli():
    import h5py
    T, h, a_i, a_r = 2.0, 0.4, 0.1, 0.03
    L = wa.wavelength(T, h)
    x = [10.0, 30.0, 30.0 + 0.1 * L, 30.0 + 0.25 * L]
    t, eta = record(x, a_i, a_r, 0.9, T, h, noise=0.002)
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, 'flume.h5')
        with h5py.File(path, 'w') as f:
            f['/probes/x'] = np.array(x)
            f['/probes/time'] = t
            f['/probes/eta'] = eta
        tool = os.path.join(TOOLS, 'wave_reflection.py')
        png = os.path.join(d, 'r.png')
        r = subprocess.run([sys.executable, tool, path, '--gauges', '1', '2', '3', '--period', '2', '--depth',
                            '0.4', '--window', '4', '40', '--out', png], capture_output=True, text=True)
        print(r.stdout + r.stderr)
        m = re.search(r'Kr = Hr/Hi = ([0-9.]+)', r.stdout)
        kr = float(m.group(1)) if m else float('nan')
        check(r.returncode == 0 and abs(kr - 0.3) < 0.003 and 'band 0.25 to 0.75 Hz' in r.stdout
              and os.path.getsize(png) > 1000, f'wave_reflection.py on a flume.h5: Kr {kr} (0.3 within 1 %), band, PNG')
        r = subprocess.run([sys.executable, tool, path, '--gauges', '1', '7', '--period', '2', '--depth', '0.4'],
                           capture_output=True, text=True)
        check(r.returncode == 2 and 'no gauge 7: the file has 4' in r.stderr, f'bad gauge index: {r.stderr.strip()}')
        with h5py.File(path, 'a') as f:
            f['/probes/x'][2] = 30.0 + 0.5 * L
        r = subprocess.run([sys.executable, tool, path, '--gauges', '1', '2', '--period', '2', '--depth', '0.4'],
                           capture_output=True, text=True)
        check(r.returncode == 2 and 'cannot separate' in r.stderr, f'singular spacing: exit {r.returncode}')


def test_kh_cli():
    # reflection_kh.py: two synthetic records of known Kr (0.05 at T 2 s, 0.2 at T 1 s; the
    # period read from the case text each file holds), kh from dispersion; a file without a period
    # is refused.
    import h5py
    h = 0.4
    tool = os.path.join(TOOLS, 'reflection_kh.py')
    with tempfile.TemporaryDirectory() as d:
        paths = []
        for T, kr in ((2.0, 0.05), (1.0, 0.2)):
            L = wa.wavelength(T, h)
            x = [30.0, 30.0 + 0.1 * L, 30.0 + 0.25 * L]
            t, eta = record(x, 0.02, 0.02 * kr, 0.4, T, h, noise=0.0002)
            path = os.path.join(d, f'T{T}.h5')
            with h5py.File(path, 'w') as f:
                f['/probes/x'] = np.array(x)
                f['/probes/time'] = t
                f['/probes/eta'] = eta
                f.attrs['case'] = f'[flume.wave]\nperiod = {T}\n'
            paths.append(path)
        png = os.path.join(d, 'kh.png')
        r = subprocess.run([sys.executable, tool, '--depth', str(h), '--gauges', '0', '1', '2', '--window', '4', '40',
                            '--series', 'synthetic', *paths, '--theory', 'given', '0.5:1,1:2', '--out', png],
                           capture_output=True, text=True)
        print(r.stdout + r.stderr)
        rows = {float(m.group(1)): float(m.group(2))
                for m in re.finditer(r'\| synthetic \| \S+ \| \S+ \| ([0-9.]+) \| \S+ \| ([0-9.]+) \|', r.stdout)}
        kh2 = wa.wavenumber(2 * math.pi / 2.0, h) * h
        kh1 = wa.wavenumber(2 * math.pi / 1.0, h) * h
        got2 = next((v for k, v in rows.items() if abs(k - kh2) < 1e-3), float('nan'))
        got1 = next((v for k, v in rows.items() if abs(k - kh1) < 1e-3), float('nan'))
        check(r.returncode == 0 and abs(got2 - 5.0) < 0.1 and abs(got1 - 20.0) < 0.2 and os.path.getsize(png) > 1000,
              f'reflection_kh.py: Kr {got2} % at kh {kh2:.3f} (5), {got1} % at kh {kh1:.3f} (20), PNG')
        with h5py.File(paths[0], 'a') as f:
            f.attrs['case'] = '[run]\nend_time = 1.0\n'
        r = subprocess.run([sys.executable, tool, '--depth', str(h), '--gauges', '0', '1', '2', '--series', 'x',
                            paths[0]], capture_output=True, text=True)
        check(r.returncode == 2 and 'no flume.wave.period' in r.stderr, f'no period: {r.stderr.strip()}')


def test_biesel_cli():
    # piston_biesel.py: a synthetic piston record whose incident height is Biesel's for its stroke
    # (H/S = 4 sinh^2 kh / (sinh 2kh + 2kh), REFERENCES.md 2.2) times 1.02, with a 3 % reflected
    # wave, gauges 1.6-3.2 m: the tool finds +2 % within 0.1 %; a record that ends before the
    # window is refused.
    import h5py
    h, S, T = 0.4, 0.02, 1.4544
    k = wa.wavenumber(2 * math.pi / T, h)
    kh = k * h
    bies = 4 * math.sinh(kh) ** 2 / (math.sinh(2 * kh) + 2 * kh)
    a_i = 0.5 * S * bies * 1.02
    x = [1.6 + 0.2 * p for p in range(9)]
    tool = os.path.join(TOOLS, 'piston_biesel.py')
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, 'piston.h5')
        t, eta = record(x, a_i, 0.03 * a_i, 1.1, T, h, noise=0.0001, t_end=16.0)
        with h5py.File(path, 'w') as f:
            f['/probes/x'] = np.array(x)
            f['/probes/time'] = t
            f['/probes/eta'] = eta
            f.attrs['case'] = f'[flume.wave]\nstroke = {S}\nperiod = {T}\ndepth = {h}\n'
        png = os.path.join(d, 'b.png')
        r = subprocess.run([sys.executable, tool, path, '--out', png], capture_output=True, text=True)
        print(r.stdout + r.stderr)
        m = re.search(r'\| 1\.00 \| ([0-9.]+) \| ([0-9.]+) \| ([+-][0-9.]+) %', r.stdout)
        err = float(m.group(3)) if m else float('nan')
        check(r.returncode == 0 and abs(err - 2.0) < 0.1 and os.path.getsize(png) > 1000,
              f'piston_biesel.py: {err:+.2f} % against Biesel (+2 % given), PNG')
        with h5py.File(path, 'a') as f:
            del f['/probes/time'], f['/probes/eta']
            f['/probes/time'] = t[t < 8.0]
            f['/probes/eta'] = eta[t < 8.0]
        r = subprocess.run([sys.executable, tool, path], capture_output=True, text=True)
        check(r.returncode == 2 and 'before the window' in r.stderr, f'short record: {r.stderr.strip()}')


test_dispersion()
test_recovery()
test_singular()
test_cli()
test_kh_cli()
test_biesel_cli()
if failures:
    print(f'{len(failures)} failed')
    sys.exit(1)
print('all passed')
