"""Patch means of many spectral roughness realisations at once (:func:`ensemble_patch_means`,
:func:`spectral_patch_means`), by matrix products or the chirp-z transform."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from .profiles import SpectralProfile


# --------------------------------------------------------------------------- ensembles
def ensemble_patch_means(profiles: Sequence["SpectralProfile"], x, length: float, block: int = 4096,
                         method: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """Exact patch means of many spectral profiles that share one frequency grid
    (same ``n1``, ``n2``, ``terms``, PSD shape): ``(⟨r⟩, ⟨dr/dx⟩)``, each ``(len(x), R)``.

    Each cosine term of Eq. 37 averaged over a patch of length ``l`` is the term times
    ``sinc(n_k l)``, and the mean slope is the derivative of the mean, so with
    ``c_k = A_k sinc(n_k l)``::

        ⟨r⟩(x)     =  Σ_k c_k [cos(2πn_k x) cos θ_k − sin(2πn_k x) sin θ_k]
        ⟨dr/dx⟩(x) = −Σ_k 2πn_k c_k [sin(2πn_k x) cos θ_k + cos(2πn_k x) sin θ_k]

    i.e. four matrix products ``(x × K) @ (K × R)`` shared by all realisations — the
    batched counterpart of ``SpectralProfile.as_exact().patch_mean``.

    ``method``: ``direct`` (the products above, agreeing with the direct sum to
    round-off), ``czt`` (uniformly spaced ``x`` only: chirp-z transform, O((K + nx) log)
    per road; agrees with the direct sum to ~1e-11 of the RMS, also for 50 000 points),
    ``auto`` (``czt`` when ``x`` is uniform, else ``direct``). The chirp-z transform is
    ``scipy.signal.ZoomFFT`` (see :func:`_uniform_patch_means` for why not ``CZT``)."""
    if not profiles:
        raise ValueError("ensemble_patch_means needs at least one profile")
    n = profiles[0].n
    for p in profiles[1:]:
        if p.n.shape != n.shape or not np.array_equal(p.n, n):
            raise ValueError("ensemble_patch_means: profiles must share n1, n2 and the number of terms")
    amp = profiles[0].amplitudes
    if not all(np.array_equal(p.amplitudes, amp) for p in profiles[1:]):
        raise ValueError("ensemble_patch_means: profiles must share one PSD")
    return spectral_patch_means(n, amp, np.stack([p.phases for p in profiles], axis=1), x, length,
                                block=block, method=method)


def spectral_patch_means(n: np.ndarray, amplitudes: np.ndarray, phases: np.ndarray, x, length: float,
                         block: int = 4096, method: str = "auto") -> tuple[np.ndarray, np.ndarray]:
    """:func:`ensemble_patch_means` from the frequency grid ``n`` (K,), the amplitudes
    ``A_k`` (K,) and one column of phases per road (K, R)."""
    if method not in ("auto", "direct", "czt"):
        raise ValueError(f"method must be auto, direct or czt, got {method!r}")
    c = (amplitudes * np.sinc(n * float(length)))[:, None]
    wn = 2.0 * np.pi * n
    x = np.asarray(x, dtype=float).ravel()
    h = (x[-1] - x[0]) / (x.size - 1) if x.size > 2 else 0.0
    uniform = x.size > 2 and h > 0 and np.allclose(np.diff(x), h, rtol=1e-9, atol=1e-12 * max(1.0, abs(x[-1])))
    if method == "czt" and not uniform:
        raise ValueError("method czt needs uniformly spaced positions (a vehicle at constant speed)")
    if uniform and method != "direct":
        return _uniform_patch_means(n, c * np.exp(1j * phases), x[0], h, x.size)
    Pc, Ps = c * np.cos(phases), c * np.sin(phases)
    Qc, Qs = wn[:, None] * Pc, wn[:, None] * Ps
    R = phases.shape[1]
    mean_r = np.empty((x.size, R))
    mean_s = np.empty((x.size, R))
    for i0 in range(0, x.size, block):
        arg = np.outer(x[i0:i0 + block], wn)
        C, S = np.cos(arg), np.sin(arg)
        mean_r[i0:i0 + block] = C @ Pc - S @ Ps
        mean_s[i0:i0 + block] = -(S @ Qc + C @ Qs)
    return mean_r, mean_s


def _uniform_patch_means(n: np.ndarray, coeff: np.ndarray, x0: float, h: float, nx: int, block: int = 16,
                         rows: bool = False):
    """The sums of :func:`ensemble_patch_means` on uniformly spaced ``x_i = x0 + i·h``
    (a vehicle at constant speed): with equally spaced ``n_m = n_0 + m·Δn``,
    ``Σ_m d_m e^{2πi n_m x_i} = e^{2πi n_0 h i}·Σ_m d'_m ω^{m i}``, ``ω = e^{2πi Δn h}``,
    ``d'_m = d_m e^{2πi n_m x0}``: a chirp-z transform, evaluated by
    ``scipy.signal.ZoomFFT`` (Bluestein's algorithm, O((K + nx) log) per road instead of
    O(K·nx)) at the ``nx`` "frequencies" ``0, −Δn h, …`` (fs = 1). Roads are processed in
    blocks of ``block`` that stay in cache.

    ZoomFFT is used, not ``scipy.signal.CZT``: ZoomFFT forms its chirp from the real
    phase step times integer squares, CZT raises the rounded complex ``ω`` to ``k²/2``,
    which on the project's record lengths is 40-2400 times less accurate (up to 1.3e-9
    of the RMS against ≤ 2e-11; tests/test_road_czt.py).

    ``rows``: return the means as ``(R, nx)`` (one row per road, written without a
    transpose) instead of ``(nx, R)``; the numbers are the same."""
    from scipy.signal import ZoomFFT

    K = n.size
    dn = n[1] - n[0] if K > 1 else 0.0
    zoom = ZoomFFT(K, [0.0, -dn * h * nx], m=nx, fs=1.0, endpoint=False)
    pre = np.exp(2j * np.pi * n * x0)  # d_m -> d'_m
    post = np.exp(2j * np.pi * n[0] * h * np.arange(nx))
    weights = np.stack([np.ones(K), 2.0 * np.pi * n])  # r and slope sums
    R = coeff.shape[1]
    mean_r = np.empty((R, nx))
    mean_s = np.empty((R, nx))
    for r0 in range(0, R, block):
        c = coeff[:, r0:r0 + block].T  # (b, K)
        a = (c[None, :, :] * (weights[:, None, :] * pre[None, None, :])).reshape(-1, K)  # (2b, K)
        out = zoom(a, axis=-1) * post
        b = c.shape[0]
        mean_r[r0:r0 + b] = np.real(out[:b])
        np.negative(np.imag(out[b:]), out=mean_s[r0:r0 + b])
    return (mean_r, mean_s) if rows else (mean_r.T, mean_s.T)
