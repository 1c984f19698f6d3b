from experiments.simulation.vehicles.sixdof import *  # noqa: F401,F403
from experiments.simulation.vehicles.sixdof import SIXDOF_VARS, WIND_VARS, build_air, build_vehicles, initial_heading  # noqa: F401
