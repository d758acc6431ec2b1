"""Incident and reflected waves from gauges in a flume: the core of tools/wave_reflection.py.

Each gauge p at x_p records eta_p(t). At one frequency f (omega = 2 pi f, wavenumber k from
linear dispersion, omega^2 = g k tanh(k h)) its complex amplitude C_p (eta_p = Re C_p e^{i omega t})
is that of an incident wave travelling to +x and a reflected one travelling to -x,

    C_p = Z_I e^{-i k x_p} + Z_R e^{+i k x_p},
    eta = |Z_I| cos(k x - omega t - arg Z_I) + |Z_R| cos(k x + omega t + arg Z_R).

Two gauges: the 2 x 2 system solved exactly (Goda, Y. & Suzuki, Y. 1976, Estimation of incident
and reflected waves in random wave experiments, Proc. 15th ICCE, Honolulu, pp. 828-845). It is
singular when the spacing is a multiple of half a wavelength; Goda & Suzuki keep
0.05 < dx / L < 0.45. Three or more gauges: least squares over the gauges (Mansard, E.P.D. &
Funke, E.R. 1980, The measurement of incident and reflected spectra using a least squares method,
Proc. 17th ICCE, Sydney, pp. 154-172), who recommend x12 = L/10, L/6 < x13 < L/3 with x13 not
L/5 or 3L/10. Both are the same least-squares solution; with two gauges it is exact.

Heights come from the energy in a frequency band around 1/T: m0 = sum over the FFT bins of
|Z|^2 / 2; H = 2 sqrt(2 m0) (the height of a regular wave of that energy) and Hm0 = 4 sqrt(m0)
(the spectral height of a random sea). The record is cut to a whole number of periods and
resampled uniformly, so a regular wave of period T falls on one bin. Bins where the gauges
cannot separate the two waves (the singularity measure below under that of dx = 0.05 L) are left
out and counted.
"""
import math

import numpy as np

G = 9.81


def wavenumber(omega, depth, g=G):
    """k with omega^2 = g k tanh(k h) (linear dispersion), Newton from Eckart's estimate."""
    omega = float(omega)
    if omega <= 0:
        raise ValueError('frequency must be > 0')
    k0 = omega * omega / g
    k = k0 / math.sqrt(math.tanh(k0 * depth))
    for _ in range(50):
        t = math.tanh(k * depth)
        f = g * k * t - omega * omega
        df = g * t + g * k * depth * (1 - t * t)
        step = f / df
        k -= step
        if abs(step) < 1e-14 * k:
            break
    return k


def wavelength(period, depth, g=G):
    return 2 * math.pi / wavenumber(2 * math.pi / period, depth, g)


def separation(k, x):
    """How well gauges at x separate the two waves at wavenumber k, in [0, 1]:
    1 - |mean e^{2 i k x_p}|^2, the determinant of the normal equations over n^2. Two gauges:
    sin^2(k dx), zero at dx = n L / 2."""
    x = np.asarray(x, dtype=float)
    m = np.mean(np.exp(2j * k * x))
    return float(1 - abs(m) ** 2)


# Goda & Suzuki's lower limit, dx = 0.05 L: sin^2(2 pi 0.05)
SEPARATION_MIN = math.sin(2 * math.pi * 0.05) ** 2


def split(C, k, x):
    """Z_I, Z_R from the complex amplitudes C (one per gauge) at wavenumber k, gauges at x:
    exact for two gauges (Goda & Suzuki 1976), least squares for more (Mansard & Funke 1980)."""
    C = np.asarray(C, dtype=complex)
    x = np.asarray(x, dtype=float)
    if len(x) == 2:
        d = x[1] - x[0]
        # C1 e^{ikx1} ... written from gauge 1: C1 = a + b, C2 = a e^{-ikd} + b e^{ikd}
        a = (C[0] * np.exp(1j * k * d) - C[1]) / (2j * math.sin(k * d))
        b = (C[1] - C[0] * np.exp(-1j * k * d)) / (2j * math.sin(k * d))
        return a * np.exp(1j * k * x[0]), b * np.exp(-1j * k * x[0])
    A = np.column_stack([np.exp(-1j * k * x), np.exp(1j * k * x)])
    z, *_ = np.linalg.lstsq(A, C, rcond=None)
    return z[0], z[1]


