"""The applications: the ``dcfsim`` command line and the studies it runs (run, compare, sweep, plot,
export, aircraft report, turbulence study), built on ``experiments.simulation`` and ``experiments.analysis``.
"""
