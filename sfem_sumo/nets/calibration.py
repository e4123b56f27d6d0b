"""Radial calibration of the Gaussian head's path distribution (the ``calibrated`` sampling scheme).

The ``correlated``/``sobol`` schemes give each path one standard normal pair ``ε`` and place
the path at ``mean_t + C_t ε`` (``C_t`` the Cholesky factor of the position covariance at step
``t``, :func:`~sfem_sumo.nets.gaussian.path_factors`). If the model were calibrated, the true
future's *normalised radius* ``r_t = |C_t⁻¹ (truth_t − mean_t)|`` would follow the radius law of a
2-D standard normal (Rayleigh: ``P(r ≤ x) = 1 − exp(−x²/2)``). On SDD it does not: the true radii
are both more concentrated near zero and heavier-tailed (``docs/results.md``, "Sampling").

:class:`RadialCalibration` stores, per class and future step, the empirical quantiles of the true
normalised radius on the data it was fitted on (a checkpoint's training split). Sampling keeps the
model's mean, covariance shape and each path's direction ``ε / |ε|``, and moves the path's radius
from its Rayleigh quantile ``u = 1 − exp(−|ε|²/2)`` to the fitted quantile at the same ``u``,
step by step (one ``u`` per path, so each path stays at one quantile over time). With the Rayleigh
quantiles as the table this is exactly the ``sobol`` scheme.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from sfem_sumo.classes import CLASS_NAMES

#: quantile levels of the table: ``(i + 0.5) / N_LEVELS``; radii beyond the outer levels are held at them
N_LEVELS = 200
#: classes with fewer fitted agents than this use the table of all classes pooled
MIN_CLASS_AGENTS = 2000


def quantile_levels(n_levels: int = N_LEVELS) -> np.ndarray:
    """(Q,) the table's quantile levels ``(i + 0.5) / Q``."""
    return (np.arange(n_levels) + 0.5) / n_levels


def rayleigh_quantiles(levels: np.ndarray) -> np.ndarray:
    """Radius of a 2-D standard normal at quantile ``levels``: ``√(−2 ln(1 − u))``."""
    return np.sqrt(-2.0 * np.log1p(-np.asarray(levels, dtype=np.float64)))


