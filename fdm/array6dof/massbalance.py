"""Mass, CG and inertia of every wing (JSBSim's models/FGMassBalance.cpp over arrays).

Owns the ``inertia/`` properties: empty weight, point masses (``inertia/pointmass-weight-lbs[i]``
and their locations are writable, as in JSBSim), total weight and mass, the CG in the
structural frame (inches) and the inertia matrix about the CG in body axes (slug ft^2):
J = J_base + the empty weight's parallel-axis term + each point mass's, every term
m (|v|^2 I - v v^T) with v = StructuralToBody(location) = ((cg_x - x), (y - cg_y), (cg_z - z))/12.
It never touches the state or the forces; it does not move the body location when the CG
moves (JSBSim's NudgeBodyLocation): the CG of the aircraft here only moves if a point mass
off the CG is changed in flight, which no caller does (docs/array6dof.md).
"""

from __future__ import annotations

import numpy as np
from numba import njit

SLUGTOLB = 32.174049  # FGJSBBase::slugtolb
LBTOSLUG = 1.0 / SLUGTOLB
INCHTOFT = 1.0 / 12.0


class MassBalance:
    """Registers the inertia/ rows in the store and computes them (``run``)."""

    def __init__(self, ac, store):
        ine = ac.inertia_slugft2
        ixx, iyy, izz = ine["ixx"], ine["iyy"], ine["izz"]
        ixy, ixz, iyz = ine["ixy"], ine["ixz"], ine["iyz"]
        # FGMassBalance::Load: J_base = [[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]]
        self.base_j = np.array([[ixx, -ixy, -ixz], [-ixy, iyy, -iyz], [-ixz, -iyz, izz]], dtype=np.float64)
        self.base_cg = np.array(ac.cg_in, dtype=np.float64)
        self.empty = float(ac.empty_weight_lbs)
        s = store
        npm = len(ac.pointmasses)
        self.pm_rows = np.zeros((max(npm, 1), 4), dtype=np.int64)
        for i, pm in enumerate(ac.pointmasses):
            sfx = "" if i == 0 else f"[{i}]"
            self.pm_rows[i, 0] = s.add(f"inertia/pointmass-weight-lbs{sfx}", pm.weight_lbs)
            for k, ax in enumerate("XYZ"):
                self.pm_rows[i, 1 + k] = s.add(f"inertia/pointmass-location-{ax}-inches{sfx}", pm.location_in[k])
        self.npm = npm
        s.add("inertia/empty-weight-lbs", self.empty, writable=False)
        names = ["inertia/weight-lbs", "inertia/mass-slugs", "inertia/cg-x-in", "inertia/cg-y-in",
                 "inertia/cg-z-in", "inertia/ixx-slugs_ft2", "inertia/iyy-slugs_ft2", "inertia/izz-slugs_ft2",
                 "inertia/ixy-slugs_ft2", "inertia/ixz-slugs_ft2", "inertia/iyz-slugs_ft2"]
        self.out_rows = np.array([s.add(n, 0.0, writable=False) for n in names], dtype=np.int64)

    def run(self, P):
        mass_balance(P, self.pm_rows, self.npm, self.out_rows, self.empty, self.base_cg, self.base_j)


@njit(cache=True, error_model="numpy")
def _pm_inertia(m, vx, vy, vz, J):
    sx, sy, sz = m * vx, m * vy, m * vz
    xx, yy, zz = sx * vx, sy * vy, sz * vz
    xy, xz, yz = -sx * vy, -sx * vz, -sy * vz
    J[0, 0] += yy + zz
    J[0, 1] += xy
    J[0, 2] += xz
    J[1, 0] += xy
    J[1, 1] += xx + zz
    J[1, 2] += yz
    J[2, 0] += xz
    J[2, 1] += yz
    J[2, 2] += xx + yy


@njit(cache=True, error_model="numpy")
def mass_balance(P, pm_rows, npm, out, empty, base_cg, base_j):
    n = P.shape[1]
    J = np.empty((3, 3))
    Jpm = np.empty((3, 3))
    for i in range(n):
        w = 0.0
        mx = 0.0
        my = 0.0
        mz = 0.0
        for k in range(npm):
            wk = P[pm_rows[k, 0], i]
            w += wk
            mx += wk * P[pm_rows[k, 1], i]
            my += wk * P[pm_rows[k, 2], i]
            mz += wk * P[pm_rows[k, 3], i]
        weight = empty + w
        cgx = (empty * base_cg[0] + mx) / weight
        cgy = (empty * base_cg[1] + my) / weight
        cgz = (empty * base_cg[2] + mz) / weight
        for a in range(3):
            for b in range(3):
                J[a, b] = base_j[a, b]
                Jpm[a, b] = 0.0
        _pm_inertia(LBTOSLUG * empty, INCHTOFT * (cgx - base_cg[0]), INCHTOFT * (base_cg[1] - cgy),
                    INCHTOFT * (cgz - base_cg[2]), J)
        for k in range(npm):
            _pm_inertia(LBTOSLUG * P[pm_rows[k, 0], i], INCHTOFT * (cgx - P[pm_rows[k, 1], i]),
                        INCHTOFT * (P[pm_rows[k, 2], i] - cgy), INCHTOFT * (cgz - P[pm_rows[k, 3], i]), Jpm)
        P[out[0], i] = weight
        P[out[1], i] = LBTOSLUG * weight
        P[out[2], i] = cgx
        P[out[3], i] = cgy
        P[out[4], i] = cgz
        P[out[5], i] = J[0, 0] + Jpm[0, 0]
        P[out[6], i] = J[1, 1] + Jpm[1, 1]
        P[out[7], i] = J[2, 2] + Jpm[2, 2]
        # JSBSim reports the products of inertia with the matrix's sign flipped back
        P[out[8], i] = -(J[0, 1] + Jpm[0, 1])
        P[out[9], i] = -(J[0, 2] + Jpm[0, 2])
        P[out[10], i] = -(J[1, 2] + Jpm[1, 2])


def inertia_matrix(P, out_rows, dst):
    """The (n, 3, 3) inertia matrix about the CG (JSBSim's mJ) from the inertia/ rows."""
    ixx, iyy, izz, ixy, ixz, iyz = (P[out_rows[k]] for k in range(5, 11))
    dst[:, 0, 0] = ixx
    dst[:, 1, 1] = iyy
    dst[:, 2, 2] = izz
    dst[:, 0, 1] = dst[:, 1, 0] = -ixy
    dst[:, 0, 2] = dst[:, 2, 0] = -ixz
    dst[:, 1, 2] = dst[:, 2, 1] = -iyz
    return dst
