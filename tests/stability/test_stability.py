#!/usr/bin/python3
"""Stability suite (ctest -L stability): each case of cases/stability/ pushed to a limit, run by
the executables as a user runs them, its files read back with h5py.

usage: test_stability.py NAME --bin build/bin --out DIR        NAME: stiff_contact, cfl_limit,
                                    sloshing_violent, caisson_displacement, breaking_wave,
                                    light_caisson
Every test asserts what the case's header promises: the expected message and exit status, no NaN
in any written field or series, conserved water volume, bounded mechanical energy. Exit 0 when
every check passed, 1 otherwise (each failed check printed).
"""
import argparse
import os
import subprocess
import sys

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = os.path.normpath(os.path.join(HERE, '..', '..', 'cases', 'stability'))
G = 9.81
FAILED = []


def check(ok, what):
    print('%s %s' % ('ok    ' if ok else 'FAILED', what), flush=True)
    if not ok:
        FAILED.append(what)


def run(a, exe, case, out, *sets):
    cmd = [os.path.join(a.bin, exe), 'run', os.path.join(CASES, case), '--quiet', '--out', out]
    for s in sets:
        cmd += ['--set', s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def all_finite(path):
    """Every dataset of a file holds finite numbers only (the solvers' guard: no NaN reaches a file)."""
    bad = []

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset) and obj.dtype.kind == 'f' and not np.all(np.isfinite(obj[()])):
            bad.append(name)
    with h5py.File(path, 'r') as f:
        f.visititems(visit)
    return bad


def check_finite(path, name):
    """No NaN or Inf in any dataset of the file (named as the check reads)."""
    bad = all_finite(path)
    check(not bad, 'no NaN or Inf in %s %s' % (name, bad))


def refused(a, exe, case, name, sets, code, fragments, what):
    """Run a case that must stop: the exit code, every fragment of the message, finite files left."""
    out = os.path.join(a.out, name, exe + '.h5')
    rc, log = run(a, exe, case, out, *sets)
    print(log)
    check(rc == code, '%s (exit %d, got %d)' % (what, code, rc))
    missing = [f for f in fragments if f not in log]
    check(not missing, 'the message says what and where: missing %s' % missing)
    if os.path.exists(out):
        bad = all_finite(out)
        check(not bad, 'the stopped run left finite files %s' % bad)
    return out


def flume_energy(path):
    """Mechanical energy per metre of width at each snapshot, above its value at rest (flat water):
    sum over cells of rho (|u|^2 / 2 + g y) dx dy, rho = F rho_w + (1 - F) rho_a, cell-centred u, v."""
    with h5py.File(path, 'r') as f:
        xf, yf = f['/grid/xf'][:], f['/grid/yf'][:]
        F, u, v = f['/fields/F'][:], f['/fields/u'][:], f['/fields/v'][:]
        t = f['/fields/time'][:]
    dx, dy = np.diff(xf), np.diff(yf)
    area = dy[:, None] * dx[None, :]
    yc = 0.5 * (yf[1:] + yf[:-1])[:, None] * np.ones_like(area)
    rho_w, rho_a = 1000.0, 1.2  # the case's defaults (flume.water, flume.air)
    rho = F * rho_w + (1 - F) * rho_a
    E = np.sum(rho * (0.5 * (u * u + v * v) + G * yc) * area, axis=(1, 2))
    # at rest: the same water volume as a flat layer of depth V / L (a rectangular tank)
    V, L = np.sum(F[0] * area), xf[-1] - xf[0]
    h = V / L
    E_rest = rho_w * G * L * h * h / 2 + rho_a * G * L * (yf[-1] ** 2 - h * h) / 2
    return t, E - E_rest, F


