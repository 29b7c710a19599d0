"""The per-realisation part of a nonlinear ensemble step, compiled (numba).

Every step of :mod:`bridgevib.solver.nonlinear` leaves each realisation a small system in
the space of its elements alone — the forces ``x`` that its lifted tyres give back and the
deflections ``δ`` of its leaf springs (see that module's docstring) — and an active set of
tyres on the road. Solving it is a handful of scalar operations per realisation, which
numpy can only do as dozens of whole-array calls per Newton iteration (measured about 1 ms
per step for 16 realisations); this module does it in one compiled call per step, each
realisation on its own (its result does not depend on the other columns: chunking stays
invariant bit for bit).

:func:`solve_elements` mirrors the reference step of :mod:`bridgevib.solver.one_road`: the
contact set is settled by at most ``max_passes`` solves (a tyre in contact that would pull
lifts off; a lifted tyre that would penetrate and push lands), friction by Newton's method
to ``tol`` × β in the deflections, Fancher's law exactly as
:func:`bridgevib.vehicle.fancher_friction` writes it.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _law(force_old, step, friction, decay):
    """Fancher's friction force after a deflection step and its derivative (scalar)."""
    s = 1.0 if step >= 0.0 else -1.0
    target = s * friction
    decayed = math.exp(-abs(step) / decay)
    gap = force_old - target
    return target + gap * decayed, -s * gap * decayed / decay


@njit(cache=True)
def _lu_solve(A, b, n):
    """Solve ``A[:n, :n] y = b[:n]`` in place (Gaussian elimination, partial pivoting);
    ``b`` holds ``y`` on return."""
    for k in range(n):
        p = k
        big = abs(A[k, k])
        for i in range(k + 1, n):
            if abs(A[i, k]) > big:
                big = abs(A[i, k])
                p = i
        if p != k:
            for jj in range(n):
                t = A[k, jj]
                A[k, jj] = A[p, jj]
                A[p, jj] = t
            t = b[k]
            b[k] = b[p]
            b[p] = t
        piv = A[k, k]
        for i in range(k + 1, n):
            f = A[i, k] / piv
            if f != 0.0:
                for jj in range(k + 1, n):
                    A[i, jj] -= f * A[k, jj]
                b[i] -= f * b[k]
    for k in range(n - 1, -1, -1):
        acc = b[k]
        for jj in range(k + 1, n):
            acc -= A[k, jj] * b[jj]
        b[k] = acc / A[k, k]


@njit(cache=True)
def _predicted_deflections(Z, A_GG, force_old, delta, r, J, nF):
    """The springs' deflections of realisation ``r`` with last step's friction forces held:
    ``δ = Z_G − A_GG φ_old`` (the start of both friction iterations)."""
    for e in range(nF):
        acc = Z[2 * J + e, r]
        for g in range(nF):
            acc -= A_GG[e, g] * force_old[g, r]
        delta[e, r] = acc


@njit(cache=True)
def _friction_forces(force_old, delta, delta_old, friction, decay, phi, dphi, r, nF):
    """The springs' friction forces ``φ`` and their slopes at the deflections found (the end of
    both friction iterations)."""
    for e in range(nF):
        phi[e, r], dphi[e] = _law(force_old[e, r], delta[e, r] - delta_old[e, r], friction[e], decay[e])


