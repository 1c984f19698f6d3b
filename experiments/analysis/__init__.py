"""What is read from a saved run: metrics (summary.json), the study yardstick, plots and exports.

Everything here takes an ``xarray.Dataset`` as ``experiments.runfile`` describes it (a timeseries.nc,
or ``simulate(cfg).dataset``), never the live loop, and never imports ``experiments.simulation``.
"""
