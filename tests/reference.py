"""Independent (non-batlib) reference calculations used by the tests."""

from fractions import Fraction

import numpy as np

from batlib.units import GRAVITY


def _poly_mul(p, q):
    out = [Fraction(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def _integral_0_to(p, x):
    """Exact integral from 0 to x of sum p[k] s**k (rational arithmetic)."""
    return sum(c * x ** (k + 1) / (k + 1) for k, c in enumerate(p))


def exact_segment_properties(coefficients, x, weight_density):
    """m(x), x_c(x), I_c(x) and the slice term of a polynomial profile, exactly.

    The profile's printed coefficients (highest power first) are taken as exact
    rationals and R², R² s, R² s², R⁴ integrated in rational arithmetic, so the
    reference carries no quadrature or rounding error of its own until the
    final conversion to float.  Independent of batlib's Gauss-Legendre code.

    Returns
    -------
    mass, centroid, inertia (with the slices' R²/4 term), slices : ndarray
    """
    r = [Fraction(c) for c in coefficients[::-1]]       # lowest power first
    r2 = _poly_mul(r, r)
    r2s = [Fraction(0)] + r2
    r2s2 = [Fraction(0), Fraction(0)] + r2
    r4 = _poly_mul(r2, r2)
    rho = Fraction(weight_density) / Fraction(GRAVITY) * Fraction(np.pi)
    out = []
    for xi in np.atleast_1d(x):
        xi = Fraction(float(xi))
        s0, s1, s2, s4 = (_integral_0_to(p, xi) for p in (r2, r2s, r2s2, r4))
        if s0 == 0:
            out.append((0.0, 0.0, 0.0, 0.0))
            continue
        parallel = rho * (s2 - s1 * s1 / s0)
        slices = rho * s4 / 4
        out.append((float(rho * s0), float(s1 / s0), float(parallel + slices), float(slices)))
    return tuple(np.array(col) for col in zip(*out))


def lumped_loads(radius_fn, length, weight_density, x, a, delta_v_c, delta_omega, x_cm,
                 impulse, n=198_000):
    """V_i(x), M_i(x) by summing the momentum change of n thin slices.

    A direct, brute-force statement of the impulse-momentum balance of the
    segment [0, x]: each slice of mass dm at s changes velocity by
    dv(s) = delta_v_c + delta_omega (s - x_cm), and turns by delta_omega with
    its own inertia dm R²/4.  The cut carries -V and -M; the ball's impulse J
    acts at a when x >= a.  Midpoint rule, no mass-property formulas; the
    default n puts slice boundaries on every multiple of 0.1 in of a 33-in bat.
    """
    h = length / n
    s = (np.arange(n) + 0.5) * h
    r = radius_fn(s)
    dm = weight_density / GRAVITY * np.pi * r**2 * h
    dv = delta_v_c + delta_omega * (s - x_cm)
    shear, moment = [], []
    for xi in np.atleast_1d(x):
        inside = s < xi
        ball = impulse if (xi >= a and xi > 0) else 0.0
        p = np.sum(dm[inside] * dv[inside])                     # linear momentum change
        h_x = np.sum(dm[inside] * (s[inside] - xi) * dv[inside]
                     + dm[inside] * r[inside] ** 2 / 4 * delta_omega)  # about point x
        shear.append(-(p - ball))                               # -V + J = dp
        moment.append(-(h_x - (a - xi) * ball))                 # -M + (a-x) J = dH_x
    return np.array(shear), np.array(moment)
