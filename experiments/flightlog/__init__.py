"""Real flights against the models: Paparazzi telemetry of GVF flights (docs/flight-logs.md).

reader (the export -> an xarray Dataset in SI and local ENU, split by flight-plan block), identify (law,
path, gains, wind and airspeed with bootstrap uncertainties), replay (the law on the logged states against
the logged commands), compare (each block re-flown on the kinematic and 6-DOF models; report.json,
report.md, figures), cli (``dcfsim flightlog import|compare``).
"""
