"""Experiments: the floor above the domain packages (fdm, autopilot, formation), in three rooms.

- ``experiments.simulation``: the composition of a run (config -> vehicles, sensors, formation,
  guidance, recorder -> the tick schedule -> one labelled dataset);
- ``experiments.analysis``: what is read from a saved run (metrics, the study yardstick, plots,
  exports); it never imports the simulation;
- ``experiments.apps``: the ``dcfsim`` command line and the studies built on the two (run, compare,
  sweep, aircraft report, turbulence study).

``experiments.runfile`` is the saved run's format, the one thing the simulation and the analysis
share. Arrows run down: apps -> simulation, analysis -> runfile -> the domain packages.
"""