def stiff_contact(a):
    """The caisson dropped 1 mm on the rigid mound with Table 1 springs x100 and dt 5 ms."""
    case, M = 'stiff_contact.toml', 280.0
    refused(a, 'dem', case, 'refused', ['dem.dt=5e-3'], 2,
            ['dem.dt = 0.005: above 0.2 x the critical step', 'of the caisson-mound contact, i.e.'],
            'dt 5 ms above 0.2 x the critical step is refused')
    out = os.path.join(a.out, 'limited', 'dem.h5')
    rc, log = run(a, 'dem', case, out, 'dem.dt=5e-3', 'dem.dt_policy=limit')
    print(log)
    check(rc == 0, 'dem.dt_policy = "limit": the run completes (exit %d)' % rc)
    check('warning: dem.dt limited to' in log, 'the limited step is reported')
    check_finite(out, 'dem.h5')
    with h5py.File(out, 'r') as f:
        ke = f['/diagnostics/kinetic_energy'][:]
        p = f['/caisson/position'][:]
    # Energy: with no work from outside, kinetic + gravitational (from the start) + spring energy
    # can only fall (dashpots), so kinetic + gravitational stays <= 0; the central difference
    # carries a small oscillating error of order (omega dt)^2. Bound: 5 % of the drop's
    # energy M g 1 mm = 2.75 J. Before the body's parallel springs were counted in the critical
    # step, the limited step (2.04 ms) made it bounce: +65 J, 15 mm up.
    drop = M * G * 1e-3
    E = ke + M * G * (p[:, 1] - p[0, 1])
    check(E.max() <= 0.05 * drop, 'no energy growth: largest KE + M g dy = %.3g J (bound %.3g J)' % (E.max(),
                                                                                                   0.05 * drop))
    check(ke[-1] < 1e-6 * drop, 'at rest at the end: KE %.2e J' % ke[-1])
    # at rest on its springs: 1 mm down plus the static overlap M g / (N k_n), N = 39 members on its base, k_n 6.2e6 N/m
    sink = -(p[-1, 1] - p[0, 1]) - 1e-3
    static = M * G / (39 * 6.2e6)
    check(0.5 * static < sink < 2 * static, 'rests in its springs: %.3g m below the drop (M g / (N k_n) = %.3g m)'
          % (sink, static))


def cfl_limit(a):
    """The dam break at a/20 to 1 s at cfl 0.5; a fixed step above the limits."""
    case = 'cfl_limit.toml'
    out = os.path.join(a.out, 'adaptive', 'flume.h5')
    rc, log = run(a, 'flume', case, out)
    check(rc == 0, 'adaptive dt at cfl 0.5 runs through the impact and the run-up (exit %d)\n%s' % (rc, log))
    check_finite(out, 'flume.h5')
    with h5py.File(out, 'r') as f:
        co, vol = f['/diagnostics/max_courant'][:], f['/diagnostics/volume'][:]
        F = f['/fields/F'][:]
    check(co.max() <= 0.5 * (1 + 1e-9), 'the Courant number holds: largest %.12f (limit 0.5)' % co.max())
    dv = abs(vol[-1] - vol[0]) / vol[0]
    check(dv < 1e-11, 'volume kept: relative change %.2e (bound 1e-11; the dam breaks: 1e-12)' % dv)
    check(F.min() >= 0 and F.max() <= 1, 'F in [0, 1]: [%.3g, %.3g]' % (F.min(), F.max()))
    t, E, _ = flume_energy(out)
    check(E.max() <= 1.02 * E[0], 'energy bounded: largest %.4g J/m against %.4g at the start (bound 1.02 x)'
          % (E.max(), E[0]))

    refused(a, 'flume', case, 'fixed_start', ['flume.time.dt=0.05'], 2,
            ['flume.time.dt = 0.05: fixed dt 0.05 s is above the stability limit of'],
            'a fixed dt of 0.05 s is refused at the start')
    refused(a, 'flume', case, 'fixed_run', ['flume.time.dt=0.002'], 1,
            ['fixed dt 0.002 s is above the stability limit of', 'use adaptive dt'],
            'a fixed dt of 2 ms stops where the Courant limit passes it')


