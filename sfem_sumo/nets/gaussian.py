"""Bivariate Gaussian output head: parameters, negative log-likelihood, sampling.

The network emits 5 raw numbers per agent per future step: ``μx, μy, s_x, s_y, r`` with
``σ = exp(s)`` and ``ρ = tanh(r)`` (Social-STGCNN's parameterisation), describing that step's
displacement. Positions follow by cumulative sum from the last observed position.

Sampling schemes (:data:`SAMPLING_SCHEMES`), all from the same per-step Gaussians
``N(μ_t, Σ_t)``, differing in how the K paths' standard normals are tied over time:

- ``independent`` (the paper and its lineage): a fresh ``ε_t`` per step, displacement
  ``μ_t + L_t ε_t`` (``L_t`` the Cholesky factor of ``Σ_t``), summed: each path is a random walk
  around the mean. Position ``t`` is ``N(Σ_{s≤t} μ_s, Σ_{s≤t} Σ_s)``.
- ``shared``: one ``ε`` per path for all steps (``μ_t + L_t ε``): paths keep their deviation,
  but the position spread grows like ``Σ_s L_s``, wider than the model's own marginals.
- ``correlated``: one ``ε`` per path, position ``t`` = ``Σ_{s≤t} μ_s + C_t ε`` with ``C_t`` the
  Cholesky factor of ``Σ_{s≤t} Σ_s``: every position has exactly the ``independent`` scheme's
  distribution (so aADE/aFDE and any per-step statistic are unchanged in expectation), while
  each path is smooth (a deviation in speed or heading persists, as for real road users).
- ``sobol``: ``correlated`` with the K pairs of each agent a scrambled Sobol set
  (``torch.quasirandom.SobolEngine``), shifted modulo 1 per agent (Cranley-Patterson rotation)
  and mapped through the inverse normal CDF: the K samples cover the distribution evenly.
- ``calibrated``: ``sobol`` with each path's radius moved to the quantiles of the true normalised
  radius fitted on the checkpoint's training data (:mod:`sfem_sumo.nets.calibration`): same
  mean, covariance shape and directions, a radius law measured instead of assumed. Needs a
  checkpoint with a calibration (``sfem-sumo calibrate``).
"""

from __future__ import annotations

import math

import torch

from sfem_sumo.nets import packed_kernels

LOG_SIGMA_BOUND = 10.0  # exp(±10): keeps σ finite whatever the raw output
RHO_BOUND = 0.999