def uniform_record(t, eta, period, window=None, per_period=64):
    """The record in [t0, t1] cut to a whole number of periods from t0, resampled to `per_period`
    samples a period (linear interpolation). Returns (t, eta (n, gauges), periods)."""
    t = np.asarray(t, dtype=float)
    eta = np.asarray(eta, dtype=float)
    if eta.ndim == 1:
        eta = eta[:, None]
    t0, t1 = (t[0], t[-1]) if window is None else window
    t0, t1 = max(t0, t[0]), min(t1, t[-1])
    periods = int(math.floor((t1 - t0) / period + 1e-9))
    if periods < 2:
        raise ValueError(f'the window {t0:g} to {t1:g} s holds {((t1 - t0) / period):.2f} periods of {period:g} s: '
                         'at least 2 are needed')
    n = periods * per_period
    tu = t0 + period * np.arange(n) / per_period
    eu = np.column_stack([np.interp(tu, t, eta[:, p]) for p in range(eta.shape[1])])
    return tu, eu, periods


class Result:
    """Incident and reflected heights, the band and the bins used."""

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def summary(self):
        s = (f"Hi = {self.Hi:.5g} m, Hr = {self.Hr:.5g} m, Kr = Hr/Hi = {self.Kr:.4f} "
             f"(Hm0: incident {self.Hm0_i:.5g} m, reflected {self.Hm0_r:.5g} m)\n"
             f"band {self.f_lo:.4g} to {self.f_hi:.4g} Hz ({self.bins} bins of {self.df:.4g} Hz"
             f"{f', {self.skipped} left out: the gauges cannot separate them' if self.skipped else ''}), "
             f"{self.periods} periods from t = {self.t0:g} s; at 1/T: L = {self.L:.4g} m, "
             f"spacings / L = {', '.join(f'{d:.3f}' for d in self.spacing_over_L)}, "
             f"method {self.method}")
        return s


def reflection(t, eta, x, period, depth, window=None, band=None, g=G, per_period=64):
    """Incident and reflected wave heights from gauge records eta (nt, ng) at positions x (ng >= 2).

    band: (f_lo, f_hi) in Hz; default 0.5/T to 1.5/T (the first harmonic; a bound second harmonic
    is no free wave and is left out). Raises ValueError when the gauges cannot separate the waves
    at 1/T (spacing within 0.05 L of a multiple of L/2); warnings (spacings outside the methods'
    recommended ranges) are in Result.warnings."""
    x = np.asarray(x, dtype=float)
    if len(x) < 2:
        raise ValueError('give at least two gauges')
    tu, eu, periods = uniform_record(t, eta, period, window, per_period)
    n = len(tu)
    spec = np.fft.rfft(eu, axis=0) * 2.0 / n  # complex amplitude of each bin, eta = Re C e^{i w t}
    spec[0] *= 0.5
    df = 1.0 / (periods * period)
    f = np.arange(spec.shape[0]) * df
    f_lo, f_hi = band if band is not None else (0.5 / period, 1.5 / period)
    k_T = wavenumber(2 * math.pi / period, depth, g)
    L = 2 * math.pi / k_T
    spacing = [abs(x[p] - x[0]) / L for p in range(1, len(x))]
    warnings = []
    sep = separation(k_T, x)
    if sep < SEPARATION_MIN:
        raise ValueError(
            f'the gauges at x = {", ".join(f"{v:g}" for v in x)} m cannot separate incident and reflected waves of '
            f'T = {period:g} s (L = {L:.4g} m): spacings / L = {", ".join(f"{d:.3f}" for d in spacing)}, within '
            '0.05 of a multiple of 1/2 (singular); Goda & Suzuki keep 0.05 < dx/L < 0.45')
    if len(x) == 2 and not 0.05 < spacing[0] % 0.5 < 0.45:
        warnings.append(f'dx / L = {spacing[0]:.3f} is outside Goda & Suzuki\'s 0.05 to 0.45')
    if len(x) == 3:
        x12, x13 = abs(x[1] - x[0]) / L, abs(x[2] - x[0]) / L
        if not (1 / 6 < x13 < 1 / 3) or abs(x13 - 0.2) < 0.01 or abs(x13 - 0.3) < 0.01:
            warnings.append(f'x13 / L = {x13:.3f}: Mansard & Funke recommend 1/6 < x13/L < 1/3, not 1/5 or 3/10')
        if abs(x12 - 0.1) > 0.05:
            warnings.append(f'x12 / L = {x12:.3f}: Mansard & Funke recommend about 1/10')
    m0_i = m0_r = 0.0
    bins = skipped = 0
    Zi = np.zeros(len(f), dtype=complex)
    Zr = np.zeros(len(f), dtype=complex)
    for m in range(1, len(f)):
        k = wavenumber(2 * math.pi * f[m], depth, g)
        in_band = f_lo <= f[m] <= f_hi
        if separation(k, x) < SEPARATION_MIN:
            skipped += in_band
            continue
        Zi[m], Zr[m] = split(spec[m], k, x)  # every bin, for the picture; the heights from the band
        if not in_band:
            continue
        m0_i += abs(Zi[m]) ** 2 / 2
        m0_r += abs(Zr[m]) ** 2 / 2
        bins += 1
    if bins == 0:
        raise ValueError(f'no frequency bin in the band {f_lo:g} to {f_hi:g} Hz')
    Hi, Hr = 2 * math.sqrt(2 * m0_i), 2 * math.sqrt(2 * m0_r)
    return Result(Hi=Hi, Hr=Hr, Kr=Hr / Hi if Hi > 0 else float('nan'), Hm0_i=4 * math.sqrt(m0_i),
                  Hm0_r=4 * math.sqrt(m0_r), f_lo=f_lo, f_hi=f_hi, df=df, bins=bins, skipped=skipped,
                  periods=periods, t0=tu[0], L=L, spacing_over_L=spacing, warnings=warnings,
                  method='Goda & Suzuki (1976), two gauges' if len(x) == 2 else
                  f'Mansard & Funke (1980), least squares over {len(x)} gauges',
                  f=f, Zi=Zi, Zr=Zr, t=tu, eta=eu)


