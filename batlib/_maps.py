"""The exact maps of a struck bat's structure: one step of the contact, and the free phase.

The steppers of the two structural models of :mod:`batlib._modal`, with the
interface :mod:`batlib._stepping` uses:

* ``advance(X)``: the free map over one step ``dt`` (force zero); the force's
  part is ``- F push`` and the compression's change per unit force ``c``;
* ``step_loss(states, stepped, F, stepping)``: the work of the wood's damping
  and of the hands' dashpots in each of many steps at once;
* ``free(X, n, stride)``: the free motion at ``n`` samples ``stride`` steps
  apart, in closed form, vectorised over the sample times, and
  ``free_gap(X, n, stride, phi)`` its compression alone (to find a
  re-contact before the states are formed);
* ``free_loss(X, samples, stride)``: the dampers' work between samples.

The free bat's modes are independent damped oscillators, each with its own
2 × 2 maps (:func:`free_maps`).  The gripped bat's state ``Y = (eta, eta')``
obeys ``Y' = A Y + B f`` with a full damping matrix: one step is ``expm`` of
the augmented matrix (Van Loan 1978), which also gives, exactly, the work of
each set of dashpots in the step; its free motion is the damped system's
eigen-solution ``Y(t) = V exp(Lambda t) V^-1 Y(0)``.  What depends only on
the model and ``dt`` (the exponentials, the dissipation forms, the
eigen-solution) is computed once per model and step and cached on the model.
"""

from __future__ import annotations

import numpy as np

_CACHED_STEPS = 8       # time steps whose maps a gripped model keeps
_MAX_CONDITION = 1e7    # of the eigenvectors, for the eigen-solution (error ~ 1e-16 x this)


# ------------------------------------------------------------------ free bat
def free_maps(omega, loss, tau):
    """Exact free motion of eta'' + g w eta' + w^2 eta = 0 over times ``tau``.

    Returns A, B, C, D of shape (T, K) with eta(t) = A eta0 + B v0 and
    v(t) = C eta0 + D v0 (a rigid mode, w = 0, moves at constant speed).
    """
    tt = np.asarray(tau, float)[:, None]
    w = omega[None, :]
    rigid = w == 0
    wsafe = np.where(rigid, 1.0, w)
    s = 0.5 * loss * wsafe
    wd = wsafe * np.sqrt(1.0 - (0.5 * loss) ** 2)
    ex = np.exp(-s * tt)
    c, sn = np.cos(wd * tt), np.sin(wd * tt)
    A = np.where(rigid, 1.0, ex * (c + s / wd * sn))
    B = np.where(rigid, tt, ex * sn / wd)
    C = np.where(rigid, 0.0, -ex * (wsafe**2 / wd) * sn)
    D = np.where(rigid, 1.0, ex * (c - s / wd * sn))
    return A, B, C, D


def propagators(omega, loss, dt):
    """Exact one-step maps of eta'' + g w eta' + w^2 eta = f for constant f.

    Returns A, B, C, D, G, H with eta1 = A eta + B v + G f, v1 = C eta + D v + H f:
    the free maps of :func:`free_maps` over one step, and the response to a
    unit force, G = (1 - A) / w^2 (dt^2 / 2 for a rigid mode) and H = B.
    """
    A, B, C, D = (m[0] for m in free_maps(omega, loss, [dt]))
    rigid = omega == 0
    G = np.where(rigid, 0.5 * dt * dt, (1.0 - A) / np.where(rigid, 1.0, omega) ** 2)
    return A, B, C, D, G, B.copy()


