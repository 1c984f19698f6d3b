"""Radius consensus in matrix form: u_r = -s k B wrap(B^T theta - z*), saturated.

Owns the incidence matrix of an edge list, the fleet-wide application of a formation law
(``formation.laws``), the cycle test and the linearised convergence rates. This matrix form is the fast path for large fleets and the
test oracle for the on-board nodes; it reads a phase per aircraft and nothing else.

Sign: s is the direction of travel (+1 clockwise, -1 counter-clockwise). Eq. 10 as printed,
u_r = k B z, is this law with s = -1 only; for clockwise travel it pushes the phases apart.
An aircraft ahead (z > 0 in its direction of travel) gets a larger radius and falls back.

Linearisation: theta_dot_i = -s V / (R + u_i) ~ -s V / R + s V u_i / R^2, so
z_dot = -(V k / R^2) B^T B (z - z*), whose rates are V k lambda_i(B^T B) / R^2 (positive on a tree).
"""

from __future__ import annotations

import warnings

import numpy as np
import scipy.sparse
import scipy.sparse.linalg

from formation.laws import ConsensusLaw, FormationLaw, LawSettings, wrap_pi

# Up to this many edges every mode of B^T B is computed, densely (eigh: O(m^3), ~1 s at 2000); beyond,
# only the SPARSE_RATE_MODES slowest modes, by sparse shift-invert Lanczos. The slowest modes set the
# convergence time; the fast ones of a big fleet die within a few task periods and a 10 000-mode
# spectrum (or its 10 000 x 10 000 eigenvectors, 800 MB) is not worth its minutes.
DENSE_RATE_MAX_EDGES = 2000
SPARSE_RATE_MODES = 8


class GraphCycleWarning(UserWarning):
    """The formation graph has a cycle: the paper's stability result needs a tree."""


def incidence_matrix(edges, n: int) -> np.ndarray:
    """B (n x |E|): +1 at the tail i, -1 at the head j of each edge (i, j), as eq. 6."""
    edges = np.asarray(edges, dtype=int).reshape(-1, 2)
    if edges.size and (edges.min() < 0 or edges.max() >= n):
        raise ValueError(f"edge endpoints must be in 0..{n - 1}")
    if np.any(edges[:, 0] == edges[:, 1]):
        raise ValueError("an edge cannot join an aircraft to itself")
    B = np.zeros((n, len(edges)))
    cols = np.arange(len(edges))
    B[edges[:, 0], cols] = 1.0
    B[edges[:, 1], cols] = -1.0
    return B


def has_cycle(edges, n: int) -> bool:
    """True when the undirected graph has a cycle (repeated edges count as one)."""
    parent = list(range(n))

    def find(a: int) -> int:
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    seen = set()
    for i, j in edges:
        key = (min(i, j), max(i, j))
        if key in seen:
            continue
        seen.add(key)
        ri, rj = find(i), find(j)
        if ri == rj:
            return True
        parent[ri] = rj
    return False


def predicted_rates(B: np.ndarray, speed_mps: float, gain_m_per_rad: float, radius_m: float) -> np.ndarray:
    """Linearised rates V k lambda_i(B^T B) / R^2 (1/s), ascending: one per edge mode."""
    lam = np.linalg.eigvalsh(B.T @ B)
    return speed_mps * gain_m_per_rad * lam / radius_m**2


