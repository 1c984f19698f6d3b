"""The staleness bias of Algorithm 1, predicted from the schedule: per-link ages -> steady edge errors.

Owns the linear equilibrium of the on-board law when every phase a node compares is older than the
task time. Node i, at its task, compares its own phase from a fix g_i old with neighbour j's phase
a_ij old. In a steady state every aircraft circles at the same rate omega, so the node sees
m_ij = e_ij + (omega - omega_hat) (a_ij - g_i), where e_ij is the true error of the pair seen from i and
omega_hat the rate the node advances phases by (0 for the printed algorithm, predict_phase false).
With b_i = sum_j (omega - omega_hat)(a_ij - g_i), u = -s k (B z + b). Equal orbital rates need equal
radii, i.e. equal u_i: B z + b = C 1, and 1^T B = 0 gives C = mean(b). With z = B^T theta - z*,
L theta = B z* - (b - mean(b)) (L = B B^T), so z = B^T L^+ (B z* - (b - mean b)) - z*: on a tree,
z = -B^T L^+ (b - mean b). The common radius is R + c with c = -s k mean(b), and omega = -s V / (R + c).

Ages are expectations over the radio's jitter and loss, from the task and GPS schedules (integer
ticks). Pure functions of numbers: no fleet, no radio, no runner. Assumes still air and equal speeds.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from formation.consensus import incidence_matrix


def delay_cdf(latency_s: float, jitter_s: float, dt_s: float, ticks: np.ndarray) -> np.ndarray:
    """P(a message is delivered within `ticks` ticks of its sending), delay = latency + U(0, jitter)
    rounded up to whole ticks, at least one (formation.radio)."""
    ticks = np.asarray(ticks, dtype=float)
    edge = (ticks + 1e-9) * dt_s  # ceil(delay / dt - 1e-9) <= x  <=>  delay <= (x + 1e-9) dt
    if jitter_s > 0.0:
        p = np.clip((edge - latency_s) / jitter_s, 0.0, 1.0)
    else:
        p = (latency_s <= edge).astype(float)
    return np.where(ticks >= 1, p, 0.0)


def expected_age_s(task_ticks: np.ndarray, send_ticks: np.ndarray, send_stamps_s: np.ndarray, dt_s: float,
                   latency_s: float, jitter_s: float, loss: float, depth: int = 12) -> float:
    """Mean age (GPS time of the task minus the stamp) of the newest message from a neighbour at each
    of the receiver's tasks, given that one has arrived. send_ticks ascending, stamps aligned with them.

    The newest delivered of the last `depth` sends before a task is message m with probability
    q_m prod_{newer} (1 - q), q = (1 - loss) P(delay <= task - send)."""
    T = np.asarray(task_ticks)
    S = np.asarray(send_ticks)
    stamps = np.asarray(send_stamps_s, dtype=float)
    if T.size == 0 or S.size == 0:
        return math.nan
    k = np.searchsorted(S, T, side="left")  # sends strictly before T (a send at T is not seen)
    idx = k[:, None] - 1 - np.arange(depth)[None, :]
    valid = idx >= 0
    idx = np.maximum(idx, 0)
    q = np.where(valid, (1.0 - loss) * delay_cdf(latency_s, jitter_s, dt_s, T[:, None] - S[idx]), 0.0)
    none_newer = np.concatenate((np.ones((T.size, 1)), np.cumprod(1.0 - q, axis=1)[:, :-1]), axis=1)
    p = q * none_newer  # this one is the newest delivered
    w = float(p.sum())
    return float(np.sum(p * (T[:, None] * dt_s - stamps[idx])) / w) if w > 0 else math.nan


class _Laplacian:
    """Solves L theta = r for r summing to zero on each connected component (theta: zero mean on each),
    by an LU of L + sum_c 1_c 1_c^T / n_c, which is regular."""

    def __init__(self, B: np.ndarray) -> None:
        from scipy.sparse.csgraph import connected_components

        L = B @ B.T
        n = L.shape[0]
        _, self.labels = connected_components(np.abs(L) > 0, directed=False)
        self.counts = np.bincount(self.labels, minlength=self.labels.max() + 1 if n else 0)
        P = (self.labels[:, None] == self.labels[None, :]) / self.counts[self.labels][:, None]
        self.M = L + P

    def centred(self, b: np.ndarray) -> np.ndarray:
        """b minus its mean over each component."""
        return b - (np.bincount(self.labels, b, self.counts.size) / self.counts)[self.labels]

    def solve(self, r: np.ndarray) -> np.ndarray:
        return np.linalg.solve(self.M, r)


def equilibrium_edge_errors(edges: Sequence[tuple[int, int]], n: int, desired_rad, b: np.ndarray,
                            _solver: _Laplacian | None = None) -> np.ndarray:
    """z at the equilibrium B z + b = mean(b) 1 (the mean over each connected component: equal rates are
    forced only within one) with z = B^T theta - z* (edge errors, rad)."""
    B = incidence_matrix(edges, n)
    lap = _Laplacian(B) if _solver is None else _solver
    zs = np.asarray(desired_rad, dtype=float)
    return B.T @ lap.solve(B @ zs - lap.centred(b)) - zs


def predicted_bias(edges: Sequence[tuple[int, int]], n: int, desired_rad, ages_s: Mapping[tuple[int, int], float],
                   own_ages_s: Sequence[float], speed_mps: float, radius_m: float, gain_m_per_rad: float,
                   direction: int, rate_hat=None) -> tuple[np.ndarray, float]:
    """Steady edge errors (rad, one per edge) and the common phase rate (rad/s).

    ages_s[(i, j)]: mean age of j's phase at i's tasks; own_ages_s[i]: mean age of i's own fix at its
    tasks. rate_hat: the rate the nodes advance phases by, None for the printed algorithm (no
    prediction), a number, or "exact" for a prediction at the true common rate.
    """
    g = np.asarray(own_ages_s, dtype=float)
    omega = -direction * speed_mps / radius_m
    B = incidence_matrix(edges, n)
    lap = _Laplacian(B)  # once: only b changes between the steps
    z = np.zeros(len(edges))
    for _ in range(8):  # omega depends on the common radius, which depends on b: a few fixed-point steps
        w_hat = 0.0 if rate_hat is None else (omega if rate_hat == "exact" else float(rate_hat))
        b = np.zeros(n)
        for (i, j), a in ages_s.items():
            b[i] += (omega - w_hat) * (a - g[i])
        z = equilibrium_edge_errors(edges, n, desired_rad, b, lap)
        c = -direction * gain_m_per_rad * float(b.mean())
        omega = -direction * speed_mps / (radius_m + c)
    return z, omega
