"""The fleet's attitude sensors (autopilot/sensors.py AttitudeSensors) against the per-aircraft noise the
6-DOF vehicles drew before them (restated here: one generator per aircraft id, its three rate biases, then
blocks of 4096 rows of 8 normals, and the sensed values as SixDofVehicles.step formed them)."""

import math

import numpy as np

from autopilot.sensors import AttitudeSensors
from experiments.simulation.streams import Stream

STREAM_SENSORS = int(Stream.SENSORS)


class _Noise:
    """Pre-drawn standard normals in blocks of 4096 rows: one generator per aircraft."""

    def __init__(self, rng, width, block=4096):
        self.rng, self.width, self.block = rng, width, block
        self._buf = rng.standard_normal((block, width)).tolist()
        self._i = 0

    def next(self):
        if self._i == self.block:
            self._buf = self.rng.standard_normal((self.block, self.width)).tolist()
            self._i = 0
        row = self._buf[self._i]
        self._i += 1
        return row


def per_aircraft(seed: int, ids, sd_deg, n_ticks, truth):
    """Today's code: one generator per aircraft id, its bias, then blocks of 8 normals a tick."""
    att, rate, bias_dps, alt, spd, climb = sd_deg
    sd = (math.radians(att), math.radians(att), math.radians(rate), math.radians(rate), math.radians(rate),
          alt, spd, climb)
    noise, bias = [], []
    for i in ids:
        rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(STREAM_SENSORS, i)))
        bias.append(tuple(math.radians(bias_dps) * b for b in rng.standard_normal(3)))
        noise.append(_Noise(rng, 8))
    out = []
    for t in range(n_ticks):
        rows = []
        for k in range(len(ids)):
            e = noise[k].next()
            s = truth[t][k].tolist()
            bp, bq, br = bias[k]
            rows.append((s[6] + sd[0] * e[0], s[7] + sd[1] * e[1], s[9] + bp + sd[2] * e[2], s[10] + bq + sd[3] * e[3],
                         s[11] + br + sd[4] * e[4], s[2] + sd[5] * e[5], s[5] + sd[6] * e[6], s[12] + sd[7] * e[7]))
        out.append(np.array(rows))
    return out


def test_attitude_sensors_draw_and_add_as_the_per_aircraft_code():
    seed, ids = 2017, (1, 2, 5)
    sd_deg = (0.3, 0.5, 0.2, 0.3, 0.2, 0.15)
    n_ticks = 4100 + 1030  # past the first 4096-row block of _Noise and several 1024-row fleet blocks
    rng = np.random.default_rng(0)
    truth = rng.normal(size=(n_ticks, len(ids), 13)) * 30.0
    truth[5, 1, :] = -0.0  # signed zeros pass as the scalar code passes them
    ref = per_aircraft(seed, ids, sd_deg, n_ticks, truth)
    att, rate, bias_dps, alt, spd, climb = sd_deg
    sensors = AttitudeSensors(
        [np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(STREAM_SENSORS, i))) for i in ids],
        math.radians(att), math.radians(rate), math.radians(bias_dps), alt, spd, climb)
    for t in range(n_ticks):
        if t % 2:  # the plain-float rows, on the wings' tuples
            got = np.array(sensors.sense_rows([tuple(r) for r in truth[t].tolist()]))
        else:
            s = sensors.sense(truth[t])
            got = np.stack([s.phi_rad, s.theta_rad, s.p_radps, s.q_radps, s.r_radps, s.alt_m, s.airspeed_mps,
                            s.climb_rate_mps], axis=1)
        assert got.tobytes() == ref[t].tobytes(), t
    # and the noise is there: the sensed values are not the truth
    assert not np.array_equal(got[:, 0], truth[-1][:, 6])