def edge_modes(edges, n: int, dense_max: int = DENSE_RATE_MAX_EDGES, k_sparse: int = SPARSE_RATE_MODES):
    """Eigenvalues (ascending) and eigenvectors (columns) of B^T B, and which of them were computed.

    Up to `dense_max` edges: all of them (numpy eigh, as before). Beyond: the `k_sparse` smallest,
    from scipy's ARPACK in shift-invert mode about sigma = 0 on a tree (B^T B is then positive
    definite) and just below 0 otherwise (a cycle's null modes), with a fixed start vector so that
    the same graph gives the same numbers. Returns (lam, vecs, note), note "all" or "slowest K of M".
    """
    edges = np.asarray(edges, dtype=int).reshape(-1, 2)
    m = len(edges)
    if m == 0:
        return np.zeros(0), np.zeros((0, 0)), "all"
    if m <= dense_max or k_sparse >= m - 1:
        B = incidence_matrix(edges, n)
        lam, vecs = np.linalg.eigh(B.T @ B)
        return lam, vecs, "all"
    cols = np.arange(m)
    B = scipy.sparse.csc_matrix(
        (np.r_[np.ones(m), -np.ones(m)], (np.r_[edges[:, 0], edges[:, 1]], np.r_[cols, cols])), shape=(n, m)
    )
    L = (B.T @ B).tocsc()
    sigma = 0.0 if not has_cycle(edges.tolist(), n) else -1e-9
    v0 = np.linspace(1.0, 2.0, m)  # any fixed vector not orthogonal to the slow modes
    lam, vecs = scipy.sparse.linalg.eigsh(L, k=k_sparse, sigma=sigma, which="LM", v0=v0)
    order = np.argsort(lam)
    return lam[order], vecs[:, order], f"slowest {k_sparse} of {m}"


def rates_from_eigenvalues(lam, speed_mps: float, gain_m_per_rad: float, radius_m: float) -> np.ndarray:
    """V k lambda / R^2 (1/s)."""
    return speed_mps * gain_m_per_rad * np.asarray(lam) / radius_m**2


class RadiusConsensus:
    """The matrix form for a whole fleet: every aircraft's law applied to true phases at once.

    The law (``formation.laws``; the paper's by default) gets one row per aircraft and neighbour, in
    edge order, as each on-board node's table holds them: the same phases give the same u_r as the
    nodes, bit for bit. B^T theta is applied through the edge endpoint indices, so a chain of 10 000
    aircraft costs O(n), not O(n^2).
    """

    def __init__(self, edges, n, desired_rad, gain_m_per_rad, max_radius_change_m, direction, warn=True,
                 law: FormationLaw | None = None):
        edges = np.asarray(edges, dtype=int).reshape(-1, 2)
        if edges.size and (edges.min() < 0 or edges.max() >= n):
            raise ValueError(f"edge endpoints must be in 0..{n - 1}")
        if np.any(edges[:, 0] == edges[:, 1]):
            raise ValueError("an edge cannot join an aircraft to itself")
        if warn and has_cycle(edges.tolist(), n):
            warnings.warn(
                "formation graph has a cycle: the convergence result of the paper holds for trees only",
                GraphCycleWarning,
                stacklevel=2,
            )
        self.n = int(n)
        self.edges = edges
        self.tail = edges[:, 0].copy()
        self.head = edges[:, 1].copy()
        self.desired_rad = np.broadcast_to(np.asarray(desired_rad, dtype=float), (len(edges),)).copy()
        self.gain_m_per_rad = float(gain_m_per_rad)
        self.max_radius_change_m = float(max_radius_change_m)
        self.direction = int(direction)
        self.law = law if law is not None else ConsensusLaw(
            LawSettings(self.direction, self.gain_m_per_rad, self.max_radius_change_m))
        # the rows of every table: edge k gives its tail the row (tail, head, z*_k) and its head the
        # row (head, tail, -z*_k), edge after edge (a node's table is filled in that order)
        m = len(edges)
        self._owner = np.stack([self.tail, self.head], axis=1).reshape(2 * m)
        self._other = np.stack([self.head, self.tail], axis=1).reshape(2 * m)
        self._offset = np.stack([self.desired_rad, -self.desired_rad], axis=1).reshape(2 * m)

    def edge_errors(self, theta: np.ndarray) -> np.ndarray:
        """wrap(B^T theta - z*) (rad), one per edge: the logged phase error."""
        return wrap_pi(theta[self.tail] - theta[self.head] - self.desired_rad)

    def radius_correction(self, theta: np.ndarray) -> np.ndarray:
        """u_r per aircraft (m), from the law over every aircraft's rows."""
        return self.law.radius_correction(theta[self._owner], theta[self._other], self._offset, self._owner, self.n)
