"""Interaction graphs of the SFEM-GCN paper, vectorised over batches of padded scenes.

Position graph (paper Eq. position): ``A^p_t(i,j) = 1/||p^i_t - p^j_t||``, 0 when equal.
Velocity graph: the same kernel over per-step displacements ``v_t = p_t - p_{t-1}``.

Bounded kernel (a choice the paper leaves open, see ``docs/model.md``): the distance is clamped
from below at ``eps`` before inverting, so nearly coincident agents or nearly equal velocities give
at most ``1/eps`` instead of an explosion; exactly equal ones give 0 as in the paper. Differences
are computed directly (never ``torch.cdist``'s matrix-product shortcut, which reads small gaps
as 0). Padded agents have no edges.
"""

from __future__ import annotations

import torch


def inverse_distance_kernel(x: torch.Tensor, pair_mask: torch.Tensor, eps: float) -> torch.Tensor:
    """Bounded inverse-distance adjacency.

    Args:
        x: (B, T, N, 2) node coordinates (positions or displacements).
        pair_mask: (B, 1, N, N) bool, True where both agents are real.
        eps: lower bound on the distance; the kernel never exceeds ``1/eps``.

    Returns:
        (B, T, N, N) with ``A[b,t,i,j] = 1/max(||x_i - x_j||, eps)`` when ``x_i != x_j``, else 0.
    """
    diff = x[:, :, :, None, :] - x[:, :, None, :, :]  # (B, T, N, N, 2)
    dist = torch.sqrt((diff * diff).sum(-1))  # (B, T, N, N)
    kernel = torch.where(dist > 0, 1.0 / dist.clamp(min=eps), torch.zeros_like(dist))
    return kernel * pair_mask


def within_radius(xy: torch.Tensor, radius: float) -> torch.Tensor:
    """(B, N, 2) positions -> (B, N, N) bool: pairs closer than ``radius`` (self pairs included)."""
    diff = xy[:, :, None, :] - xy[:, None, :, :]  # (B, N, N, 2)
    return (diff * diff).sum(-1) < radius * radius


def normalized_adjacency(adj: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """``Λ^{-1/2} (A + I) Λ^{-1/2}`` per step, Λ the row-sum degree of ``A + I``.

    Args:
        adj: (B, T, N, N) non-negative adjacency (zero at padded rows/columns).
        mask: (B, N) bool real agents.

    Returns:
        (B, T, N, N). Padded agents keep only their self-loop (degree 1), so they never mix with
        real ones. With ``adj >= 0`` the degree is at least 1: no division by zero.
    """
    N = adj.shape[-1]
    eye = torch.eye(N, dtype=adj.dtype, device=adj.device)
    a = adj + eye  # (B, T, N, N)
    deg_inv_sqrt = a.sum(-1).rsqrt()  # (B, T, N)
    return deg_inv_sqrt[..., :, None] * a * deg_inv_sqrt[..., None, :]


def nonnegative_normalized(fused: torch.Tensor, pair_mask: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Learned fusion output -> normalised adjacency: softplus (>= 0), padding masked, normalised.

    Args:
        fused: (B, N, N, T) raw output of a fusion layer.
        pair_mask: (B, 1, N, N) bool real pairs; mask: (B, N) bool real agents.

    Returns:
        (B, T, N, N) ``Λ^{-1/2}(softplus(fused) + I)Λ^{-1/2}``.
    """
    adj = torch.nn.functional.softplus(fused).permute(0, 3, 1, 2) * pair_mask  # (B, T, N, N), >= 0
    return normalized_adjacency(adj, mask)
