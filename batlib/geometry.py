"""Chapter 2: the bat profile and the mass properties of a segment of the bat.

Coordinates
-----------
``x`` is the distance along the bat's axis from the knob (``x = 0``) to the
barrel end (``x = L``), in inches.  A *profile* gives the radius ``R(x)`` of
the round cross-section at ``x``, in inches.

The report builds its profiles from a cubic Bezier curve (eqs 2.1–2.6) whose
points, sampled at ``u = 0, 0.05, …, 1``, are fitted by a sixth-order
polynomial; only the fitted polynomials are printed (appendix,
"Multi Radius Matlab File").  :data:`REPORT_POLYNOMIALS` holds them.

Mass properties
---------------
For the segment ``[0, x]`` of a solid bat of mass density ``rho`` (mass per
volume, lbf·s²/in⁴) the mass per unit length is ``lambda(s) = rho*pi*R(s)**2``
and

* ``m(x)   = integral_0^x lambda(s) ds``                     (lbf·s²/in)
* ``x_c(x) = integral_0^x s*lambda(s) ds / m(x)``            (in)
* ``I_c(x) = integral_0^x lambda(s)*[(s - x_c(x))**2 + R(s)**2/4] ds``
  (lbf·s²·in), the moment of inertia about the axis through the segment's
  centroid perpendicular to the plane of the swing.  The ``R**2/4`` term is
  each thin circular slice's own moment of inertia about its diameter.

The ``"report"`` model reproduces the appendix: the integrand of ``I_c`` is
multiplied by 4 and the slice term is missing, ``I_c = 4*integral lambda*(s -
x_c(x))**2 ds`` (``eIc=4.*(pi*p).*(R.^2).*((s-Xc).^2)``).

Integrals are evaluated by 10-point Gauss–Legendre quadrature on sub-intervals
of at most 0.5 in, which is exact (to rounding) for ``R**2*s**2`` when ``R``
is a polynomial of degree up to 8 and accurate to ~1e-15 relative for the
``R**4`` term and any smooth profile.

Examples
--------
The report's optimized profile, with the appendix's maple density:

>>> import batlib
>>> from batlib.units import mass_to_ounces
>>> prof = batlib.get_profile("optimized")
>>> round(float(prof.radius(0.0)), 6), round(float(prof.radius(33.0)), 6)
(0.494134, 1.377911)
>>> bat = batlib.bat_properties(prof, wood_density=0.0257)
>>> round(mass_to_ounces(bat.mass), 2), round(bat.centroid, 2)
(44.52, 22.27)
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Callable

import numpy as np

from . import _validation as _v
from .units import weight_to_mass

#: Length of every report bat, in inches.
BAT_LENGTH = 33.0

#: The report's four radius profiles R(x) (in, with x in in), as sixth-order
#: polynomial coefficients, highest power first, exactly as printed in the
#: appendix ("Multi Radius Matlab File"; the optimized profile also in the
#: "Optimized Bat Profile Matlab File").  ``"uniform"`` is R = 1 in.
REPORT_POLYNOMIALS = {
    "uniform": (1.0,),
    "profile1": (-0.000000006140426, 0.000000839928030, -0.000041249730941,
                 0.000861244322699, -0.006473709105308, 0.0176313232063888,
                 0.747225117504286),
    "optimized": (-0.000000018643270, 0.000002319441497, -0.000105679130514,
                  0.002074655511460, -0.015015868091148, 0.039733136102260,
                  0.494134257928135),
    "profile2": (-0.000000026633242, 0.000003313487858, -0.000150970186605,
                 0.002963793590510, -0.021451240148963, 0.056761623044167,
                 0.241620368530675),
}

#: Human-readable labels of the report's profiles, in the report's order.
PROFILE_LABELS = {
    "uniform": "Uniform bat",
    "profile1": "Profile 1",
    "optimized": "Optimized profile",
    "profile2": "Profile 2",
}

#: Weight densities (lbf/in³) used in the appendix: 0.0257 in the script
#: labelled MAPLE, 0.01987 in the scripts labelled ASH and in the multi-profile
#: script.
REPORT_DENSITIES = {"maple": 0.0257, "ash": 0.01987}

_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(10)
_MAX_SUBINTERVAL = 0.5  # in


# ---------------------------------------------------------------- Bezier curve
def blending_functions(u):
    """Cubic Bezier blending functions B0..B3 (report eqs 2.1–2.4).

    Parameters
    ----------
    u : float or array_like
        Curve parameter, dimensionless, in [0, 1].

    Returns
    -------
    numpy.ndarray
        Array of shape ``(4,) + shape(u)``: ``B0 = (1-u)**3``,
        ``B1 = 3u(1-u)**2``, ``B2 = 3u**2(1-u)``, ``B3 = u**3``.

    Raises
    ------
    ValueError
        If any ``u`` lies outside [0, 1] or is not finite.

    Notes
    -----
    The report says ``u`` runs "from 0 to L"; it runs from 0 to 1 (the
    blending functions are a partition of unity only there).

    Examples
    --------
    >>> from batlib.geometry import blending_functions
    >>> blending_functions(0.5).tolist()
    [0.125, 0.375, 0.375, 0.125]
    """
    u = _v.in_closed_interval("u", u, 0.0, 1.0)
    w = 1.0 - u
    return np.stack([w**3, 3.0 * u * w**2, 3.0 * u**2 * w, u**3])


def _control_array(control_points):
    p = _v.as_float_array("control_points", control_points)
    if p.shape != (4, 2):
        raise ValueError("control_points must have shape (4, 2): four (x, y) points "
                         f"in inches, got shape {p.shape}")
    return p


def bezier_curve(control_points, u):
    """Points of a cubic Bezier curve (report eqs 2.5–2.6).

    Parameters
    ----------
    control_points : array_like, shape (4, 2)
        ``(x, y)`` of the end point P0, the control points P1 and P2 and the
        end point P3, in inches (x along the bat, y the radius).
    u : float or array_like
        Curve parameter in [0, 1].

    Returns
    -------
    x, y : numpy.ndarray
        Coordinates of the curve points, in inches, each of shape ``shape(u)``.

    Raises
    ------
    ValueError
        If ``control_points`` is not of shape (4, 2) or ``u`` is outside [0, 1].

    Examples
    --------
    >>> from batlib.geometry import bezier_curve
    >>> x, y = bezier_curve([[0, 0.5], [11, 0.5], [22, 1.3], [33, 1.3]], [0, 1])
    >>> x.tolist(), y.tolist()
    ([0.0, 33.0], [0.5, 1.3])
    """
    p = _control_array(control_points)
    b = blending_functions(u)
    x = np.tensordot(p[:, 0], b, axes=1)
    y = np.tensordot(p[:, 1], b, axes=1)
    return x, y


def report_sample_parameters(step=0.05):
    """The curve parameters the report samples: ``u = 0, step, …, 1``.

    Parameters
    ----------
    step : float, optional
        Parameter step, dimensionless, in (0, 1].  The report uses 0.05,
        which gives 21 points (the report's text says 20).

    Returns
    -------
    numpy.ndarray
        The parameters, from 0 to 1 inclusive.

    Raises
    ------
    ValueError
        If ``step`` is not in (0, 1].
    """
    step = _v.positive("step", step)
    if step > 1.0:
        raise ValueError(f"step must lie in (0, 1], got {step!r}")
    n = int(round(1.0 / step))
    return np.linspace(0.0, 1.0, n + 1)


def fit_polynomial(control_points, degree=6, step=0.05):
    """Fit a polynomial R(x) to a Bezier curve, as the report did.

    The curve is sampled at ``u = 0, step, …, 1`` and a polynomial of the
    given degree is fitted to the points ``(x(u), y(u))`` by least squares
    (MATLAB's ``polyfit``).

    Parameters
    ----------
    control_points : array_like, shape (4, 2)
        Bezier control points ``(x, y)`` in inches.
    degree : int, optional
        Degree of the polynomial; the report uses 6.
    step : float, optional
        Parameter step; the report uses 0.05 (21 points).

    Returns
    -------
    numpy.ndarray
        Coefficients, highest power first, of ``R(x)`` (in) in powers of
        ``x`` (in).

    Raises
    ------
    ValueError
        If ``degree`` is negative or not smaller than the number of points.
    """
    if not isinstance(degree, (int, np.integer)) or isinstance(degree, bool):
        raise TypeError(f"degree must be an integer, got {type(degree).__name__}")
    u = report_sample_parameters(step)
    if not 0 <= degree < u.size:
        raise ValueError(f"degree must lie in [0, {u.size - 1}] for {u.size} points, "
                         f"got {degree}")
    x, y = bezier_curve(control_points, u)
    return np.polyfit(x, y, degree)


def fit_control_points(coefficients, *, zero_slope=True, length=BAT_LENGTH, initial=None,
                       degree=6, step=0.05):
    """Recover Bezier control points from a printed polynomial profile.

    Finds the control points whose Bezier curve, sampled and fitted by the
    report's procedure (:func:`fit_polynomial`), gives back the polynomial
    ``coefficients``, by nonlinear least squares on the radius at 331
    stations over ``[0, L]``.  The end points sit at ``x = 0`` and
    ``x = L``.

    Parameters
    ----------
    coefficients : array_like
        Polynomial coefficients of R(x), highest power first (in, x in in).
    zero_slope : bool, optional
        If True (the constraint the report's text states), each end point
        and its neighbouring control point share the same y, leaving four
        unknowns ``(y0, x1, x2, y3)``.  If False, the interior control
        points are free: six unknowns ``(y0, x1, y1, x2, y2, y3)``.
    length : float, optional
        Bat length L, in.
    initial : array_like, optional
        Starting guess for the unknowns, in the order above.  Default: the
        printed end radii and interior x at L/3 and 2L/3.
    degree, step : optional
        The fitting procedure's polynomial degree and parameter step.

    Returns
    -------
    control_points : numpy.ndarray, shape (4, 2)
        Recovered ``(x, y)`` of P0..P3, in.
    max_radius_error : float
        Largest difference, in inches, over ``[0, L]`` between the refitted
        and the given polynomial.

    Raises
    ------
    ValueError
        If ``coefficients`` is empty or not finite, or ``length`` is not
        positive.
    """
    from scipy.optimize import least_squares

    c = _v.as_float_array("coefficients", coefficients)
    if c.ndim != 1 or c.size == 0:
        raise ValueError("coefficients must be a non-empty 1-D sequence")
    length = _v.positive("length", length, "in")
    xs = np.linspace(0.0, length, 331)
    target = np.polyval(c, xs)

    def points(p):
        if zero_slope:
            y0, x1, x2, y3 = p
            return np.array([[0.0, y0], [x1, y0], [x2, y3], [length, y3]])
        y0, x1, y1, x2, y2, y3 = p
        return np.array([[0.0, y0], [x1, y1], [x2, y2], [length, y3]])

    if initial is None:
        r0, r1 = target[0], target[-1]
        initial = ([r0, length / 3, 2 * length / 3, r1] if zero_slope
                   else [r0, length / 3, r0, 2 * length / 3, r1, r1])

    def residual(p):
        return np.polyval(fit_polynomial(points(p), degree=degree, step=step), xs) - target

    sol = least_squares(residual, np.asarray(initial, float), xtol=1e-15, ftol=1e-15,
                        gtol=1e-15, max_nfev=2000)
    return points(sol.x), float(np.max(np.abs(sol.fun)))


# ---------------------------------------------------------------- profiles
@dataclasses.dataclass(frozen=True)
class Profile:
    """A bat's radius profile R(x).

    Build one with :meth:`polynomial`, :meth:`uniform`, :meth:`from_bezier`
    or :meth:`from_function`, or get a report profile with
    :func:`get_profile`.

    Parameters
    ----------
    name : str
        Label used in plots and legends.
    coefficients : tuple of float or None
        Polynomial coefficients of R(x), highest power first; R in inches,
        x in inches.  Either this or ``function`` is given.
    function : callable or None
        A vectorised function mapping x (in, array) to R (in, array).
    length : float
        Length L of the bat, in inches.
    """

    name: str
    coefficients: tuple | None = None
    function: Callable | None = None
    length: float = BAT_LENGTH

    def __post_init__(self):
        if (self.coefficients is None) == (self.function is None):
            raise ValueError("Profile needs exactly one of coefficients or function")
        _v.positive("length", self.length, "in")
        if self.coefficients is not None:
            c = _v.as_float_array("coefficients", self.coefficients)
            if c.ndim != 1 or c.size == 0:
                raise ValueError("coefficients must be a non-empty 1-D sequence")
            object.__setattr__(self, "coefficients", tuple(float(v) for v in c))
        elif not callable(self.function):
            raise TypeError("function must be callable: x (in) -> R (in)")
        object.__setattr__(self, "length", float(self.length))

    # constructors -------------------------------------------------------
    @classmethod
    def polynomial(cls, coefficients, name="polynomial", length=BAT_LENGTH):
        """Profile from polynomial coefficients of R(x), highest power first (in)."""
        return cls(name=name, coefficients=tuple(np.ravel(coefficients)), length=length)

    @classmethod
    def uniform(cls, radius=1.0, name="uniform", length=BAT_LENGTH):
        """Cylindrical profile of constant radius (in)."""
        r = _v.positive("radius", radius, "in")
        return cls(name=name, coefficients=(r,), length=length)

    @classmethod
    def from_bezier(cls, control_points, name="bezier", degree=6, step=0.05,
                    length=None):
        """Profile fitted to a Bezier curve by the report's procedure.

        See :func:`fit_polynomial`.  ``length`` defaults to the x of the last
        control point.
        """
        p = _control_array(control_points)
        coeffs = fit_polynomial(p, degree=degree, step=step)
        return cls(name=name, coefficients=tuple(coeffs),
                   length=float(p[3, 0]) if length is None else length)

    @classmethod
    def from_function(cls, function, name="custom", length=BAT_LENGTH):
        """Profile from a vectorised function x (in) -> R (in)."""
        return cls(name=name, function=function, length=length)

    # evaluation ---------------------------------------------------------
    def radius(self, x):
        """Radius R(x), in inches, at distances ``x`` (in) from the knob.

        Parameters
        ----------
        x : float or array_like
            Positions along the bat, in inches.

        Returns
        -------
        numpy.ndarray
            Radius in inches, same shape as ``x``.
        """
        x = np.asarray(x, dtype=float)
        if self.coefficients is not None:
            return np.polyval(self.coefficients, x)
        r = np.asarray(self.function(x), dtype=float)
        return np.broadcast_to(r, x.shape).copy() if r.shape != x.shape else r


def get_profile(profile):
    """Return a :class:`Profile` for a report profile name or a user profile.

    Parameters
    ----------
    profile : str, Profile or callable
        One of ``"uniform"``, ``"profile1"``, ``"optimized"``, ``"profile2"``;
        a :class:`Profile`; or a vectorised function x (in) -> R (in) over
        a bat of length 33 in.

    Returns
    -------
    Profile

    Raises
    ------
    ValueError
        If the name is not one of the report's profiles.
    TypeError
        If ``profile`` is none of the accepted types.
    """
    if isinstance(profile, Profile):
        return profile
    if isinstance(profile, str):
        _v.choice("profile", profile, REPORT_POLYNOMIALS)
        return _report_profile(profile)
    if callable(profile):
        return Profile.from_function(profile)
    raise TypeError("profile must be a report profile name "
                    f"{sorted(REPORT_POLYNOMIALS)}, a Profile or a callable, "
                    f"got {type(profile).__name__}")


@functools.lru_cache(maxsize=None)
def _report_profile(name):
    return Profile(name=PROFILE_LABELS[name], coefficients=REPORT_POLYNOMIALS[name])


def stations(length=BAT_LENGTH, dx=0.1):
    """Stations along the bat: 0, dx, 2 dx, …, L (in).

    When ``dx`` does not divide ``L`` the spacing is reduced to
    ``L / ceil(L/dx)`` so that both ends are stations.

    Parameters
    ----------
    length : float
        Bat length L, in inches.
    dx : float
        Station spacing, in inches, in (0, L].

    Returns
    -------
    numpy.ndarray
        Station positions in inches.

    Raises
    ------
    ValueError
        If ``dx`` is not in (0, L].
    """
    length = _v.positive("length", length, "in")
    dx = _v.positive("dx", dx, "in")
    if dx > length:
        raise ValueError(f"dx must lie in (0, {length:g}] in (the bat length), got {dx!r}")
    n = int(np.ceil(length / dx - 1e-9))
    return np.linspace(0.0, length, n + 1)


# ---------------------------------------------------------------- mass properties
@dataclasses.dataclass(frozen=True)
class MassProperties:
    """Mass properties of the segment [0, x] of a bat, for each ``x``.

    Attributes
    ----------
    x : numpy.ndarray
        Segment end positions, in inches.
    mass : numpy.ndarray
        Segment mass m(x), in lbf·s²/in.
    centroid : numpy.ndarray
        Segment centre of mass x_c(x), in inches from the knob (0 where
        the segment is empty, its limit as x -> 0).
    inertia : numpy.ndarray
        Segment moment of inertia about its own centroid, I_c(x), in
        lbf·s²·in.
    """

    x: np.ndarray
    mass: np.ndarray
    centroid: np.ndarray
    inertia: np.ndarray


@dataclasses.dataclass(frozen=True)
class BatProperties:
    """Mass properties of a whole bat.

    Attributes
    ----------
    mass : float
        Bat mass, lbf·s²/in.
    centroid : float
        Centre of mass (balance point) from the knob, in.
    inertia : float
        Moment of inertia about the centre of mass, lbf·s²·in.
    length : float
        Bat length, in.
    """

    mass: float
    centroid: float
    inertia: float
    length: float

    def inertia_about(self, pivot):
        """Moment of inertia about an axis at ``pivot`` in from the knob (lbf·s²·in).

        Parallel-axis theorem: ``I_c + m (x_c - pivot)**2``.
        """
        pivot = _v.as_float_array("pivot", pivot)
        return self.inertia + self.mass * (self.centroid - pivot) ** 2


MODELS = ("corrected", "report")


def _check_radius(profile, r, where):
    bad = ~np.isfinite(r) | (r <= 0.0)
    if np.any(bad):
        i = np.flatnonzero(bad.ravel())[0]
        raise ValueError(
            f"profile radius must be positive and finite on [0, {profile.length:g}] in; "
            f"{profile.name!r} gives R = {r.ravel()[i]!r} in at x = {where.ravel()[i]:.6g} in")


def _moments(profile, x):
    """Cumulative integrals of R², R² s, R² s², R⁴ from 0 to each x (sorted)."""
    edges = np.concatenate([[0.0], x])
    lengths = np.diff(edges)
    nsub = np.maximum(1, np.ceil(lengths / _MAX_SUBINTERVAL - 1e-12).astype(int))
    owner = np.repeat(np.arange(lengths.size), nsub)
    k = np.arange(nsub.sum()) - np.repeat(np.cumsum(nsub) - nsub, nsub)
    h = lengths[owner] / nsub[owner]
    start = edges[owner] + k * h
    nodes = start[:, None] + 0.5 * h[:, None] * (_GL_NODES + 1.0)
    weights = 0.5 * h[:, None] * _GL_WEIGHTS
    r = profile.radius(nodes)
    _check_radius(profile, r, nodes)
    r2 = r * r
    per_sub = np.stack([(weights * r2).sum(1), (weights * r2 * nodes).sum(1),
                        (weights * r2 * nodes**2).sum(1), (weights * r2 * r2).sum(1)])
    per_interval = np.zeros((4, lengths.size))
    np.add.at(per_interval, (slice(None), owner), per_sub)
    return np.cumsum(per_interval, axis=1)


def mass_properties(profile, x, wood_density=0.0257, *, model="corrected"):
    """Mass, centroid and centroidal moment of inertia of the segment [0, x].

    Parameters
    ----------
    profile : str, Profile or callable
        The bat's radius profile (see :func:`get_profile`).
    x : float or array_like
        End(s) of the segment, in inches, in [0, L].
    wood_density : float, optional
        Weight density of the wood, lbf/in³ (mass density is this divided by
        386.4 in/s²).  Default 0.0257, the appendix's "maple" value.
    model : {"corrected", "report"}, optional
        ``"corrected"``: ``I_c`` includes each slice's own rotary inertia
        ``R**2/4`` per unit mass.  ``"report"``: the appendix's integrand,
        4 times the parallel-axis term and no slice term.

    Returns
    -------
    MassProperties
        Arrays of the same shape as ``x``.

    Raises
    ------
    ValueError
        If ``x`` is outside [0, L], ``wood_density`` is not positive, the
        model is unknown, or the radius is not positive on [0, max(x)].

    Examples
    --------
    A uniform cylinder: m = rho pi R² x, x_c = x/2, I_c = m (x²/12 + R²/4).

    >>> import numpy as np
    >>> from batlib.geometry import mass_properties
    >>> p = mass_properties("uniform", 33.0, wood_density=386.4 / np.pi)
    >>> round(float(p.mass), 12), round(float(p.centroid), 12)
    (33.0, 16.5)
    >>> round(float(p.inertia), 9) == round(33.0 * (33.0**2 / 12 + 0.25), 9)
    True
    """
    prof = get_profile(profile)
    _v.choice("model", model, MODELS)
    density = _v.positive("wood_density", wood_density, "lbf/in^3")
    xa = _v.in_closed_interval("x", x, 0.0, prof.length, "in")
    flat = xa.ravel()
    order = np.argsort(flat, kind="stable")
    s0, s1, s2, s4 = _moments(prof, flat[order])
    rho = weight_to_mass(density) * np.pi
    mass = rho * s0
    with np.errstate(invalid="ignore", divide="ignore"):
        centroid = np.where(s0 > 0, s1 / np.where(s0 > 0, s0, 1.0), 0.0)
    parallel = rho * (s2 - s1 * centroid)  # = integral lambda (s - x_c)^2 ds
    parallel = np.maximum(parallel, 0.0)  # rounding at x -> 0
    if model == "corrected":
        inertia = parallel + rho * s4 / 4.0
    else:
        inertia = 4.0 * parallel
    out = np.empty((3, flat.size))
    out[:, order] = np.stack([mass, centroid, inertia])
    shape = xa.shape
    return MassProperties(x=xa, mass=out[0].reshape(shape), centroid=out[1].reshape(shape),
                          inertia=out[2].reshape(shape))


def bat_properties(profile, wood_density=0.0257, *, model="corrected"):
    """Mass properties of the whole bat (the segment [0, L]).

    Parameters
    ----------
    profile : str, Profile or callable
        The bat's radius profile (see :func:`get_profile`).
    wood_density : float, optional
        Weight density of the wood, lbf/in³.
    model : {"corrected", "report"}, optional
        See :func:`mass_properties`.

    Returns
    -------
    BatProperties
        Mass (lbf·s²/in), centroid (in from the knob), centroidal moment of
        inertia (lbf·s²·in) and length (in).

    Raises
    ------
    ValueError
        As :func:`mass_properties`.
    """
    prof = get_profile(profile)
    p = mass_properties(prof, prof.length, wood_density, model=model)
    return BatProperties(mass=float(p.mass), centroid=float(p.centroid),
                         inertia=float(p.inertia), length=prof.length)