def sloshing_violent(a):
    """Sloshing with an amplitude of two thirds of the depth, roof impacts."""
    out = os.path.join(a.out, 'sloshing', 'flume.h5')
    rc, log = run(a, 'flume', 'sloshing_violent.toml', out)
    check(rc == 0, 'runs to 3 s (exit %d)\n%s' % (rc, log))
    check_finite(out, 'flume.h5')
    with h5py.File(out, 'r') as f:
        vol = f['/diagnostics/volume'][:]
        dt = f['/diagnostics/dt'][:]
    dv = np.max(np.abs(vol - vol[0])) / vol[0]
    check(dv < 1e-11, 'volume kept: largest relative change %.2e (bound 1e-11)' % dv)
    t, E, F = flume_energy(out)
    check(F.min() >= 0 and F.max() <= 1, 'F in [0, 1]: [%.3g, %.3g]' % (F.min(), F.max()))
    roof = [t[k] for k in range(len(t)) if F[k, -1, :].max() > 0.5]
    check(len(roof) > 0, 'the water reaches the roof: %d snapshots with water in the top row, first at %s s'
          % (len(roof), roof[0] if roof else '-'))
    check(E.max() <= 1.02 * E[0], 'energy bounded: largest %.4g J/m against %.4g at the start (bound 1.02 x)'
          % (E.max(), E[0]))
    check(E[-1] < 0.8 * E[0], 'energy falls: %.4g J/m at 3 s, %.2f of the start' % (E[-1], E[-1] / E[0]))
    # steps cut to land on the snapshot times are short by design: the 5th percentile says whether
    # the Courant step collapsed (measured 4.9e-4 s; a runaway drives it below 1e-5 s)
    p5 = np.percentile(dt, 5)
    check(p5 > 2e-4, 'no collapse of the step: 5th percentile %.2e s (bound 2e-4 s)' % p5)


def caisson_displacement(a):
    """The caisson pushed past the small-displacement limit: warned once, or stopped."""
    case = 'caisson_displacement.toml'
    out = os.path.join(a.out, 'warn', 'flume.h5')
    rc, log = run(a, 'flume', case, out)
    print(log)
    check(rc == 0, 'by default the run goes on (exit %d)' % rc)
    # x(t) = 0.15 / pi (1 - cos(pi t)) reaches half the smallest cell beside it (dy = 0.01 m), 0.005 m,
    # at t = acos(1 - 0.005 pi / 0.15) / pi = 0.146 s; the check runs at the run's output times
    check(log.count('warning: t = ') == 1 and 'the caisson has moved' in log and
          'past flume.caisson.max_displacement = 0.5' in log and 'warned once' in log,
          'one warning naming the displacement and flume.caisson.max_displacement')
    at = log.split('warning: t = ')[-1].split(' s')[0] if 'warning: t = ' in log else 'nan'
    check(0.146 <= float(at) <= 0.16, 'warned when it passes 0.005 m (t = 0.146 s): at %s s' % at)
    check_finite(out, 'flume.h5')
    with h5py.File(out, 'r') as f:
        res = float(f['/diagnostics'].attrs['volume_budget_residual'])
        t_end = f['/fields/time'][-1]
    check(abs(res) < 1e-10, 'water budget closed: residual %.2e of the volume (the moving walls are sources)' % res)
    check(abs(t_end - 0.6) < 1e-9, 'ran to its end, 0.6 s (%.4g)' % t_end)
    out = refused(a, 'flume', case, 'stop', ['flume.caisson.stop_on_displacement=true'], 1,
                  ['(flume.caisson.stop_on_displacement)', 'the caisson has moved'],
                  'with stop_on_displacement the run stops')
    with h5py.File(out, 'r') as f:
        t_last = f['/diagnostics/time'][-1]
    check(0.146 <= t_last <= 0.16, 'its files hold the run to the stop, t = %.4g s' % t_last)