class FreeStepper:
    """The free bat's maps: each mode by its own 2 × 2 map (states (B, 2, K+1))."""

    def __init__(self, model, dt, phi):
        A_, B_, C_, D_, G_, H_ = propagators(model.freq, model.loss, dt)
        self.model, self.dt = model, dt
        self.P1, self.P2 = np.stack([A_, D_]), np.stack([B_, C_])
        self.push = np.stack([G_, H_])[None] * phi[:, None, :]           # (B, 2, K+1)
        self.c = -(phi * self.push[:, 0]).sum(axis=1)                     # du1/dF

    def advance(self, X):
        return self.P1 * X + self.P2 * X[:, ::-1]

    def step_loss(self, states, stepped, F, stepping, counted):
        """Damping's work in the steps into samples ``stepped`` of ``states`` (B, T, 2, K+1),
        each from the sample before it, under the forces ``F`` (B, S), summed over the steps
        ``counted`` (B, S) bool: trapezoidal where a contact was stepped (as the stepper always
        has), the exact energy drop where free; the hands' (none).  Two (B,) arrays, in·lbf."""
        m = self.model
        zero = np.zeros(F.shape[0])
        if m.loss <= 0:
            return zero, zero
        K = m.K
        v2 = (states[..., 1, 2:K] ** 2 * (m.loss * m.freq[2:K])).sum(axis=-1)   # (B, T)
        trap = 0.5 * self.dt * (v2[:, stepped - 1] + v2[:, stepped])
        e = m.vibration(states)
        work = np.where(stepping, trap, e[:, stepped - 1] - e[:, stepped])
        return np.where(counted, work, 0.0).sum(axis=1), zero

    def free(self, X, n, stride):
        """Free motion at n samples, every ``stride`` steps after ``X``: (B, n, 2, K+1)."""
        m = self.model
        tau = np.arange(1, n + 1) * stride * self.dt
        A, Bm, C, D = free_maps(m.freq, m.loss, tau)
        x = A[None] * X[:, None, 0] + Bm[None] * X[:, None, 1]
        v = C[None] * X[:, None, 0] + D[None] * X[:, None, 1]
        return np.stack([x, v], axis=2)

    def free_gap(self, X, n, stride, phi):
        """The compression ``phi . q`` of the free motion at the samples of :meth:`free`:
        (B, n), in (without the states)."""
        m = self.model
        A, Bm, _, _ = free_maps(m.freq, m.loss, np.arange(1, n + 1) * stride * self.dt)
        return (phi * X[:, 0]) @ A.T + (phi * X[:, 1]) @ Bm.T

    def free_loss(self, X, samples, stride):
        """Damping's work from each sample to the next, ``X`` first (exact: the energy
        drop); the hands' (none).  Two (B, n) arrays, in·lbf."""
        m = self.model
        B, n = samples.shape[:2]
        if m.loss <= 0 or n == 0:
            return np.zeros((B, n)), np.zeros((B, n))
        e = np.concatenate([m.vibration(X)[:, None], m.vibration(samples)], axis=1)
        return e[:, :-1] - e[:, 1:], np.zeros((B, n))


# --------------------------------------------------------------- gripped bat
def _step_maps(model, dt):
    """The model's one-step map, force response and dissipation forms at ``dt`` (cached)."""
    from scipy.linalg import expm

    cache = model._step_maps
    if dt in cache:
        return cache[dt]
    N = model.K
    m = N + 1
    n = 2 * m
    size = n + m
    Ahat = np.zeros((size, size))                # the state and the generalised forces
    Ahat[:n, :n] = model.A
    Ahat[m:n, n:] = np.eye(m)                    # the forces drive the rates
    E = expm(Ahat * dt)
    forms = []
    for C in (model.Cw, model.Ch):
        if not np.any(C):
            forms.append(None)
            continue
        Q = np.zeros((n, n))
        Q[m:m + N, m:m + N] = C
        W = _dissipation_form(Ahat, Q, n, dt)
        forms.append((W[:n, :n], W[:n, n:], W[n:, n:]))
    if len(cache) >= _CACHED_STEPS:
        cache.pop(next(iter(cache)))
    cache[dt] = dict(Phi=E[:n, :n], Gam=E[:n, n:], forms=forms, strided={}, waves={})
    return cache[dt]


def _eigen_solution(model):
    """The structure's damped modes (the ball left out), in real form (cached on the model).

    With ``lambda = sigma + i w`` and eigenvector ``a + i b`` of each
    oscillating pair (``w > 0``; its conjugate dropped) and the real roots
    (overdamped) as they are, the free motion is
    ``Y(t) = R [e^(sigma t) (cos(w t) p - sin(w t) q); e^(sigma t) (sin(w t) p + cos(w t) q)]``
    with ``R = [2 a, -2 b]`` (real roots: ``R = v``, ``q = 0``) and ``p + i q = V^-1 Y(0)``
    for the kept roots.  Returns (sigma, w, R, the kept rows of ``V^-1``, 1/s, 1/s, -, -),
    or False where the eigenvectors are too near dependent to trust (a defective
    system: hands held by no spring leave double roots at zero), and the free phase
    is then the one-step map's powers.
    """
    if model._eigen is None:
        N = model.K
        idx = np.r_[:N, N + 1:2 * N + 1]
        lam, V = np.linalg.eig(model.A[np.ix_(idx, idx)])
        if np.linalg.cond(V) > _MAX_CONDITION:   # (nearly) defective: no eigen-solution
            model._eigen = False
            return False
        Vi = np.linalg.inv(V)
        pair = lam.imag > 0
        real = lam.imag == 0
        R = np.concatenate([2.0 * V[:, pair].real, V[:, real].real, -2.0 * V[:, pair].imag],
                           axis=1)
        model._eigen = (np.concatenate([lam[pair].real, lam[real].real]),
                        np.concatenate([lam[pair].imag, np.zeros(int(real.sum()))]),
                        R, np.concatenate([Vi[pair], Vi[real]]), int(pair.sum()))
    return model._eigen


