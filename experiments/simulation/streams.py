"""The random streams of a run, numbered once: every source draws from its own generator, spawned from
the run's seed by (stream, aircraft id) or (stream, link), so that adding an aircraft, a fault or a
sensor leaves everybody else's draws alone.

The numbers are part of the results: changing one changes every run that uses the stream.
"""

from __future__ import annotations

from enum import IntEnum

import numpy as np


class Stream(IntEnum):
    RADIO = 1  # per directed link (formation.radio): loss, jitter, bursts
    GPS = 2  # per aircraft: position and velocity noise of each fix
    WING = 3  # per aircraft (or one for all with identical JSBSim turbulence): JSBSim's own seed
    SENSORS = 4  # per aircraft: the 6-DOF autopilot's attitude, rate, baro, pitot noise and rate biases
    CLOCK = 5  # per aircraft: the formation task's phase offset and the oscillator drift
    AIRSPEED = 6  # per aircraft: the pitot reading the formation node uses
    AIR = 11  # one for the run: the shared turbulence field


def seed_sequence(seed: int, stream: Stream, *key: int) -> np.random.SeedSequence:
    return np.random.SeedSequence(seed, spawn_key=(int(stream), *key))


def rng_for(seed: int, stream: Stream, *key: int) -> np.random.Generator:
    """The generator of one source: a stream, and an aircraft id (or a link) where it is per aircraft."""
    return np.random.default_rng(seed_sequence(seed, stream, *key))
