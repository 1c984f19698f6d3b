"""The aircraft models a run can fly, behind one interface (``base.Vehicles``), found by config name.

Importing the package registers the built-in kinds: ``kinematic`` (the paper's unicycle model),
``jsbsim`` (the 6-DOF wing under its autopilot) and ``array6dof`` (the same wings and autopilot, the
wings flown as one array twin of JSBSim, fdm/array6dof). A new kind is one file with a class that
follows ``base.Vehicles`` and ``register_vehicle``.
"""

from experiments.simulation.vehicles.base import VEHICLES, Vehicles, build_air, build_vehicles, register_vehicle
from experiments.simulation.vehicles.kinematic import KinematicVehicles, initial_heading
from experiments.simulation.vehicles.sixdof import SIXDOF_VARS, SixDofVehicles
from experiments.simulation.vehicles.array6dof import ArraySixDofVehicles

__all__ = ["VEHICLES", "Vehicles", "register_vehicle", "build_vehicles", "build_air", "KinematicVehicles",
           "SixDofVehicles", "ArraySixDofVehicles", "SIXDOF_VARS", "initial_heading"]