@dataclass(frozen=True)
class RadialCalibration:
    """Per class and step, the quantiles of the true normalised radius.

    Attributes:
        radii: (C, T, Q) float32 table, C = ``len(CLASS_NAMES)``; row ``c`` is class ``c``'s table,
            or the pooled one where the class had fewer than ``MIN_CLASS_AGENTS`` agents.
        per_class: (C,) bool, whether row ``c`` was fitted on class ``c`` alone.
        n_agents: number of agent-windows fitted on.
    """

    radii: torch.Tensor
    per_class: torch.Tensor
    n_agents: int

    def __post_init__(self) -> None:
        if self.radii.ndim != 3 or self.radii.shape[0] != len(CLASS_NAMES):
            raise ValueError(f"calibration table must be (classes={len(CLASS_NAMES)}, T, Q), got {tuple(self.radii.shape)}")
        if self.radii.shape[2] < 2:
            raise ValueError("calibration table needs at least two quantile levels")
        r = self.radii
        if not bool(torch.isfinite(r).all()) or bool((r < 0).any()) or bool((r[..., 1:] < r[..., :-1]).any()):
            raise ValueError("calibration radii must be finite, >= 0 and non-decreasing along the levels")
        # the table as rows of T squared radii, one per (class, level), and the step to the next
        # level: sampling copies whole rows
        sq = r.float().square()  # (C, T, Q)
        step = torch.cat([sq[..., 1:] - sq[..., :-1], torch.zeros_like(sq[..., :1])], -1)
        object.__setattr__(self, "_rows2", sq.permute(0, 2, 1).reshape(-1, r.shape[1]).contiguous())  # (C·Q, T)
        object.__setattr__(self, "_steps2", step.permute(0, 2, 1).reshape(-1, r.shape[1]).contiguous())

    def squared_rows(self) -> tuple[torch.Tensor, torch.Tensor]:
        """The table as rows of squared radii: (C·Q, T) per (class, level) row, and the step
        to the next level's row (0 at the last level), both float32 (what sampling reads)."""
        return self._rows2, self._steps2

    @property
    def n_levels(self) -> int:
        """Q, the quantile levels of the table."""
        return int(self.radii.shape[2])

    @property
    def n_steps(self) -> int:
        return int(self.radii.shape[1])

    @classmethod
    def identity(cls, n_steps: int, n_levels: int = N_LEVELS) -> RadialCalibration:
        """The table of a calibrated Gaussian (Rayleigh quantiles): sampling equals ``sobol``."""
        q = torch.tensor(rayleigh_quantiles(quantile_levels(n_levels)), dtype=torch.float32)  # (Q,)
        radii = q.expand(len(CLASS_NAMES), n_steps, n_levels).contiguous()
        return cls(radii=radii, per_class=torch.zeros(len(CLASS_NAMES), dtype=torch.bool), n_agents=0)

    @classmethod
    def fit(
        cls, radii: np.ndarray, class_id: np.ndarray, n_levels: int = N_LEVELS, min_class_agents: int = MIN_CLASS_AGENTS
    ) -> RadialCalibration:
        """Fit from true normalised radii (A, T) of agents with classes (A,)."""
        radii = np.asarray(radii, dtype=np.float64)
        class_id = np.asarray(class_id)
        if radii.ndim != 2 or radii.shape[0] != class_id.shape[0] or radii.shape[0] == 0:
            raise ValueError("need radii (A, T) and class ids (A,) for at least one agent")
        levels = quantile_levels(n_levels)
        pooled = np.quantile(radii, levels, axis=0).T  # (T, Q)
        table = np.broadcast_to(pooled, (len(CLASS_NAMES), *pooled.shape)).copy()
        per_class = np.zeros(len(CLASS_NAMES), dtype=bool)
        for c in range(len(CLASS_NAMES)):
            sel = class_id == c
            if sel.sum() >= min_class_agents:
                table[c] = np.quantile(radii[sel], levels, axis=0).T
                per_class[c] = True
        return cls(
            radii=torch.tensor(table, dtype=torch.float32),
            per_class=torch.from_numpy(per_class),
            n_agents=int(radii.shape[0]),
        )

    def scaled(self, tau: float) -> RadialCalibration:
        """The same table with every radius multiplied by ``tau`` (> 0): sampling with it equals
        sampling the unscaled table with every predicted σ multiplied by ``tau``."""
        if not (tau > 0 and math.isfinite(tau)):
            raise ValueError(f"spread factor must be positive and finite, got {tau!r}")
        return RadialCalibration(radii=self.radii * float(tau), per_class=self.per_class.clone(), n_agents=self.n_agents)

    def to_dict(self) -> dict:
        """Plain tensors and numbers (a checkpoint field, loadable with ``weights_only=True``)."""
        return {"radii": self.radii.clone(), "per_class": self.per_class.clone(), "n_agents": int(self.n_agents)}

    @classmethod
    def from_dict(cls, d: dict) -> RadialCalibration:
        return cls(radii=d["radii"].float(), per_class=d["per_class"].bool(), n_agents=int(d["n_agents"]))

    def radius_factors(self, eps: torch.Tensor, class_id: torch.Tensor, n_steps: int) -> torch.Tensor:
        """Per path and step, the factor that moves ``|ε|`` to its calibrated radius: (K, A, T)
        ``R_t(u) / |ε|``, with the arguments and ``R_t(u)`` of :meth:`radii_at`."""
        r2 = eps[0].float().square() + eps[1].float().square()  # (K, A)
        return self.radii_at(eps, class_id, n_steps).mul_(r2.clamp_min(1e-24).rsqrt()[..., None])

    def radii_at(self, eps: torch.Tensor, class_id: torch.Tensor, n_steps: int) -> torch.Tensor:
        """Per path and step, the calibrated radius ``R_t(u)`` of the path's normal pair.

        Args:
            eps: (2, K, A) one standard normal pair per path.
            class_id: (A,) int class ids.
            n_steps: T ≤ :attr:`n_steps`, the steps wanted.

        Returns:
            (K, A, T) radii ``R_t(u)``, ``u = 1 − exp(−|ε|²/2)`` the quantile of ``|ε|`` under
            the Gaussian, ``R_t`` the table interpolated linearly in ``R²`` between its levels and
            held at the outer ones.
        """
        if n_steps > self.n_steps:
            raise ValueError(f"calibration covers {self.n_steps} steps, {n_steps} asked for")
        Q = self.radii.shape[2]
        r2 = eps[0].float().square() + eps[1].float().square()  # (K, A) squared radius
        u = -torch.expm1(-0.5 * r2)  # (K, A) the radius's quantile under the Gaussian
        pos = (u * Q - 0.5).clamp(0.0, Q - 1.0)  # fractional index into the levels
        i0 = pos.floor().long().clamp(max=Q - 2)  # (K, A)
        w = (pos - i0).reshape(-1, 1)  # (K·A, 1)
        # one row of T squared radii per path and level: (K·A) row copies, no per-element gather
        idx = (class_id.long()[None, :] * Q + i0).reshape(-1)  # (K·A,) row of (class, level)
        lo2 = self._rows2.index_select(0, idx)  # (K·A, T_all)
        step2 = self._steps2.index_select(0, idx)
        # linear in the squared radius (for the Gaussian's own table r² = −2 ln(1 − u), close to
        # linear in u where r is small, where interpolating r itself is not)
        return lo2.addcmul_(step2, w).sqrt_().reshape(*i0.shape, -1)[..., :n_steps]  # (K, A, T)


def normalised_radii(offset: torch.Tensor, f11: torch.Tensor, f21: torch.Tensor, f22: torch.Tensor) -> torch.Tensor:
    """``|C_t⁻¹ offset_t|`` for offsets (…, T, 2) from the mean path and path factors (…, T) each."""
    e0 = offset[..., 0] / f11
    e1 = (offset[..., 1] - f21 * e0) / f22
    return torch.sqrt(e0 * e0 + e1 * e1)


def describe(cal: RadialCalibration) -> str:
    """One line: agents fitted, classes with their own table, the final step's median radius."""
    names = [CLASS_NAMES[c] for c in range(len(CLASS_NAMES)) if bool(cal.per_class[c])]
    med = float(cal.radii[0, -1, cal.radii.shape[2] // 2])
    gauss = math.sqrt(2 * math.log(2))
    return (
        f"radial calibration on {cal.n_agents:,} agent-windows; own tables for {', '.join(names) or 'no class'}; "
        f"class 0 final-step median radius {med:.2f} (a calibrated Gaussian: {gauss:.2f})"
    )