def breaking_wave(a):
    """A solitary wave H/h = 0.5 breaking on a caisson on a high berm, overtopping it."""
    out = os.path.join(a.out, 'breaking', 'flume.h5')
    rc, log = run(a, 'flume', 'breaking_wave.toml', out)
    check(rc == 0, 'runs to 4.5 s (exit %d)\n%s' % (rc, log))
    check_finite(out, 'flume.h5')
    rho_g_H = 1000 * G * 0.15
    with h5py.File(out, 'r') as f:
        res = float(f['/diagnostics'].attrs['volume_budget_residual'])
        inflow = f['/diagnostics/inflow'][:]
        p, t = f['/interface/pressure'][:], f['/interface/time'][:]
        pan = f['/interface/panels'][:]
        F = f['/fields/F'][:]
        xf = f['/grid/xf'][:]
        yf = f['/grid/yf'][:]
    check(abs(res) < 1e-10, 'water budget closed: residual %.2e of the volume (the change is the inflow)' % res)
    check(F.min() >= 0 and F.max() <= 1, 'F in [0, 1]: [%.3g, %.3g]' % (F.min(), F.max()))
    # overtopping: water in the cells over the caisson's top (x 5.2-5.6 m, above y = 0.4 m)
    xc, yc = 0.5 * (xf[1:] + xf[:-1]), 0.5 * (yf[1:] + yf[:-1])
    over = F[:, yc > 0.4][:, :, (xc > 5.2) & (xc < 5.6)]
    check(over.max() > 0.5, 'the wave overtops the caisson (F over its top up to %.2f)' % over.max())
    front = pan[:, 2] < 0
    pf = p[:, front].max(axis=1)
    k = int(np.argmax(pf))
    print('largest pressure on the front face: %.0f Pa = %.1f rho g H at t = %.3f s; on any panel %.0f Pa = %.1f '
          'rho g H' % (pf[k], pf[k] / rho_g_H, t[k], p.max(), p.max() / rho_g_H))
    # Bounds: Takahashi's impulsive coefficient caps the design pressure at the still-water level at
    # p1 = (alpha1 + alphaI) rho g H <= about 3 rho g H (REFERENCES 3.2, alphaI <= 2): measured
    # 2.1 rho g H on the front face, bound 10 (a short spike may pass the design envelope); on the
    # back face the landing jet, hydrostatic 0.3 m plus rho v^2 / 2 with v = sqrt(2 g 0.3 m), is
    # about 6 kPa = 4 rho g H: measured 7.0 (10.4 kPa at the still-water level, 4.14 s), bound 10.
    check(1.0 * rho_g_H < pf[k] < 10 * rho_g_H, 'the breaking wave loads the front face: %.1f rho g H (bound 1-10)'
          % (pf[k] / rho_g_H))
    check(p.max() < 10 * rho_g_H, 'pressures bounded on every panel: largest %.1f rho g H (bound 10)'
          % (p.max() / rho_g_H))


def coupled(a, name, *sets):
    """`coupler run` of light_caisson.toml into OUT/NAME/ (not quiet: the start-up lines are checked)."""
    out = os.path.join(a.out, name)
    cmd = [os.path.join(a.bin, 'coupler'), 'run', os.path.join(CASES, 'light_caisson.toml'), '--out', out]
    for s in sets:
        cmd += ['--set', s]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr, out