@njit(cache=True)
def solve_elements(m, Z, A_SS_chunk, A_SG_chunk, A_GS_chunk, A_GG_chunk, B_SS_chunk, B_SG_chunk, in_contact, uni,
                   force_old, delta_old, friction, decay, tol, max_iter, max_passes, x, phi, delta, counts):
    """Step ``m`` of a chunk: the element systems of all R realisations (columns).

    ``Z = [f_b; U_b; δ_b]`` ``(2J + nF, R)``: the bonded update's tyre forces
    ``f_b = W u_b + rf − c S w``, compressions ``U_b = S u_b + rm`` and spring deflections
    ``δ_b = G u_b`` (their friction forces unchanged); ``(nF, R)``: the
    friction forces ``force_old`` and deflections ``delta_old`` of the step before; the
    chunk's shared matrices ``A_SS (n, J, J)``, ``A_SG (n, J, nF)``, ``A_GS (n, nF, J)``,
    ``A_GG (n, nF, nF)``, ``B_SS``, ``B_SG``; ``uni (J,)`` which tyres may lift off;
    ``friction``, ``decay`` ``(nF,)``. ``in_contact (J, R)`` is the contact set of the step
    before on entry and this step's on return. Outputs: ``x (J, R)`` the lifted tyres'
    returned forces (zero for tyres on the road), ``phi``, ``delta (nF, R)``;
    ``counts[0] +=`` realisations whose set did not settle in ``max_passes``, ``counts[1] +=``
    friction solves not converged, ``counts[2] +=`` Newton iterations. Returns whether any
    realisation needs a correction of the bonded update (a lifted tyre or a spring).

    Newton's method stops when every spring's update is at most ``tol`` × β, or when the
    next one is bound to be: the law's curvature is ``|φ'|/β``, so after an update ``du``
    in the quadratic regime (no spring reversing) the next update is at most
    ``max_e Σ_g |A_GG[e, g]| · |φ'_g| du_g² / (2 β_g)`` (the springs' rows of the Jacobian are
    the identity plus ``A_GG Φ'``), which saves the confirming iteration."""
    J, R = x.shape
    nF = phi.shape[0]
    n_max = J + nF
    A_SS, A_SG, A_GS, A_GG = A_SS_chunk[m], A_SG_chunk[m], A_GS_chunk[m], A_GG_chunk[m]
    B_SS, B_SG = B_SS_chunk[m], B_SG_chunk[m]
    jac = np.empty((n_max, n_max))
    res = np.empty(n_max)
    dphi = np.empty(nF)
    step0 = np.empty(nF)
    off = np.empty(J, np.int64)
    new = np.empty(J, np.bool_)
    any_uni = False
    for j in range(J):
        if uni[j]:
            any_uni = True
    row_sum = 0.0  # max_e Σ_g |A_GG[e, g]|
    for e in range(nF):
        acc = 0.0
        for g in range(nF):
            acc += abs(A_GG[e, g])
        if acc > row_sum:
            row_sum = acc
    needed = nF > 0
    # Jacobi-Newton for friction alone when the springs couple weakly within a step (the
    # off-diagonal part of A_GG small against the identity for any slope the law can take:
    # |φ'| <= 2 F_c / β); else Newton with the dense Jacobian
    jacobi = True
    for e in range(nF):
        off_sum = 0.0
        for g in range(nF):
            if g != e:
                off_sum += abs(A_GG[e, g]) * 2.0 * friction[g] / decay[g]
        if off_sum > 0.25:
            jacobi = False
    for r in range(R):
        for p in range(max_passes):
            n_off = 0
            for j in range(J):
                x[j, r] = 0.0
                if not in_contact[j, r]:
                    off[n_off] = j
                    n_off += 1
            if n_off > 0:
                needed = True
            if nF == 0 and n_off > 0:  # lifted tyres, no friction: linear, one solve
                for a in range(n_off):
                    ja = off[a]
                    res[a] = Z[ja, r]
                    for b in range(n_off):
                        jac[a, b] = (1.0 if a == b else 0.0) - A_SS[ja, off[b]]
                _lu_solve(jac, res, n_off)
                for a in range(n_off):
                    x[off[a], r] = res[a]
            elif nF > 0 and n_off == 0 and jacobi:  # friction alone, weakly coupled: Jacobi-Newton
                _predicted_deflections(Z, A_GG, force_old, delta, r, J, nF)
                converged = False
                for _ in range(max_iter):
                    counts[2] += 1
                    for e in range(nF):
                        phi[e, r], dphi[e] = _law(force_old[e, r], delta[e, r] - delta_old[e, r], friction[e],
                                                  decay[e])
                    rho = 0.0  # the iteration's contraction: off-diagonal coupling over the diagonal
                    big = 0.0
                    for e in range(nF):
                        acc = delta[e, r] - Z[2 * J + e, r]
                        off_sum = 0.0
                        for g in range(nF):
                            acc += A_GG[e, g] * phi[g, r]
                            if g != e:
                                off_sum += abs(A_GG[e, g] * dphi[g])
                        diag = 1.0 + A_GG[e, e] * dphi[e]
                        du = acc / diag
                        res[e] = du
                        if off_sum / diag > rho:
                            rho = off_sum / diag
                        if abs(du) / decay[e] > big:
                            big = abs(du) / decay[e]
                    for e in range(nF):
                        delta[e, r] -= res[e]
                    # converged when the update, and the error it leaves (at most rho/(1 - rho) of
                    # it from the coupling), are below the tolerance
                    if rho < 0.5 and big * (1.0 + rho / (1.0 - rho)) <= tol:
                        converged = True
                        break
                if not converged:
                    counts[1] += 1
                _friction_forces(force_old, delta, delta_old, friction, decay, phi, dphi, r, nF)
            elif nF > 0:  # friction and lifted tyres: Newton's method with the dense Jacobian
                _predicted_deflections(Z, A_GG, force_old, delta, r, J, nF)
                converged = False
                for _ in range(max_iter):
                    counts[2] += 1
                    for e in range(nF):
                        step0[e] = delta[e, r] - delta_old[e, r]
                        phi[e, r], dphi[e] = _law(force_old[e, r], step0[e], friction[e], decay[e])
                    n = n_off + nF
                    for a in range(n_off):  # lifted tyres' rows
                        ja = off[a]
                        acc = x[ja, r] - Z[ja, r]
                        for b in range(n_off):
                            acc -= A_SS[ja, off[b]] * x[off[b], r]
                            jac[a, b] = (1.0 if a == b else 0.0) - A_SS[ja, off[b]]
                        for e in range(nF):
                            acc += A_SG[ja, e] * phi[e, r]
                            jac[a, n_off + e] = A_SG[ja, e] * dphi[e]
                        res[a] = acc
                    for e in range(nF):  # the springs' rows
                        acc = delta[e, r] - Z[2 * J + e, r]
                        for b in range(n_off):
                            acc -= A_GS[e, off[b]] * x[off[b], r]
                            jac[n_off + e, b] = -A_GS[e, off[b]]
                        for g in range(nF):
                            acc += A_GG[e, g] * phi[g, r]
                            jac[n_off + e, n_off + g] = A_GG[e, g] * dphi[g]
                        jac[n_off + e, n_off + e] += 1.0
                        res[n_off + e] = acc
                    _lu_solve(jac, res, n)
                    done = True
                    for a in range(n_off):
                        ja = off[a]
                        x[ja, r] -= res[a]
                        if abs(res[a]) > tol * (abs(x[ja, r]) + 1.0):
                            done = False
                    bound = 0.0
                    regular = True
                    for e in range(nF):
                        du = res[n_off + e]
                        delta[e, r] -= du
                        if abs(du) > tol * decay[e]:
                            done = False
                        step1 = delta[e, r] - delta_old[e, r]
                        if (step1 >= 0.0) != (step0[e] >= 0.0):
                            regular = False  # a spring reverses: no quadratic estimate
                        c = abs(dphi[e]) * du * du / (2.0 * decay[e])
                        if c > bound:
                            bound = c
                    if not done and regular and n_off == 0:
                        done = row_sum * bound <= tol * _min(decay, nF) * 1e-3
                    if done:
                        converged = True
                        break
                if not converged:
                    counts[1] += 1
                _friction_forces(force_old, delta, delta_old, friction, decay, phi, dphi, r, nF)
            if not any_uni:
                break
            # the reference's contact check, from the reduced unknowns
            changed = False
            for j in range(J):
                F = Z[j, r]
                U = Z[J + j, r]
                for b in range(n_off):
                    F += A_SS[j, off[b]] * x[off[b], r]
                    U += B_SS[j, off[b]] * x[off[b], r]
                for e in range(nF):
                    F -= A_SG[j, e] * phi[e, r]
                    U -= B_SG[j, e] * phi[e, r]
                if not uni[j]:
                    new[j] = True
                elif in_contact[j, r]:
                    new[j] = F > 0.0
                else:
                    new[j] = (U > 0.0) and (F > 0.0)
                if new[j] != in_contact[j, r]:
                    changed = True
            if not changed:
                break
            if p == max_passes - 1:
                counts[0] += 1
                break
            for j in range(J):
                in_contact[j, r] = new[j]
        for j in range(J):
            if not in_contact[j, r]:
                needed = True
    return needed


@njit(cache=True)
def _min(values, n):
    out = values[0]
    for i in range(1, n):
        if values[i] < out:
            out = values[i]
    return out