def split_params(raw: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """(…, 5) raw outputs -> mean (…, 2), sigma (…, 2), rho (…)."""
    mu = raw[..., 0:2]
    sigma = torch.exp(raw[..., 2:4].clamp(-LOG_SIGMA_BOUND, LOG_SIGMA_BOUND))
    rho = torch.tanh(raw[..., 4]) * RHO_BOUND
    return mu, sigma, rho


class _CompiledGaussianNLL(torch.autograd.Function):
    """:func:`gaussian_nll` of (M, 5) raw rows and (M, 2) targets (no gradient to the target):
    the clamp, ``exp``, ``tanh`` and ``log`` in torch, the arithmetic around them and the whole
    gradient in compiled kernels (:func:`~sfem_sumo.nets.packed_kernels.gaussian_nll_quadratic`,
    :func:`~sfem_sumo.nets.packed_kernels.gaussian_nll_backward`). Returns (M,)."""

    @staticmethod
    def forward(ctx, raw, target):
        raw, target = raw.detach().contiguous(), target.detach().contiguous()
        inv_sigma = raw[:, 2:4].clamp(-LOG_SIGMA_BOUND, LOG_SIGMA_BOUND).neg_().exp_()  # (M, 2) 1/σ
        tanh_r = torch.tanh(raw[:, 4])  # (M,)
        nll, q = raw.new_empty(raw.shape[0]), raw.new_empty(raw.shape[0])
        packed_kernels.gaussian_nll_quadratic(raw.numpy(), target.numpy(), inv_sigma.numpy(), tanh_r.numpy(),
                                              RHO_BOUND, LOG_SIGMA_BOUND, nll.numpy(), q.numpy())
        nll.add_(q.log_(), alpha=0.5).add_(math.log(2.0 * math.pi))
        ctx.save_for_backward(raw, target, inv_sigma, tanh_r)
        return nll

    @staticmethod
    def backward(ctx, g):
        raw, target, inv_sigma, tanh_r = ctx.saved_tensors
        grad = torch.empty_like(raw)
        packed_kernels.gaussian_nll_backward(g.detach().contiguous().numpy(), raw.numpy(), target.numpy(),
                                             inv_sigma.numpy(), tanh_r.numpy(), RHO_BOUND, LOG_SIGMA_BOUND,
                                             grad.numpy())
        return grad, None


def gaussian_nll(raw: torch.Tensor, target: torch.Tensor, compiled: bool = False) -> torch.Tensor:
    """Elementwise NLL of ``target`` (…, 2) under the bivariate Gaussian ``raw`` (…, 5). Returns (…).

    ``compiled`` (CPU tensors, no gradient to the target): :class:`_CompiledGaussianNLL`, the
    training loss's path (a few passes instead of about thirty torch operations forward and
    backward); else torch (the reference; the same function to float rounding)."""
    if compiled and raw.device.type == "cpu" and not target.requires_grad and raw.numel():
        lead = raw.shape[:-1]
        return _CompiledGaussianNLL.apply(raw.reshape(-1, 5), target.reshape(-1, 2)).view(lead)
    mu, sigma, rho = split_params(raw)
    d = (target - mu) / sigma  # (…, 2)
    one_minus = 1.0 - rho * rho
    z = d[..., 0] ** 2 + d[..., 1] ** 2 - 2.0 * rho * d[..., 0] * d[..., 1]
    return (
        math.log(2.0 * math.pi)
        + torch.log(sigma[..., 0])
        + torch.log(sigma[..., 1])
        + 0.5 * torch.log(one_minus)
        + z / (2.0 * one_minus)
    )


#: Names of the sampling schemes, the paper's first.
SAMPLING_SCHEMES = ("independent", "shared", "correlated", "sobol", "calibrated")
#: The product default for a checkpoint without a calibration (``evaluate``, ``run``, the
#: plugin), chosen on SDD val (docs/results.md); checkpoints with one default to ``calibrated``
#: (:func:`default_sampling`).
DEFAULT_SAMPLING = "sobol"


def check_sampling(scheme: str) -> str:
    """``scheme`` if it is one of :data:`SAMPLING_SCHEMES`, else ``ValueError`` naming them."""
    if scheme not in SAMPLING_SCHEMES:
        raise ValueError(f"unknown sampling scheme {scheme!r}; choose one of {', '.join(SAMPLING_SCHEMES)}")
    return scheme


#: The schemes whose K points are a scrambled Sobol set (drawn on the calling thread).
QUASI_RANDOM = ("sobol", "calibrated")


def default_sampling(calibration) -> str:
    """The product default: ``calibrated`` when the checkpoint carries a calibration, else
    :data:`DEFAULT_SAMPLING` (chosen on SDD val by the energy score, docs/results.md)."""
    return "calibrated" if calibration is not None else DEFAULT_SAMPLING


def resolve_sampling(requested: str | None, calibration) -> str:
    """``requested`` (checked), or :func:`default_sampling` when ``None``; ``ValueError`` for an
    unknown scheme or for ``calibrated`` without a ``calibration``."""
    scheme = default_sampling(calibration) if requested is None else check_sampling(requested)
    if scheme == "calibrated" and calibration is None:
        raise ValueError("sampling 'calibrated' needs a checkpoint with a sampling calibration; fit one with "
                         "`sfem-sumo calibrate --checkpoint CKPT --data TRAIN_DIR`")
    return scheme


def _sobol_normals(n_samples: int, n_agents: int, generator: torch.Generator | None) -> torch.Tensor:
    """(2, K, n_agents) standard normals: one scrambled 2-D Sobol set of K points, shifted
    modulo 1 by a uniform offset per agent, through the inverse normal CDF."""
    from sfem_sumo.nets.kernels import shifted_uniforms

    seed = int(torch.randint(0, 2**31 - 1, (1,), generator=generator))
    points = torch.quasirandom.SobolEngine(2, scramble=True, seed=seed).draw(n_samples, dtype=torch.float64)  # (K, 2)
    shift = torch.rand((n_agents, 2), generator=generator, dtype=torch.float64)  # (A, 2)
    u = torch.from_numpy(shifted_uniforms(points.numpy(), shift.numpy()))  # (2, K, A): 2·((points + shift) mod 1) − 1
    # the inverse normal CDF as √2 erfinv(2u - 1): the same values in float64, several times faster than ndtri
    return u.erfinv_().mul_(math.sqrt(2.0)).float()  # (2, K, A)


def standard_normals(
    scheme: str, n_samples: int, n_agents: int, n_steps: int, generator: torch.Generator | None, normals=None,
    independent_draws: bool = False,
) -> torch.Tensor:
    """The standard normals of K paths of ``n_agents`` agents over ``n_steps`` steps.

    Args:
        scheme: one of :data:`SAMPLING_SCHEMES`.
        generator: torch generator; ``normals``: a :class:`~sfem_sumo.rng.NormalStream` to take
            the pseudo-random draws from instead (the live loop's prefetched stream).

    Returns:
        (2, K, A, T) float32 for ``independent``; (2, K, A, 1) for the others (one per path).
    """
    if check_sampling(scheme) in QUASI_RANDOM:
        if independent_draws:  # the same predictive distribution, the K paths drawn independently
            return torch.randn((2, n_samples, n_agents, 1), generator=generator)
        return _sobol_normals(n_samples, n_agents, generator)[..., None]
    shape = (2, n_samples, n_agents, n_steps if scheme == "independent" else 1)
    return normals.take(shape) if normals is not None else torch.randn(shape, generator=generator)


def path_factors(sigma: torch.Tensor, rho: torch.Tensor, scheme: str) -> tuple[torch.Tensor, ...]:
    """Lower-triangular factors ``(f11, f21, f22)`` mapping a path's one normal pair to its offset
    from the mean path at each step (every scheme but ``independent``).

    sigma: (..., T, 2); rho: (..., T). Returns three (..., T) tensors: offset ``(f11 ε0,
    f21 ε0 + f22 ε1)``.
    """
    sx, sy = sigma[..., 0], sigma[..., 1]
    if scheme == "shared":  # Σ_s L_s
        return sx.cumsum(-1), (rho * sy).cumsum(-1), (torch.sqrt(1.0 - rho * rho) * sy).cumsum(-1)
    # Cholesky factor of Σ_{s<=t} Σ_s
    cxx = (sx * sx).cumsum(-1)
    cxy = (rho * sx * sy).cumsum(-1)
    cyy = (sy * sy).cumsum(-1)
    f11 = torch.sqrt(cxx)
    f21 = cxy / f11
    f22 = torch.sqrt((cyy - f21 * f21).clamp(min=0.0))
    return f11, f21, f22


def _needs_calibration(scheme: str, calibration, class_id) -> None:
    if scheme == "calibrated" and (calibration is None or class_id is None):
        raise ValueError("the calibrated scheme needs the checkpoint's calibration and the agents' class ids")


def sample_displacements(
    raw: torch.Tensor,
    n_samples: int,
    generator: torch.Generator | None,
    scheme: str = "independent",
    calibration=None,
    class_id: torch.Tensor | None = None,
    independent_draws: bool = False,
) -> torch.Tensor:
    """K samples of each step's displacement. raw (B, T, N, 5) -> (K, B, T, N, 2).

    ``independent_draws``: for the quasi-random schemes (``sobol``, ``calibrated``), draw each
    path's normal pair independently instead of from one stratified Sobol set: the same
    predictive distribution with independent samples, on which the energy score's pair term is
    unbiased (:func:`sfem_sumo.metrics.energy_scores`).

    ``independent`` draws exactly ``torch.randn((K, B, T, N, 2))`` (the earlier stream); the
    other schemes draw one normal pair per path (see :data:`SAMPLING_SCHEMES`) and return the
    differences of consecutive sampled positions, so a cumulative sum gives the paths.
    ``calibrated`` needs ``calibration`` (a :class:`~sfem_sumo.nets.calibration.RadialCalibration`)
    and ``class_id`` (B, N).
    """
    _needs_calibration(check_sampling(scheme), calibration, class_id)
    mu, sigma, rho = split_params(raw)
    if check_sampling(scheme) == "independent":
        eps = torch.randn((n_samples, *mu.shape), generator=generator, dtype=mu.dtype, device=mu.device)
        dx = mu[..., 0] + sigma[..., 0] * eps[..., 0]
        dy = mu[..., 1] + sigma[..., 1] * (rho * eps[..., 0] + torch.sqrt(1.0 - rho * rho) * eps[..., 1])
        return torch.stack((dx, dy), dim=-1)
    B, T, N, _ = mu.shape
    e = standard_normals(scheme, n_samples, B * N, 1, generator, independent_draws=independent_draws)[..., 0]  # (2, K, B·N)
    e = e.reshape(2, n_samples, B, 1, N).to(dtype=mu.dtype, device=mu.device)  # (2, K, B, 1, N)
    f11, f21, f22 = path_factors(sigma.transpose(1, 2), rho.transpose(1, 2), scheme)  # (B, N, T) each
    f11, f21, f22 = (f.transpose(1, 2) for f in (f11, f21, f22))  # (B, T, N)
    off_x = f11 * e[0]  # (K, B, T, N)
    off_y = f21 * e[0] + f22 * e[1]
    if scheme == "calibrated":
        flat = e.reshape(2, n_samples, B * N)  # (2, K, B·N), b-major as drawn
        g = calibration.radius_factors(flat, class_id.reshape(-1), T)  # (K, B·N, T)
        g = g.reshape(n_samples, B, N, T).transpose(2, 3).to(dtype=mu.dtype)  # (K, B, T, N)
        off_x, off_y = off_x * g, off_y * g
    pos = torch.stack((off_x, off_y), dim=-1) + mu.cumsum(1)  # (K, B, T, N, 2) relative positions
    return torch.diff(pos, dim=2, prepend=torch.zeros_like(pos[:, :, :1]))


def sample_paths(
    raw: torch.Tensor,
    n_samples: int,
    generator: torch.Generator | None,
    scale: float = 1.0,
    start: torch.Tensor | None = None,
    normals=None,
    scheme: str = "independent",
    calibration=None,
    class_id: torch.Tensor | None = None,
    compiled: bool = True,
) -> torch.Tensor:
    """K sampled paths of A agents (the live loop's layout).

    The same distribution as :func:`sample_displacements` followed by a cumulative sum, in the
    (K, A, T) layout of the live loop and with fewer passes over the K-sized arrays. For
    ``independent``, each step's displacement is ``μ + L ε`` with ``L`` the Cholesky factor
    ``[[σx, 0], [ρσy, σy√(1-ρ²)]]``, computed one coordinate plane at a time and summed; for the
    other schemes the position is the mean path plus :func:`path_factors` times one normal pair.

    Args:
        raw: (A, T, 5) raw parameters.
        n_samples: K.
        generator: torch random generator.
        scale: data units per model unit, applied to the paths.
        start: (A, 2) positions the paths start from (default: 0, i.e. relative paths).
        normals: a :class:`~sfem_sumo.rng.NormalStream` to take the standard normals from
            (default: ``torch.randn`` with ``generator``).
        scheme: how the paths' normals are tied over time (:data:`SAMPLING_SCHEMES`).
        calibration, class_id: for ``calibrated``, the checkpoint's
            :class:`~sfem_sumo.nets.calibration.RadialCalibration` and (A,) class ids.
        compiled: float32 paths of the one-pair schemes in one compiled pass
            (:mod:`sfem_sumo.nets.kernels`) instead of torch operations (the same values to
            float32 rounding).

    Returns:
        (K, A, T, 2) positions, data units.
    """
    _needs_calibration(check_sampling(scheme), calibration, class_id)
    mu, sigma, rho = split_params(raw)  # (A, T, 2), (A, T, 2), (A, T)
    base = mu * scale  # (A, T, 2)
    if start is not None:
        base = base.clone()
        base[:, 0] += start  # the first step starts from ``start``: the cumulative sum carries it
    K = int(n_samples)
    A, T = rho.shape
    eps = standard_normals(scheme, K, A, T, generator, normals).to(dtype=mu.dtype, device=mu.device)  # (2, K, A, T|1)
    if scheme == "independent":
        out = torch.empty((K, *mu.shape), dtype=mu.dtype, device=mu.device)  # (K, A, T, 2)
        sx, sy = sigma[..., 0] * scale, sigma[..., 1] * scale  # (A, T)
        # one contiguous plane per coordinate: dx = μx + σx ε0, dy = μy + σy (ρ ε0 + √(1-ρ²) ε1)
        dx = torch.addcmul(base[..., 0], eps[0], sx)  # (K, A, T)
        dy = torch.addcmul(base[..., 1], eps[0], rho * sy)
        dy.addcmul_(eps[1], torch.sqrt(1.0 - rho * rho) * sy)
        torch.cumsum(dx, dim=2, out=out[..., 0])
        torch.cumsum(dy, dim=2, out=out[..., 1])
        return out
    f11, f21, f22 = (f * scale for f in path_factors(sigma, rho, scheme))  # (A, T) each
    mean = base.cumsum(1)  # (A, T, 2)
    e0, e1 = eps[0], eps[1]  # (K, A, 1) each
    if scheme == "calibrated" and T > calibration.n_steps:
        raise ValueError(f"calibration covers {calibration.n_steps} steps, {T} asked for")
    if compiled and mu.dtype == torch.float32 and mu.device.type == "cpu":  # one pass, no (K, A, T) temporaries
        from sfem_sumo.nets.kernels import calibrated_paths, correlated_paths

        m, a, b, c = (x.contiguous().numpy() for x in (mean, f11, f21, f22))
        x0, x1 = e0[..., 0].contiguous().numpy(), e1[..., 0].contiguous().numpy()  # (K, A) each
        if scheme == "calibrated":
            u = torch.expm1(-0.5 * (e0[..., 0].square() + e1[..., 0].square())).neg_()  # (K, A) quantile of |ε|
            rows2, steps2 = calibration.squared_rows()
            paths = calibrated_paths(m, a, b, c, x0, x1, u.numpy(), class_id.long().contiguous().numpy(),
                                     rows2.numpy(), steps2.numpy(), calibration.n_levels)
        else:
            paths = correlated_paths(m, a, b, c, x0, x1)
        return torch.from_numpy(paths)
    out = torch.empty((K, *mu.shape), dtype=mu.dtype, device=mu.device)  # (K, A, T, 2)
    if scheme == "calibrated":  # each path's radius moved to its calibrated quantile, step by step
        # offset_t = R_t(u) · (ε / |ε|) through the path factors, one coordinate plane at a time:
        # x = mean_x + a0 f11, y = mean_y + a0 f21 + a1 f22 with a = R_t · direction (K, A, T)
        inv = (e0.square() + e1.square()).clamp_min_(1e-24).rsqrt_()  # (K, A, 1) 1 / |ε|
        a0 = calibration.radii_at(eps[..., 0], class_id, T).to(dtype=mu.dtype)  # (K, A, T) radii
        a1 = a0 * (e1 * inv)  # (K, A, T)
        a0.mul_(e0 * inv)
        ox, oy = out[..., 0], out[..., 1]  # (K, A, T) strided views
        torch.addcmul(mean[..., 0], a0, f11, out=ox)
        torch.addcmul(mean[..., 1], a0, f21, out=oy)
        oy.addcmul_(a1, f22)
        return out
    # two contiguous passes over (K, A, T, 2): position = mean + ε0 (f11, f21) + ε1 (0, f22)
    torch.addcmul(mean, e0[..., None], torch.stack([f11, f21], dim=-1), out=out)  # e0[..., None]: (K, A, 1, 1)
    out.addcmul_(e1[..., None], torch.stack([torch.zeros_like(f22), f22], dim=-1))
    return out