def light_caisson(a):
    """A caisson of 50 kg/m (held down), its horizontal added mass about twice its mass: explicit
    coupling stopped naming implicit, implicit stable to the end."""
    # REFERENCES.md 4.2: M_a = 28 zeta(3) / pi^3 rho h'^2 = 1.0855 rho h'^2, h' = 0.4 - 0.1 m
    ratio = 1.0855 * 1000 * 0.3 ** 2 / 50
    rc, log, out = coupled(a, 'explicit', 'coupling.scheme=parallel', 'coupling.max_window=0.001')
    print(log)
    check(rc == 1, 'explicit (parallel, no added mass, 1 ms windows) is stopped: exit 1 (got %d)' % rc)
    check("M_a = 1.0855 rho h'^2 = 97.7 kg/m" in log and 'M_a / m = %.3g' % ratio in log,
          'the coupler logs the added mass at start-up: M_a / m = %.3g' % ratio)
    for f in ('the coupling is unstable', 'parallel scheme', 'use coupling.scheme = "implicit"'):
        check(f in log, 'the message says: %s' % f)
    for f in ('flume.h5', 'dem.h5', 'coupling.h5'):
        if os.path.exists(os.path.join(out, f)):
            check_finite(os.path.join(out, f), 'the stopped run\'s ' + f)
    with h5py.File(os.path.join(out, 'coupling.h5'), 'r') as f:
        t_stop = f['/windows/time'][-1]
    check(t_stop < 0.01, 'stopped early, at t = %.4g s (bound 0.01 s of the 3.5 s)' % t_stop)

    # The horizontal estimate at work: with the small case's vertical and rotational added mass
    # (coupling.added_mass = [0, 1000, 5], which hold the 280 kg caisson) the light caisson still
    # runs away sideways; the lagged added mass m_a is stable above (M_a - m) / 2 (README, the
    # coupler: stability), 23.8 kg/m by the estimate: 1.5 x that, 35.7 kg/m, holds it (measured
    # on 1 s: 0 and 15 kg/m run away, 20, 28 and 40 settle: the flume's M_a is 80-90 kg/m).
    explicit = ['coupling.scheme=parallel', 'coupling.max_window=0.001', 'run.end_time=0.5']
    rc, log, out = coupled(a, 'sideways', 'coupling.added_mass=[0.0, 1000.0, 5.0]', *explicit)
    check(rc == 1 and 'the coupling is unstable' in log, 'with added mass [0, 1000, 5] the run is stopped (exit %d)'
          % rc)
    with h5py.File(os.path.join(out, 'dem.h5'), 'r') as f:
        vel = f['/caisson/velocity'][:]
    # stopped at 0.058 s by the slow watch (x1.17 a window over 24 windows; the x1.3 one stopped it
    # at 0.06 s): sideways the speed grows x15 and more from one output to the next (10 ms), while
    # the vertical one, the settling, falls
    ux, vy = np.abs(vel[-2:, 0]), np.abs(vel[-2:, 1])
    check(ux[1] > 10 * ux[0] and vy[1] < vy[0], 'it runs away sideways: |u| %.3g -> %.3g m/s, |v| %.3g -> %.3g m/s '
          'over the last 10 ms' % (ux[0], ux[1], vy[0], vy[1]))
    # just under the threshold, 15 kg/m, it runs away slowly (x1.06 a window): the slow watch
    # (x1.05 and more in 24 windows in a row, a steady growth) stops it at 0.27 s, before the
    # flume's own collapse at 0.30 s (dt below dt_min), which was all that stopped it before
    rc, log, out = coupled(a, 'slowly', 'coupling.added_mass=[15.0, 1000.0, 5.0]', *explicit)
    check(rc == 1 and 'the coupling is unstable' in log and 'in 24 windows in a row' in log,
          'with added mass [15, 1000, 5] the slow runaway is stopped by the watch (exit %d)' % rc)
    with h5py.File(os.path.join(out, 'coupling.h5'), 'r') as f:
        t_stop = f['/windows/time'][-1]
    check(t_stop < 0.3, 'at t = %.4g s, before the flume would have failed (0.30 s)' % t_stop)
    m_a = 1.5 * (1.0855 * 1000 * 0.3 ** 2 - 50) / 2
    rc, log, out = coupled(a, 'held', 'coupling.added_mass=[%.4g, 1000.0, 5.0]' % m_a, *explicit)
    check(rc == 0, 'with added mass [%.3g, 1000, 5] the explicit run goes to 0.5 s (exit %d)' % (m_a, rc))
    with h5py.File(os.path.join(out, 'dem.h5'), 'r') as f:
        vel = f['/caisson/velocity'][:]
    check(np.abs(vel[:, 0]).max() < 1e-6, 'and stays still sideways: |u| at most %.3g m/s (bound 1e-6)'
          % np.abs(vel[:, 0]).max())

    rc, log, out = coupled(a, 'implicit')
    check(rc == 0, 'implicit runs to the end, 3.5 s (exit %d)%s' % (rc, '' if rc == 0 else '\n' + log))
    check('the implicit scheme is not limited by it' in log, 'its start-up line says implicit is not limited')
    for f in ('flume.h5', 'dem.h5', 'coupling.h5'):
        check_finite(os.path.join(out, f), f)
    with h5py.File(os.path.join(out, 'flume.h5'), 'r') as f:
        res = float(f['/diagnostics'].attrs['volume_budget_residual'])
    check(abs(res) < 1e-10, 'water budget closed: residual %.2e of the volume (the moving walls are sources; '
          'bound 1e-10)' % res)
    with h5py.File(os.path.join(out, 'coupling.h5'), 'r') as f:
        w = f['/windows']
        t, dt, resid, it = w['time'][:], w['dt'][:], w['residual'][:], w['iterations'][:]
        unconverged = int(w.attrs['unconverged_windows'])
    tol = 1e-3 * G * dt  # coupling.tolerance (default 1e-3) x |g| x window
    check(abs(t[-1] - 3.5) < 1e-9, 'the windows reach 3.5 s (%.6g)' % t[-1])
    check(unconverged == 0 and np.all(resid <= tol), 'every window converged: %d unconverged, largest residual '
          '%.3g of its bound; %.2f passes a window, at most %d' % (unconverged, (resid / tol).max(), it.mean(),
                                                                   it.max()))
    with h5py.File(os.path.join(out, 'dem.h5'), 'r') as f:
        tc, pos, vel = f['/caisson/time'][:], f['/caisson/position'][:], f['/caisson/velocity'][:]
    m, inertia = 50.0, 50.0 * (0.4 ** 2 + 0.4 ** 2) / 12
    ke = 0.5 * m * (vel[:, 0] ** 2 + vel[:, 1] ** 2) + 0.5 * inertia * vel[:, 2] ** 2
    # Bounds. Settling (to 1 s): the net load F = 1570 N/m (below) on its springs sinks the caisson
    # by d = 0.648 mm; an undamped spring would turn at most F d / 2 = 0.51 J/m into motion, the
    # water takes most of it (measured 0.020 J/m at 0.02 s): bound F d / 2. In the waves (1 s on):
    # the caisson held in its springs moves at a few mm/s at most, against the incident wave's
    # energy over its width rho g H^2 / 8 B = 1000 9.81 0.08^2 / 8 0.4 = 3.1 J/m (linear theory):
    # measured 3.0e-5 J/m, bound 1e-4 of the wave's, 3.1e-4 J/m. A runaway grows without bound.
    settle, waves = tc <= 1.0, tc > 1.0
    f_net, d_static = (280 - 50) * G + 50 * G - 1177.2, 0.648e-3
    k = int(np.argmax(np.where(settle, ke, 0)))
    check(ke[k] < f_net * d_static / 2, 'settling: kinetic energy at most %.3g J/m at t = %.3g s (bound F d / 2 = '
          '%.3g J/m)' % (ke[k], tc[k], f_net * d_static / 2))
    e_wave = 1000 * G * 0.08 ** 2 / 8 * 0.4
    k = int(np.argmax(np.where(waves, ke, 0)))
    check(ke[k] < 1e-4 * e_wave, 'in the waves: kinetic energy at most %.3g J/m at t = %.3g s (bound %.3g J/m, 1e-4 '
          'of the wave energy over its width)' % (ke[k], tc[k], 1e-4 * e_wave))
    # The same net load on the same springs as the 280 kg caisson of coupled_caisson.toml (weight
    # plus the restraint 280 g = 2746.8 N/m, the buoyancy 1177 N/m): it settles as that caisson
    # did, -0.648 mm at 1 s (README, the coupler: stability, implicit); bound 5 %.
    y1 = float(np.interp(1.0, tc, pos[:, 1]))
    check(abs(y1 + 0.648e-3) < 0.05 * 0.648e-3, 'settles as the 280 kg caisson: y = %.4g mm at 1 s (-0.648, bound '
          '5 %%)' % (1e3 * y1))


TESTS = {'stiff_contact': stiff_contact, 'cfl_limit': cfl_limit, 'sloshing_violent': sloshing_violent,
         'caisson_displacement': caisson_displacement, 'breaking_wave': breaking_wave,
         'light_caisson': light_caisson}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('name', choices=sorted(TESTS))
    ap.add_argument('--bin', required=True)
    ap.add_argument('--out', required=True)
    a = ap.parse_args()
    a.out = os.path.join(a.out, a.name)
    os.makedirs(a.out, exist_ok=True)
    TESTS[a.name](a)
    if FAILED:
        print('%d checks failed' % len(FAILED))
        sys.exit(1)


if __name__ == '__main__':
    main()