def probe_reflection(f, gauges, period, depth, window=None):
    """reflection() of the gauges `gauges` (a slice or index list of /probes/x) of an open flume.h5."""
    t, eta, x = f['/probes/time'][:], f['/probes/eta'][:], f['/probes/x'][:]
    return reflection(t, eta[:, gauges], x[gauges], period, depth, window=window)


def transient_split(t, eta, x, depth, t1, dt=0.01, taper=2.0, g=G):
    """Right- and left-going complex spectra of a transient record (a packet that passes and is
    gone by t1): eta (nt, ng) at gauges x from t = 0 to t1 resampled at dt, the last `taper`
    seconds tapered by a half cosine, each bin split with its own wavenumber (split(); the bins
    the gauges cannot separate are NaN). Returns (f, Zi, Zr)."""
    x = np.asarray(x, dtype=float)
    tu = np.arange(0.0, t1, dt)
    eu = np.column_stack([np.interp(tu, t, np.asarray(eta)[:, p]) for p in range(len(x))])
    w = np.ones(len(tu))
    m = int(round(taper / dt))
    if m > 0:
        w[-m:] = 0.5 * (1 + np.cos(np.linspace(0, math.pi, m)))
    spec = np.fft.rfft(eu * w[:, None], axis=0)
    f = np.fft.rfftfreq(len(tu), dt)
    Zi = np.full(len(f), np.nan, dtype=complex)
    Zr = np.full(len(f), np.nan, dtype=complex)
    for b in range(1, len(f)):
        k = wavenumber(2 * math.pi * f[b], depth, g)
        if separation(k, x) >= SEPARATION_MIN:
            Zi[b], Zr[b] = split(spec[b], k, x)
    return f, Zi, Zr


def energy_ratio(f, Zi, Zr, f0, half_width):
    """sqrt(sum |Zi|^2 / sum |Zr|^2) over the separable bins within half_width (Hz) of f0: the
    reflection of what passed left-going and came back right-going, at f0."""
    sel = (np.abs(f - f0) <= half_width) & np.isfinite(Zi) & np.isfinite(Zr)
    if not sel.any():
        raise ValueError(f'no separable bin within {half_width:g} Hz of {f0:g} Hz')
    return float(math.sqrt(np.sum(np.abs(Zi[sel]) ** 2) / np.sum(np.abs(Zr[sel]) ** 2)))


def gauge_records(name):
    """(t, eta (nt, ng), x) of a flume.h5's gauges; ValueError naming the file when it has none."""
    import os
    import h5py
    if not os.path.exists(name):
        raise ValueError(f'{name}: no such file')
    with h5py.File(name, 'r') as f:
        if '/probes/eta' not in f:
            raise ValueError(f'{name}: no /probes/eta (a flume.h5 with gauges)')
        return f['/probes/time'][:], f['/probes/eta'][:], f['/probes/x'][:]


def finish_figure(fig, ax, title, out, legend_loc='best'):
    """The tools' figures of one axis: grid, legend, title, saved at 120 dpi to out (and said)."""
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc=legend_loc)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f'wrote {out}')
