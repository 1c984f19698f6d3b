"""Read aircraft/wing15/aero.xml (the script-written JSBSim aerodynamics) with ElementTree, for
tests that check JSBSim and the reports against the tables themselves."""

from __future__ import annotations

import functools
import xml.etree.ElementTree as ET

import numpy as np

from fdm.jsbsim_wing import DEFAULT_AIRCRAFT_DIR

FT = 0.3048


class AeroTables:
    def __init__(self, root: ET.Element):
        self.root = root

    def _table(self, fn_name: str, index: int = 0) -> ET.Element:
        fn = self.root.find(f".//function[@name='{fn_name}']")
        return list(fn.iter("table"))[index]

    @staticmethod
    def _grid(table: ET.Element):
        rows = [r.split() for r in table.find("tableData").text.strip().splitlines()]
        cols = np.array(rows[0], dtype=float) * FT  # ft/s -> m/s
        data = np.array(rows[1:], dtype=float)
        return data[:, 0], cols, data[:, 1:]

    def _bilinear(self, table, alpha_deg: float, v_mps: float) -> float:
        a, v, z = self._grid(table)
        along_a = np.array([np.interp(alpha_deg, a, z[:, j]) for j in range(len(v))])
        return float(np.interp(v_mps, v, along_a))

    def lift(self, alpha_deg: float, v_mps: float) -> float:
        """CL of the clean wing (elevons neutral, no pitch rate)."""
        return self._bilinear(self._table("aero/cl-basic"), alpha_deg, v_mps)

    def drag(self, alpha_deg: float, v_mps: float) -> float:
        return self._bilinear(self._table("aero/force/drag"), alpha_deg, v_mps)

    def moment(self, alpha_deg: float, v_mps: float) -> float:
        return self._bilinear(self._table("aero/moment/pitch"), alpha_deg, v_mps)

    _DERIV = {"CLde": ("aero/cl-static", 0), "Cmde": ("aero/moment/pitch", 2)}

    def derivative(self, name: str, alpha_deg: float) -> float:
        fn, i = self._DERIV[name]
        rows = np.array(self._table(fn, i).find("tableData").text.split(), dtype=float).reshape(-1, 2)
        return float(np.interp(alpha_deg, rows[:, 0], rows[:, 1]))

    def slope(self, name: str, alpha_deg: float) -> float:
        """d(derivative)/d alpha per rad, over +-1 deg."""
        return (self.derivative(name, alpha_deg + 1) - self.derivative(name, alpha_deg - 1)) / np.radians(2)


@functools.cache
def aero_tables(model: str = "wing15") -> AeroTables:
    return AeroTables(ET.parse(DEFAULT_AIRCRAFT_DIR / model / "aero.xml").getroot())
