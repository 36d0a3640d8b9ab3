"""The swinging, flexible bat struck by a real ball (after Nathan 2000).

Model
-----
The bat is the free–free Timoshenko beam of :mod:`batlib.beam`; its motion
is the sum of its two rigid-body modes and ``n_modes`` flexible modes, each
mass-normalised: ``w(x, t) = sum_k phi_k(x) eta_k(t)``.  The ball
(:class:`batlib.Ball`) touches the bat at ``a``; its compression is
``u = w(a, t) - y_ball(t)`` and the contact force ``F(u)`` (Nathan's
hysteretic law) pushes the bat back (−y) and the ball forward (+y):

* ``eta_k'' + g omega_k eta_k' + omega_k**2 eta_k = -F phi_k(a)``  (each mode;
  ``g`` the modal loss factor, 0 by default),
* ``m_b y_ball'' = +F``.

The force enters the beam through the element's own shape functions at
``a`` (a consistent point load), so ``a`` need not be a node, and the
compression is measured with the same functions at the same point.

Initial state: the bat turns rigidly at ``omega`` about the point ``d``
behind the knob (every point moves at ``(d + x) omega``), undeformed; the
ball arrives at ``v_ball``.  The rotation during the few milliseconds
computed (about 0.25 rad at 50 rad/s over 5 ms) is ignored, and so are
gravity and the centrifugal stiffening of the swing.

The hands
---------
``grip`` (a :class:`batlib.Grip`) puts the batter's hands on the handle:
their masses, springs and dashpots join the beam (:mod:`batlib.grip`), the
damping is no longer proportional, and the bat and hands are stepped on the
lowest ``n_modes + 2 + (hand masses)`` undamped modes of the coupled system
with their full modal damping matrix (:mod:`batlib._modal`).  The arm, the
hands' last link, moves with the swing; the gripped bat is therefore solved
in the frame of the undisturbed swing (bat at rest, ball at the relative
speed ``v_ball - (d + a) omega``) and the swing added back to the ball's
and the bat's velocities.  Its energies are those of that frame.

Time integration
----------------
Fixed steps of ``dt`` (1/200 of the ball's contact time on a rigid wall at
the fastest approach speed: 4.94 µs at the report's defaults).  The
structure is advanced exactly for a force constant over the step (each mode
of the free bat by its own 2 × 2 map; the gripped bat by the exponential of
its state matrix); that force is the *discrete gradient* of the ball's
work function, ``F = [P(u_{n+1}) - P(u_n)] / (u_{n+1} - u_n)``, solved by a
safeguarded Newton iteration (``u_{n+1}`` is affine in ``F``).  The work the
force does on ball and bat in a step then equals exactly the change of the
ball's stored energy plus its hysteresis loss, so without damping the
energy balance closes to the solver's tolerance, and linear and angular
momentum are conserved to rounding.  Once the ball has left, the free
vibration is evaluated in closed form (each free-free mode's damped
oscillation; for the gripped bat, the eigen-solution of its damped state
matrix), vectorised over sample times about every 4 µs to ``duration``;
re-contact is detected and integrated, and reported as ``recontact``.  Each
impact of a sweep keeps its own contact bookkeeping and its own samples,
so it gets what it gets alone (:mod:`batlib._stepping`).

Stresses
--------
Bending moment ``M = -E I theta_x`` at the nodes (:mod:`batlib.beam`), sign
as in :mod:`batlib.loads`; bending stress at the ball-side outer fibre
``sigma = 4 M / (pi R**3)``, tension positive.  Near the contact point the
modal sum converges slowly (the point load makes a kink in ``M``); away from
it, on the handle above all, 20 modes are plenty.

Examples
--------
The report's central case, the optimized maple bat struck at 27 in:

>>> import batlib
>>> r = batlib.flexible_impact("optimized", 27.0)
>>> round(float(r.v_out)), round(float(r.contact_time) * 1e3, 2), round(float(r.peak_force))
(2337, 1.01, 10891)
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import _modal, _stepping
from ._modal import structure
from . import _validation as _v
from .ball import Ball, ball_on_wall
from .beam import beam_system
from .grip import Grip
from .inputs import REPORT_INPUTS
from .materials import SUGAR_MAPLE

__all__ = ["EnergySplit", "FlexibleImpact", "flexible_impact"]

_STEPS_PER_CONTACT = 200
_FREE_STEP = 4e-6   # s, sampling of the free vibration after the ball has left
_MEMORY_CHUNK = 4_000_000   # floats per block of the stress evaluation
# True: step the free phase too, step by step with the exact one-step map, instead of
# its closed form (the reference the tests check the closed form against)
_STEP_FREE_PHASE = False


@dataclasses.dataclass(frozen=True)
class EnergySplit:
    """Where the initial kinetic energy goes (at the end of ``duration``), in·lbf.

    For a gripped bat every term is counted in the frame of the undisturbed
    swing (the arm at rest); for a free bat, in the ground frame.

    Attributes
    ----------
    initial : numpy.ndarray (S)
        Kinetic energy of ball and bat before impact.
    ball : numpy.ndarray (S)
        The ball's kinetic energy.
    bat_rigid : numpy.ndarray (S)
        The bat's rigid-body (translation and rotation) kinetic energy.
    vibration : numpy.ndarray (S)
        The bat's vibration energy (kinetic + strain) left at ``duration``.
    ball_loss : numpy.ndarray (S)
        The ball's hysteresis loss, ``(1 - e0**2)`` of its loading work.
    damping : numpy.ndarray (S)
        Energy the wood's modal damping has dissipated (0 when ``damping = 0``).
    ball_stored : numpy.ndarray (S)
        Elastic energy still in the ball (0 once it has left).
    hands : numpy.ndarray (S)
        Energy in the hands at ``duration`` (their kinetic energy, skin
        included, and their springs'); 0 for a free bat.
    hand_loss : numpy.ndarray (S)
        Work of the hands' dashpots (exact over each step); 0 for a free bat.
    """

    initial: np.ndarray
    ball: np.ndarray
    bat_rigid: np.ndarray
    vibration: np.ndarray
    ball_loss: np.ndarray
    damping: np.ndarray
    ball_stored: np.ndarray
    hands: np.ndarray
    hand_loss: np.ndarray

    @property
    def closure(self):
        """Relative mismatch of the balance: (sum of parts - initial) / initial."""
        parts = (self.ball + self.bat_rigid + self.vibration + self.ball_loss + self.damping
                 + self.ball_stored + self.hands + self.hand_loss)
        return (parts - self.initial) / self.initial


@dataclasses.dataclass(frozen=True)
class FlexibleImpact:
    """Result of :func:`flexible_impact`.

    Arrays marked *(S)* have the broadcast shape of ``a``; *(S, n)* add the
    stations ``x``; *(T, n)* and *(T,)* are over the history times ``t``
    (a single impact, or ``history=True``; otherwise ``None``).

    Attributes
    ----------
    a : numpy.ndarray (S)
        Impact point, in from the knob.
    v_out : numpy.ndarray (S)
        Ball velocity after it leaves, in/s (positive: away from the bat).
    omega_out : numpy.ndarray (S)
        The bat's rigid-body angular velocity after the impact, rad/s.
    contact_time : numpy.ndarray (S)
        Time from first touch until the ball first leaves, s (``duration``
        if it never does).
    recontact : numpy.ndarray (S)
        When the ball touches the bat again after leaving, s after first
        contact; NaN if it does not within ``duration``.
    peak_force : numpy.ndarray (S)
        Largest contact force, lbf.
    impulse : numpy.ndarray (S)
        Impulse of the ball on the bat, lbf·s (negative: it pushes the bat
        back, as ``J`` in :mod:`batlib.dynamics`).
    x : numpy.ndarray (n,)
        Stations (the finite-element nodes), in from the knob.
    radius : numpy.ndarray (n,)
        Radius at the stations, in.
    stress_envelope : numpy.ndarray (S, n)
        Largest ``|bending stress|`` at the outer fibre over ``[0, duration]``,
        psi.
    time_of_max : numpy.ndarray (S, n)
        When that largest value occurs, s after first contact.
    energy : EnergySplit or None
        The energy balance, in·lbf; None when solved with ``energy=False``.
    t : numpy.ndarray (T,) or None
        History times, s.
    force : numpy.ndarray (S, T) or None
        Contact force at the history times, lbf.
    moment : numpy.ndarray (S, T, n) or None
        Bending moment, lbf·in, sign as in :mod:`batlib.loads`.
    bending_stress : numpy.ndarray (S, T, n) or None
        Bending stress at the ball-side outer fibre, psi, tension positive.
    handle_velocity : numpy.ndarray (S, T, n) or None
        Transverse velocity of every station minus its velocity before the
        impact, in/s.
    modal_displacement, modal_velocity : numpy.ndarray (S, K)
        The bat's modal coordinates and their rates at ``duration``, for the
        ``K = n_modes + 2`` mass-normalised free-free modes of ``modes`` (the
        two rigid-body modes first), in the ground frame; for a gripped bat,
        the projection of its motion on them.
    modes : _BeamSystem
        The finite-element model used (nodes, mass matrix, modes).
    grip : Grip or None
        The hands used; None for a free bat.
    time_step : float
        The time step used, s.
    modal_exit : numpy.ndarray (S, 2, K) or None
        The bat's free-free modal coordinates (``[:, 0]``) and rates
        (``[:, 1]``) at the end of the step in which the ball first leaves
        (``contact_time``; at ``duration`` if it never does), as
        ``modal_displacement`` and ``modal_velocity`` are at ``duration``.
    """

    a: np.ndarray
    v_out: np.ndarray
    omega_out: np.ndarray
    contact_time: np.ndarray
    recontact: np.ndarray
    peak_force: np.ndarray
    impulse: np.ndarray
    x: np.ndarray
    radius: np.ndarray
    stress_envelope: np.ndarray
    time_of_max: np.ndarray
    energy: EnergySplit | None
    t: np.ndarray | None
    force: np.ndarray | None
    moment: np.ndarray | None
    bending_stress: np.ndarray | None
    handle_velocity: np.ndarray | None
    modal_displacement: np.ndarray
    modal_velocity: np.ndarray
    modes: object = dataclasses.field(repr=False)
    grip: Grip | None = None
    time_step: float = float("nan")
    modal_exit: np.ndarray | None = None

    @property
    def modal_energy(self):
        """Energy in each free-free bending mode when the ball leaves, in·lbf.

        ``E_k = (eta_k'**2 + omega_k**2 eta_k**2) / 2`` for the mass-normalised
        free-free bending modes ``k = 1 ... n_modes`` of ``modes`` (rigid-body
        modes left out), at the end of the step in which the ball first
        leaves (:attr:`modal_exit`).  For a free bat these are the bat's own
        modes: undamped and with no re-contact, they sum to
        ``energy.vibration`` and keep it to ``duration``.  For a gripped bat
        the bat's nodal motion (displacements and rotations ``q``, the hands'
        masses left out) is projected on the free-free modes,
        ``eta = Phi^T M q`` with ``M`` the bat's own mass matrix: each
        ``E_k`` is then the energy the bat would ring with in mode k if the
        hands let go at that instant.  Their sum is the vibration energy of
        the part of the bat's motion the kept modes span, not the held bat's
        energy (the hands' springs and skin hold some; ``energy.hands``).

        Returns
        -------
        numpy.ndarray (S, n_modes)
            in·lbf, one column per bending mode in order of frequency.

        Raises
        ------
        ValueError
            If the result carries no exit state (built without it).
        """
        if self.modal_exit is None:
            raise ValueError("modal_exit: this result has no modal state at the ball's exit")
        w = self.modes.omega[2:]
        eta, rate = self.modal_exit[..., 0, 2:], self.modal_exit[..., 1, 2:]
        return 0.5 * (rate**2 + (w * eta) ** 2)

    def force_at(self, t):
        """Contact force at times ``t`` (s), interpolated in the history, lbf.

        Parameters
        ----------
        t : float or array_like
            Times after first contact, s.

        Returns
        -------
        numpy.ndarray
            Force, lbf, shape ``S + shape(t)``.

        Raises
        ------
        ValueError
            If the result has no history (a sweep without ``history=True``).
        """
        if self.t is None:
            raise ValueError("history must be True to interpolate the force of a sweep")
        t = np.asarray(t, float)
        f = self.force.reshape(-1, self.t.size)
        out = np.stack([np.interp(t, self.t, row, right=0.0) for row in f])
        return out.reshape(self.a.shape + t.shape)


def flexible_impact(profile, a, *, ball=None, v_ball=REPORT_INPUTS["v_ball"],
                    omega=REPORT_INPUTS["omega"], d=REPORT_INPUTS["d"],
                    youngs_modulus=SUGAR_MAPLE.modulus_of_elasticity, shear_modulus=None,
                    wood_density=REPORT_INPUTS["wood_density"], shear_coefficient=None,
                    n_modes=20, n_elements=200, duration=0.005, damping=0.0, history=None,
                    grip=None, steps_per_contact=_STEPS_PER_CONTACT, contact_width=0.0,
                    energy=True):
    """A swinging, flexible bat struck by a hysteretic ball.

    Parameters
    ----------
    profile : str, Profile or callable
        The bat (see :func:`batlib.get_profile`); any length L.
    a : float or array_like
        Impact point(s), in from the knob, in [0, L].  An array is a sweep:
        every result gains its leading axes.
    ball : Ball, optional
        The ball; default :class:`batlib.Ball` () (5 oz, Nathan's law,
        e0 = 0.5).
    v_ball : float or array_like, optional
        Ball velocity before impact, in/s, negative toward the bat.
        Default −1584 in/s (90 mph).  An array broadcasts with ``a`` (one
        speed per impact of the sweep; all share the time step of the
        fastest).
    omega : float, optional
        Bat angular velocity before impact, rad/s.  Default 50.
    d : float, optional
        Centre of rotation behind the knob, in (negative: a pivot inside
        the bat).  Default 2.5.
    youngs_modulus : float, optional
        Young's modulus, psi.  Default 1.83 × 10⁶ (sugar maple).
    shear_modulus : float, optional
        Shear modulus, psi; default 0.111 × ``youngs_modulus`` (see
        :func:`batlib.bat_modes`).
    wood_density : float, optional
        Weight density, lbf/in³.  Default 0.0257.
    shear_coefficient : float, optional
        Timoshenko shear coefficient; default Cowper's solid circle, 0.899.
    n_modes : int, optional
        Flexible modes kept, >= 1 (Nathan kept 18).  Default 20.
    n_elements : int, optional
        Finite elements, >= 1.  Default 200.
    duration : float, optional
        Time computed after first contact, s, positive.  Default 0.005: the
        impact's largest bending stress (during or just after the contact)
        is converged by then: the same in 5, 7.5 and 10 ms for a bat held by
        Dong's hands or twice as firm (tests/test_grip.py).  A much longer
        window adds, for a held bat, a slower maximum at the top hand 35-50 ms
        after impact (at every speed with a grip twice as firm as Dong's, at
        40-70 mph with his): the bat's recoil taken up by the hands against a
        rigid arm, outside what this model describes (the swing's rotation
        over that time is ignored).
    damping : float, optional
        The wood's own modal loss factor ``g`` (``1/Q``, the same for every
        free-free mode), in [0, 2): 0 = undamped, as in Nathan (2000).  A
        freely hung wood bat rings with Q of about 100 (Russell), g = 0.01.
        Van Zandt's Q of about 10 (his decay exp(-omega t / Q), a damping
        ratio of 0.1, g = 0.2) he ascribes to the wood itself, "independent
        of and additional to" the hands' (Am. J. Phys. 60, 172 (1992), p.
        176): twenty times Russell's; with ``grip`` the book uses the wood's
        own 0.01 and lets the hands damp.
    history : bool, optional
        Keep the time histories (``t``, ``force``, ``moment``,
        ``bending_stress``, ``handle_velocity``).  Default: only for a single
        impact point.  A sweep's histories share one time grid, on which
        each member's own samples lie.
    grip : Grip, optional
        The batter's hands (:class:`batlib.Grip`, e.g.
        ``Grip.dong2013()``); None (default): a free bat.
    steps_per_contact : int, optional
        Time steps per contact time of the ball on a rigid wall at the
        fastest approach speed, >= 10.  Default 200 (a step of 4.94 µs at the
        report's inputs); the result's ``time_step`` says what was used.
    contact_width : float, optional
        Width of the ball's contact patch along the bat, in, in
        [0, L): the force is spread evenly over it (clipped to the bat) and
        the compression is the patch's mean deflection.  Default 0, a point.
    energy : bool, optional
        Compute the energy split (default True).  False leaves ``energy``
        None and skips the dampers' work, about a quarter of a held sweep's
        time: for a sweep whose stresses are all that is wanted
        (:func:`batlib.envelope_table`).

    Returns
    -------
    FlexibleImpact
        Exit velocity, contact time, peak force, impulse, stress envelope and
        its timing, the energy split and, when kept, the histories.

    Raises
    ------
    ValueError
        If ``a`` is outside [0, L]; a modulus, the density, ``duration`` is
        not positive; ``damping`` is outside [0, 2); ``n_modes`` or
        ``n_elements`` is not an integer >= 1; ``steps_per_contact`` is not an
        integer >= 10; ``contact_width`` is outside [0, L); ball and bat are not
        approaching at the contact point; a hand of ``grip`` lies beyond
        the bat's end; or any input is not finite.
    TypeError
        If ``ball`` is not a :class:`batlib.Ball` or ``grip`` not a
        :class:`batlib.Grip`.
    """
    ball = Ball() if ball is None else ball
    if not isinstance(ball, Ball):
        raise TypeError(f"ball must be a batlib.Ball, got {type(ball).__name__}")
    prof, E, system = beam_system(profile, youngs_modulus=youngs_modulus,
                                  shear_modulus=shear_modulus, wood_density=wood_density,
                                  shear_coefficient=shear_coefficient, theory="timoshenko",
                                  n_modes=n_modes, n_elements=n_elements)
    a = _v.in_closed_interval("a", a, 0.0, prof.length, "in (the bat length)")
    v_ball = _v.as_float_array("v_ball", v_ball)
    a, v_ball = np.broadcast_arrays(a, v_ball)
    omega = _v.as_float("omega", omega)
    d = _v.as_float("d", d)
    duration = _v.positive("duration", duration, "s")
    loss = _v.loss_factor("damping", damping)
    steps = _v.positive_int("steps_per_contact", steps_per_contact)
    if steps < 10:
        raise ValueError(f"steps_per_contact must be an integer >= 10, got {steps_per_contact!r}")
    width = _v.as_float("contact_width", contact_width)
    if not 0.0 <= width < prof.length:
        raise ValueError(f"contact_width must lie in [0, {prof.length:g}) in (the bat length), "
                         f"got {contact_width!r}")
    model = structure(system, prof, loss, grip, n_modes)
    shape = a.shape
    history = (a.ndim == 0) if history is None else bool(history)
    av = a.ravel()
    vb = v_ball.ravel()
    approach = (d + av) * omega - vb
    if np.any(approach <= 0.0):
        i = int(np.flatnonzero(approach <= 0.0)[0])
        raise ValueError("ball and bat must approach each other at the contact point "
                         f"((d + a) omega must exceed v_ball); got {(d + av[i]) * omega:.6g} "
                         f"in/s against v_ball = {vb[i]:.6g} in/s at a = {av[i]:.6g} in")

    # the ball joins the structure's coordinates as one more free coordinate (_modal)
    m_b = ball.mass
    phi = np.concatenate([_contact_rows(model, av, width, prof.length),
                          np.full((av.size, 1), -1.0 / np.sqrt(m_b))], axis=1)
    X0, frame = model.initial_state(av, vb, omega, d, m_b)
    # the step depends on the inputs but not on a, so a sweep steps as its single calls do
    fastest = max(float(((d + prof.length) * omega - vb).max()), float(approach.max()))
    dt = ball_on_wall(ball, fastest).contact_time / steps
    stride = max(1, int(round(_FREE_STEP / dt)))
    hist = _stepping.run(model.stepper(dt, phi), _stepping.ForceLaw(ball), phi, X0, dt,
                         int(np.ceil(duration / dt)), stride, step_free=_STEP_FREE_PHASE,
                         losses=bool(energy))
    return _results(model, hist, phi, E, ball, vb, frame, omega, d, shape, history, grip,
                    np.array(a), dt)


def _contact_rows(model, a, width, length):
    """The compression's row per structural coordinate: the deflection at ``a``, or its
    mean over a patch ``width`` wide (clipped to the bat), by 8-point Gauss."""
    if width == 0.0:
        return model.contact_rows(a)
    lo = np.clip(a - 0.5 * width, 0.0, length)
    hi = np.clip(a + 0.5 * width, 0.0, length)
    xg, wg = np.polynomial.legendre.leggauss(8)
    pts = 0.5 * (lo + hi)[:, None] + 0.5 * (hi - lo)[:, None] * xg
    rows = model.contact_rows(pts.ravel()).reshape(a.size, xg.size, -1)
    return np.einsum("g,bgk->bk", 0.5 * wg, rows)


def _results(model, hist, phi, E, ball, vb, frame, omega, d, shape, history, grip, a, dt):
    """Envelope on each member's own samples, energies at its last, histories on the common grid."""
    system = model.system
    K = model.K
    B = vb.size
    n = system.x.size
    m_b = ball.mass
    radius = system.radius_nodes
    sigma_shape = 4.0 * model.moment_shapes(E) / (np.pi * radius[:, None] ** 3)   # (n, K)
    counts = hist.own.sum(axis=1)
    width = int(counts.max())
    idx = np.empty((B, width), int)
    for b in range(B):
        mine = np.flatnonzero(hist.own[b])
        idx[b, :mine.size] = mine
        idx[b, mine.size:] = mine[-1]
    t_own = hist.t[idx]
    T = hist.t.size
    env = np.zeros((B, n))
    when = np.zeros((B, n))
    sigma_hist = [] if history else None
    rows = max(1, _MEMORY_CHUNK // (n * T))
    for s in range(0, B, rows):
        eta = np.ascontiguousarray(hist.states[s:s + rows, :, 0, :K])           # (b, T, K)
        b = eta.shape[0]
        # one product, time last: the maximum over time then runs along memory
        sig = (sigma_shape @ eta.reshape(-1, K).T).reshape(n, b, T)             # (n, b, T)
        if history:                  # the history in its own layout, from its own product
            sigma_hist.append(eta @ sigma_shape.T)                              # (b, T, n)
        mine = np.abs(sig, out=sig)
        if not (width == T and np.all(counts[s:s + rows] == T)):
            mine = np.take_along_axis(mine, idx[None, s:s + rows], axis=2)
        env[s:s + rows], when[s:s + rows] = _refined_max(mine, t_own[s:s + rows],
                                                         counts[s:s + rows])

    # energies (in·lbf) and results at each member's own last sample
    pick = np.arange(B)
    X = hist.states[pick, hist.last]
    t_end = hist.t[hist.last]
    y_dot = X[:, 1, K] / np.sqrt(m_b) + frame
    rigid_ke, vibration, hands = model.energies(X)
    u = np.einsum("bk,bk->b", phi, X[:, 0])

    def S(arr):
        return np.asarray(arr).reshape(shape)

    X0_energy = 0.5 * m_b * (vb - frame) ** 2
    if grip is None:
        X0_energy = X0_energy + 0.5 * (_modal.swing_rates(system, omega, d) ** 2).sum()
    energy = None if hist.loss_wood is None else EnergySplit(
        initial=S(X0_energy), ball=S(0.5 * m_b * (y_dot - frame) ** 2), bat_rigid=S(rigid_ke),
        vibration=S(vibration),
        ball_loss=S((1.0 - ball.restitution**2) * ball.loading_work(hist.um)),
        damping=S(hist.loss_wood),
        ball_stored=S(ball.stored_energy(np.maximum(u, 0.0), hist.um)),
        hands=S(hands), hand_loss=S(hist.loss_hands))
    eta, eta_dot = model.bat_coordinates(X, t_end, omega, d)
    # the state at the end of the step in which the ball first leaves (each member's own)
    after = hist.own & (hist.t[None, :] >= hist.contact_time[:, None] - 1e-15)
    i_exit = np.where(after.any(axis=1), after.argmax(axis=1), hist.last)
    exit_eta, exit_rate = model.bat_coordinates(hist.states[pick, i_exit], hist.t[i_exit], omega, d)
    omega_out = eta_dot[:, :2] @ system.modes[1, :2]          # the rigid part's rotation rate
    K0 = eta.shape[1]
    out = dict(a=a, v_out=S(y_dot), omega_out=S(omega_out),
               contact_time=S(hist.contact_time), recontact=S(hist.recontact),
               peak_force=S(hist.peak), impulse=S(-m_b * (y_dot - vb)), x=system.x,
               radius=radius, stress_envelope=env.reshape(shape + (n,)),
               time_of_max=when.reshape(shape + (n,)), energy=energy, modes=system, grip=grip,
               time_step=dt,
               modal_displacement=eta.reshape(shape + (K0,)),
               modal_velocity=eta_dot.reshape(shape + (K0,)),
               modal_exit=np.stack([exit_eta, exit_rate], axis=1).reshape(shape + (2, K0)),
               t=None, force=None, moment=None, bending_stress=None, handle_velocity=None)
    if history:
        sig = sigma_hist[0] if len(sigma_hist) == 1 else np.concatenate(sigma_hist)
        vel = model.node_velocity(hist.states, omega, d)
        out.update(t=hist.t, force=hist.forces.reshape(shape + (T,)),
                   moment=(sig * (np.pi * radius**3 / 4.0)).reshape(shape + (T, n)),
                   bending_stress=sig.reshape(shape + (T, n)),
                   handle_velocity=vel.reshape(shape + (T, n)))
    return FlexibleImpact(**out)


def _refined_max(values, t, count):
    """Largest value along the last axis and its time, refined by a parabola through
    the sampled maximum and its two neighbours (exact for a parabolic peak).

    ``values`` (n, B, T), ``t`` (B, T) the member's own sample times, ``count``
    (B,) how many of them are its own (the rest repeat its last).  Returns the
    largest values and their times, (B, n) each.
    """
    i = values.argmax(axis=2)                                          # (n, B)
    j = np.clip(i, 1, np.maximum(count - 2, 1)[None, :])
    member = np.arange(values.shape[1])[None, :]
    take = lambda k: np.take_along_axis(values, k[..., None], axis=2)[..., 0]  # noqa: E731
    y0, y1, y2 = take(j - 1), take(j), take(j + 1)
    t0, t1, t2 = (t[member, k] for k in (j - 1, j, j + 1))
    # parabola through the three points: vertex where its slope vanishes
    d01, d12 = (y1 - y0) / (t1 - t0), (y2 - y1) / (t2 - t1)
    curv = (d12 - d01) / (t2 - t0)
    interior = (i == j) & (curv < 0)
    safe = np.where(interior, curv, -1.0)
    tv = np.clip(0.5 * (t0 + t1) - d01 / (2.0 * safe), t0, t2)
    yv = y1 + d01 * (tv - t1) + curv * (tv - t0) * (tv - t1)
    best = np.where(interior, np.maximum(yv, y1), take(i))
    return best.T, np.where(interior, tv, t[member, i]).T
