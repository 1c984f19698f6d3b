"""The formation as the runner sees it: matrix form, or on-board nodes behind a GPS and a radio.

Owns the wiring only: when each task fires (integer ticks), which sensed values reach which node,
what goes on the air, and the fault schedule. The law is in ``formation.consensus`` (matrix) and
``formation.node`` (on board); the radio in ``formation.radio``; the GPS in ``autopilot.sensors``.
Both backends expose per-aircraft arrays: ``u_r`` (m), the guidance centre ``target_e``/``target_n``
and radius ``target_r`` (the formation circle grown by u_r, or a holding circle while away), and
``gps_ok`` (False during a GPS outage). Per tick the runner calls ``apply_events`` (faults), updates
the GPS it owns, then ``update``.
"""

from __future__ import annotations

import json
import math

import numpy as np

from autopilot.sensors import Gps, GpsSettings
from experiments.config import Config
from formation.consensus import RadiusConsensus
from formation.node import FormationNode, NodeSettings, OwnSense
from formation.radio import BurstSettings, Radio, RadioSettings

# named random streams, spawned from the run's seed
STREAM_RADIO, STREAM_GPS = 1, 2


def rng_for(seed: int, stream: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(stream,)))


def _engage_tick(cfg: Config) -> int:
    return int(math.ceil(cfg.formation.engage_s / cfg.step_s - 1e-9))


class MatrixFormation:
    """u_r = -s k B wrap(B^T theta - z*) from the true phases, every period after engage."""

    def __init__(self, cfg: Config, consensus: RadiusConsensus) -> None:
        n = len(cfg.aircraft)
        self.cfg = cfg
        self.consensus = consensus
        self.engage_tick = _engage_tick(cfg)
        self.every = cfg.ticks(cfg.formation.period_s)
        self.center = cfg.trajectory.center_en_m
        self.curve = cfg.trajectory.curve()
        self.r_ref = cfg.trajectory.reference_radius_m
        self.u_r = np.zeros(n)
        self.target_e = np.full(n, float(self.center[0]))
        self.target_n = np.full(n, float(self.center[1]))
        self.target_r = np.full(n, self.r_ref)
        self.away = np.zeros(n, dtype=bool)
        self.gps_ok = np.ones(n, dtype=bool)

    def apply_events(self, tick: int, st) -> None:
        pass

    def update(self, tick: int, st) -> None:
        if not self.cfg.formation.enabled or tick < self.engage_tick or (tick - self.engage_tick) % self.every:
            return
        theta = self.curve.phase_rad(st.east_m, st.north_m)
        self.u_r = self.consensus.radius_correction(theta)
        np.add(self.r_ref, self.u_r, out=self.target_r)

    def table_sizes(self, tick: int) -> np.ndarray:
        deg = np.bincount(self.consensus.tail, minlength=self.u_r.size) + np.bincount(
            self.consensus.head, minlength=self.u_r.size
        )
        return deg if tick >= self.engage_tick else np.zeros_like(deg)

    def message_summary(self) -> dict:
        return {}


