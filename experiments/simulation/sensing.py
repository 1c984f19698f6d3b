"""The run's sensors that the formation and the guidance share: the GPS receivers and the navigation.

Owns building them from the config (one random stream per aircraft id for the GPS noise) and deciding
which run needs a GPS at all (GPS navigation, or on-board formation nodes; the matrix form reads true
phases).
"""

from __future__ import annotations

import numpy as np

from autopilot.navigation import Navigator
from autopilot.sensors import Gps, GpsSettings
from experiments.simulation.config import Config
from experiments.simulation.streams import Stream, rng_for


def build_gps(cfg: Config) -> Gps:
    g = cfg.gps
    return Gps(GpsSettings(g.rate_hz, g.noise_m, g.latency_s, g.velocity_noise_mps), len(cfg.aircraft), cfg.step_s,
               [rng_for(cfg.seed, Stream.GPS, a) for a in cfg.ids])


def needs_gps(cfg: Config) -> bool:
    return cfg.sensors.navigation == "gps" or cfg.formation.mode == "distributed"


def build_navigator(cfg: Config, gps: Gps) -> Navigator:
    speed_sp = np.array([a.airspeed_mps for a in cfg.aircraft])
    return Navigator(gps if cfg.sensors.navigation == "gps" else None, speed_sp)
