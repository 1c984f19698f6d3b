"""The composition of a run: config -> vehicles, sensors, formation, guidance, recorder -> the tick schedule.

``simulate(cfg)`` runs one experiment and returns its labelled dataset (``experiments.runfile`` says
what is in it). Nothing here reads a saved run or draws a plot: that is ``experiments.analysis``.
"""

from experiments.simulation.config import Config, ConfigError, load_config, parse_config
from experiments.simulation.runner import RunResult, simulate


__all__ = ["Config", "ConfigError", "load_config", "parse_config", "RunResult", "simulate"]