class DistributedFormation:
    """One FormationNode per aircraft; the radio is their only link; faults from the config."""

    def __init__(self, cfg: Config, gps: Gps) -> None:
        f = cfg.formation
        n = len(cfg.aircraft)
        self.cfg = cfg
        self.ids = cfg.ids
        self.index = {a: k for k, a in enumerate(self.ids)}
        self.engage_tick = _engage_tick(cfg)
        self.every = cfg.ticks(f.period_s)
        self.center = cfg.trajectory.center_en_m
        R = cfg.trajectory.reference_radius_m
        curve = cfg.trajectory.curve()
        settings = NodeSettings(
            center_en_m=tuple(self.center),
            radius_m=R,
            direction=cfg.trajectory.direction_sign,
            gain_m_per_rad=f.gain_m_per_rad * curve.gain_scale(),
            max_radius_change_m=f.max_radius_change_m,
            timeout_s=f.timeout_s,
            send_requires_fix=f.send_requires_fix,
            predict_phase=f.predict_phase,
            curve=None if cfg.trajectory.type == "circle" else curve,
        )
        neighbours: dict[int, dict[int, float]] = {a: {} for a in self.ids}
        for (i, j), z in zip(f.graph.edges, cfg.desired_phase_rad()):
            neighbours[i][j] = z  # tail: desired theta_i - theta_j = z*
            neighbours[j][i] = -z
        self.nodes = [FormationNode(a, settings, neighbours[a]) for a in self.ids]
        net = cfg.network
        self.radio = Radio(
            RadioSettings(
                latency_s=net.latency_s,
                jitter_s=net.jitter_s,
                loss=net.loss,
                burst=None if net.burst is None else BurstSettings(**net.burst.model_dump()),
                range_m=net.range_m,
                max_rate_hz=net.max_rate_hz,
            ),
            cfg.step_s,
            rng_for(cfg.seed, STREAM_RADIO),
        )
        self.gps = gps
        self.u_r = np.zeros(n)
        self.target_e = np.full(n, float(self.center[0]))
        self.target_n = np.full(n, float(self.center[1]))
        self.target_r = np.full(n, R)
        self.away = np.zeros(n, dtype=bool)
        self.gps_ok = np.ones(n, dtype=bool)
        self.used = np.zeros(n, dtype=np.int32)
        self._holds: dict[int, tuple[float, float, float]] = {}
        self._events = self._schedule(cfg)

    def _schedule(self, cfg: Config) -> dict[int, list]:
        """Fault start/end events by tick."""
        events: dict[int, list] = {}
        R = cfg.trajectory.radius_m
        for i, fault in enumerate(cfg.faults):
            events.setdefault(cfg.ticks(fault.start_s), []).append(("start", i))
            if fault.end_s is not None and fault.end_s <= cfg.duration_s:
                events.setdefault(cfg.ticks(fault.end_s), []).append(("end", i))
            if fault.kind == "leave":
                # default hold: a circle of radius R beside the formation's, 2.2 R east of its centre
                hc = fault.hold_center_en_m or (self.center[0] + 2.2 * R, self.center[1])
                self._holds[i] = (float(hc[0]), float(hc[1]), float(fault.hold_radius_m or R))
        return events

    def _apply(self, what: str, i: int, tick: int) -> None:
        fault = self.cfg.faults[i]
        t = tick * self.cfg.step_s
        if fault.kind == "link_down":
            self.radio.set_link_down(*fault.ids, down=(what == "start"))
            return
        k = self.index[fault.ids[0]]
        if fault.kind == "gps_outage":
            self.gps_ok[k] = what == "end"
            return
        node = self.nodes[k]
        if what == "start":  # leave: stop the node, fly to the holding circle
            self.away[k] = True
            if fault.announce:
                self._send(node.leave_messages(t), tick)
            self.u_r[k] = 0.0
            self.target_e[k], self.target_n[k], self.target_r[k] = self._holds[i]
        else:  # come back: ask the neighbours to register us again, resume the task
            self.away[k] = False
            self.target_e[k], self.target_n[k] = self.center
            self.target_r[k] = self.cfg.trajectory.radius_m
            if tick >= self.engage_tick:
                self._send(node.join_messages(t), tick)

    def _send(self, messages, tick: int) -> None:
        st = self._state
        for m in messages:
            a, b = self.index[m.src], self.index[m.dst]
            d = math.dist((st.east_m[a], st.north_m[a], st.up_m[a]), (st.east_m[b], st.north_m[b], st.up_m[b]))
            self.radio.send(m, tick, d)

    def apply_events(self, tick: int, st) -> None:
        self._state = st
        for what, i in self._events.get(tick, ()):
            self._apply(what, i, tick)

    def update(self, tick: int, st) -> None:
        self._state = st
        t = tick * self.cfg.step_s
        for msg in self.radio.deliver(tick):
            self.nodes[self.index[msg.dst]].receive(msg, t)
        if not self.cfg.formation.enabled or tick < self.engage_tick or (tick - self.engage_tick) % self.every:
            return
        gps, R = self.gps, self.cfg.trajectory.reference_radius_m
        for k, node in enumerate(self.nodes):
            if self.away[k]:
                self.used[k] = 0
                continue
            if not math.isfinite(gps.east_m[k]):
                continue  # no fix yet since power-up
            out = node.periodic(
                t, OwnSense(float(gps.east_m[k]), float(gps.north_m[k]), float(gps.fix_time_s[k]), bool(gps.fix[k]),
                            float(st.airspeed_mps[k]))
            )
            self.u_r[k] = out.u_r_m
            self.target_r[k] = R + out.u_r_m
            self.used[k] = out.used
            if out.outbox:
                self._send(out.outbox, tick)

    def table_sizes(self, tick: int) -> np.ndarray:
        """Rows each node used at its last task (neighbours heard within the timeout)."""
        return np.where(self.away, 0, self.used)

    def message_summary(self) -> dict:
        totals = self.radio.totals()
        dropped = sum(v for k, v in totals.items() if k.startswith("dropped"))
        return {
            "messages": {"sent": totals["sent"], "delivered": totals["delivered"], "dropped": dropped,
                         "in_flight": self.radio.in_flight(), **{k: v for k, v in totals.items() if k.startswith("dropped_")}},
            "links": [
                {"src": s, "dst": d, "sent": v.sent, "delivered": v.delivered, "dropped": v.dropped,
                 "dropped_range": v.dropped_range, "dropped_rate": v.dropped_rate, "dropped_down": v.dropped_down}
                for (s, d), v in sorted(self.radio.links.items())
            ],
        }


def build_gps(cfg: Config) -> Gps:
    g = cfg.gps
    return Gps(GpsSettings(g.rate_hz, g.noise_m, g.latency_s, g.velocity_noise_mps), len(cfg.aircraft), cfg.step_s,
               rng_for(cfg.seed, STREAM_GPS))


def faults_json(cfg: Config) -> str:
    return json.dumps([{"kind": f.kind, "aircraft": list(f.ids), "start_s": f.start_s,
                        "end_s": cfg.duration_s if f.end_s is None else f.end_s} for f in cfg.faults])