class GrippedStepper:
    """The gripped bat's maps: the state's exponential (states (B, 2, N+1))."""

    def __init__(self, model, dt, phi):
        self.model, self.dt = model, dt
        maps = _step_maps(model, dt)
        m = model.K + 1
        self.Phi = maps["Phi"]
        self.push = (phi @ maps["Gam"].T).reshape(-1, 2, m)                # response to F = 1
        self.c = -(phi * self.push[:, 0]).sum(axis=1)
        self._strided = maps["strided"]
        self._waves = maps["waves"]
        self.forms = []
        for form in maps["forms"]:
            if form is None:
                self.forms.append(None)
                continue
            Wyy, Wyf, Wff = form
            g = phi @ Wyf.T                      # (B, n): the cross term per unit -F
            s = np.einsum("bi,ij,bj->b", phi, Wff, phi)
            self.forms.append((Wyy, g, s))

    def advance(self, X):
        B = X.shape[0]
        return (X.reshape(B, -1) @ self.Phi.T).reshape(X.shape)

    def step_loss(self, states, stepped, F, stepping, counted):
        """Exact work of the wood's damping and of the hands' dashpots in the steps into
        samples ``stepped`` of ``states`` (B, T, 2, N+1), each from the sample before it,
        under the forces ``F`` (B, S), summed over the steps ``counted`` (B, S) bool: two
        (B,) arrays, in·lbf.

        A step's work is ``y W y - 2 F y.g + F^2 s`` in its start state ``y``; summed
        over the counted steps it is ``trace(W G) - 2 g.(sum F y) + s sum F^2``, with
        ``G`` the sum of ``y y^T``: one product per member for both sets of dashpots.
        ``counted`` is a prefix of each member's steps (those up to its last own sample).
        """
        B = states.shape[0]
        start = stepped - 1
        if start.size and start[-1] - start[0] + 1 == start.size:    # a run of samples: a view
            Y = states[:, start[0]:start[-1] + 1].reshape(B, start.size, -1)
        else:
            Y = states[:, start].reshape(B, start.size, -1)
        k = counted.sum(axis=1)
        G = np.empty((B, Y.shape[2], Y.shape[2]))
        for b in range(B):
            Yb = Y[b, :k[b]]
            G[b] = Yb.T @ Yb
        wF = np.where(counted, F, 0.0)
        Fy = np.einsum("bt,bti->bi", wF, Y)
        F2 = (wF * F).sum(axis=1)
        out = []
        for form in self.forms:
            if form is None:
                out.append(np.zeros(B))
                continue
            Wyy, g, s = form
            out.append(np.einsum("bij,ij->b", G, Wyy) - 2.0 * (Fy * g).sum(axis=1) + F2 * s)
        return tuple(out)

    def _maps(self, stride):
        """The free map over ``stride`` steps and its dissipation forms (cached)."""
        if stride not in self._strided:
            Ws = []
            for form in self.forms:
                if form is None:
                    Ws.append(None)
                    continue
                W, Pj, total = form[0], np.eye(self.Phi.shape[0]), 0.0
                for _ in range(stride):
                    total = total + Pj.T @ W @ Pj
                    Pj = self.Phi @ Pj
                Ws.append(total)
            self._strided[stride] = (np.linalg.matrix_power(self.Phi, stride), Ws)
        return self._strided[stride]

    def _decays(self, n, stride):
        """``e^(sigma tau) cos(w tau)`` and ``e^(sigma tau) sin(w tau)`` of each kept
        root at ``tau = j stride dt``, j = 1..n: (n, kept) each, and ``tau`` (n,), s.

        The powers of one sample's factor ``e^(lambda stride dt)`` (a running
        product: relative error about ``j`` x 1e-16, 1e-13 over a 5-ms window,
        at a seventh of the cost of an exponential, a cosine and a sine per
        entry), kept with the model's maps at this step, per stride, for the
        longest ``n`` asked: :meth:`free_gap` and :meth:`free` after it, and the
        next impact at this step, share them.
        """
        have = self._waves.get(stride)
        if have is None or have[0].shape[0] < n:
            sigma, w = _eigen_solution(self.model)[:2]
            h = stride * self.dt
            powers = np.cumprod(np.broadcast_to(np.exp(h * (sigma + 1j * w)), (n, sigma.size)),
                                axis=0)
            have = (powers.real.copy(), powers.imag.copy(), np.arange(1, n + 1) * h)
            self._waves[stride] = have
        return tuple(x[:n] for x in have)

    def _modal_coefficients(self, X, n, stride):
        """The damped modes' real coefficients at the samples of :meth:`free`: the
        decays times cosines and sines (n, kept), the initial (p, q) (B, kept) and the
        sample times (s after ``X``)."""
        Vi = _eigen_solution(self.model)[3]
        N = self.model.K
        z = X[:, 0, :N] @ Vi[:, :N].T + X[:, 1, :N] @ Vi[:, N:].T             # (B, kept)
        dc, ds, tau = self._decays(n, stride)
        return dc, ds, z.real, z.imag, tau

    def free_gap(self, X, n, stride, phi):
        """The compression ``phi . q`` of the free motion at the samples of :meth:`free`:
        (B, n), in (without the states)."""
        if _eigen_solution(self.model) is False:
            return np.einsum("bk,btk->bt", phi, self._powers(X, n, stride)[:, :, 0])
        R, n_pairs = _eigen_solution(self.model)[2::2]
        N = self.model.K
        dc, ds, p, q, tau = self._modal_coefficients(X, n, stride)
        r = phi[:, :N] @ R[:N]                                    # (B, kept + pairs)
        r1, r2 = r[:, :p.shape[1]], np.zeros_like(p)
        r2[:, :n_pairs] = r[:, p.shape[1]:]
        ball = X[:, None, 0, N] + tau * X[:, None, 1, N]
        return (r1 * p + r2 * q) @ dc.T + (r2 * p - r1 * q) @ ds.T + phi[:, N:] * ball

    def free(self, X, n, stride):
        """Free motion at n samples, every ``stride`` steps after ``X``: (B, n, 2, N+1),
        from the eigen-solution (the ball moves at its constant speed)."""
        if _eigen_solution(self.model) is False:
            return self._powers(X, n, stride)
        R, n_pairs = _eigen_solution(self.model)[2::2]
        N = self.model.K
        dc, ds, p, q, tau = self._modal_coefficients(X, n, stride)
        p, q = p[:, None, :], q[:, None, :]
        coef = np.concatenate([dc * p - ds * q, (ds * p + dc * q)[..., :n_pairs]], axis=2)
        Ys = coef @ R.T                                                      # (B, n, 2N)
        out = np.empty((X.shape[0], n) + X.shape[1:])
        out[:, :, 0, :N], out[:, :, 1, :N] = Ys[..., :N], Ys[..., N:]
        out[:, :, 0, N] = X[:, None, 0, N] + tau * X[:, None, 1, N]
        out[:, :, 1, N] = X[:, None, 1, N]
        return out

    def _powers(self, X, n, stride):
        """The free motion by the strided one-step map applied n times (exact, not
        vectorised over the samples: for a system without an eigen-solution)."""
        PT = self._maps(stride)[0].T
        B = X.shape[0]
        out = np.empty((B, n) + X.shape[1:])
        Y = X.reshape(B, -1)
        for j in range(n):
            Y = Y @ PT
            out[:, j] = Y.reshape(X.shape)
        return out

    def free_loss(self, X, samples, stride):
        """Work of each set of dashpots from each sample to the next, ``X`` first (exact
        over the free map): two (B, n) arrays, in·lbf."""
        Ws = self._maps(stride)[1]
        B, n = samples.shape[:2]
        prev = np.concatenate([X[:, None], samples[:, :n - 1]], axis=1).reshape(B, n, -1)
        return tuple(np.zeros((B, n)) if W is None or n == 0 else ((prev @ W) * prev).sum(axis=2)
                     for W in Ws)


def _dissipation_form(Ahat, Q, n, dt):
    """W with int_0^dt z^T Qhat z ds = z0^T W z0 for z' = Ahat z (Van Loan 1978)."""
    from scipy.linalg import expm

    size = Ahat.shape[0]
    Qhat = np.zeros((size, size))
    Qhat[:n, :n] = Q
    big = np.zeros((2 * size, 2 * size))
    big[:size, :size] = -Ahat.T
    big[:size, size:] = Qhat
    big[size:, size:] = Ahat
    E = expm(big * dt)
    return E[size:, size:].T @ E[:size, size:]
