"""Draw docs/gain_design.png: the rule of ``guidance.kd: auto`` against the 6-DOF wing's measured onsets.

Per airframe, the damping zeta_cl of the closed course loop's dutch roll over kd, as the rule follows it
(experiments.apps.gain_design.dutch_roll_branch, imav2017's scenario; the Zagi-based set on its own config),
the onset damping ZETA_ONSET, each curve's kd auto, and the gains at which the 6-DOF wing was measured to fly
or to break on jsbsim (docs/gain_design.md's bracket table; the sweeps that measured them are named there).
The brackets are measurements, written here as the table gives them; the curves are computed.

    .venv/bin/python docs/gain_design_figure.py      # writes docs/gain_design.png (about 10 s)
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from experiments.analysis.outputs import save_figure  # noqa: E402
from experiments.apps import gain_design as gd  # noqa: E402
from experiments.simulation.config import load_config  # noqa: E402

HERE = Path(__file__).resolve().parent
CONFIGS = HERE.parent / "experiments" / "configs"

# (label, config, overrides, flies at, breaks at (None: not reached)), from docs/gain_design.md's table
CASES = (
    ("wing15 (the calibration)", "imav2017.yaml", ("jsbsim.aircraft=wing15",), 0.8, 0.9),
    ("wing15_light", "imav2017.yaml", ("jsbsim.aircraft=wing15_light",), 1.0, 1.2),
    ("wing15_wl20", "imav2017.yaml", ("jsbsim.aircraft=wing15_wl20",), 1.5, 1.8),
    ("wing15_zagi (its config)", "imav2017_zagi.yaml", (), 1.2, 1.6),
    ("wing15_wl08", "imav2017.yaml", ("jsbsim.aircraft=wing15_wl08", "autopilot.yaw_damper_fraction=0.0"), 0.4, 0.5),
    ("wing15_heavy", "imav2017.yaml", ("jsbsim.aircraft=wing15_heavy", "autopilot.yaw_damper_fraction=0.0"), 0.3, 0.4),
    ("wing15_wl08 + damper", "imav2017.yaml", ("jsbsim.aircraft=wing15_wl08", "autopilot.yaw_damper_fraction=0.5"),
     0.7, 0.8),
    ("wing15_heavy + damper", "imav2017.yaml", ("jsbsim.aircraft=wing15_heavy", "autopilot.yaw_damper_fraction=0.5"),
     0.6, 0.7),
)
KD_TO = 2.0


def main() -> Path:
    fig, ax = plt.subplots(figsize=(9.0, 5.2), constrained_layout=True)
    colors = plt.get_cmap("tab10").colors
    for (label, config, sets, flies, breaks), color in zip(CASES, colors):
        cfg = load_config(CONFIGS / config, list(sets))
        c = gd.course_loop(cfg)
        d = gd.auto_kd(cfg)
        kds, poles = gd.dutch_roll_branch(c, min(KD_TO, d.kd_max), steps=400)
        z = -poles.real / np.abs(poles)
        dashed = "damper" in label
        ax.plot(kds, z, color=color, ls="--" if dashed else "-", lw=1.4,
                label=f"{label}: kd auto {d.kd:.2f}" + ("" if d.feasible else " (no onset: the damper)"))
        for kd, marker in ((flies, "o"), (breaks, "x")):
            if kd is not None:
                i = int(np.argmin(np.abs(kds - kd)))
                ax.plot(kds[i], z[i], marker=marker, color=color, ms=7, mew=2, ls="none")
        if d.feasible:
            ax.axvline(d.kd, ymin=0.0, ymax=0.04, color=color, lw=2)
    ax.axhline(gd.ZETA_ONSET, color="black", lw=0.8, ls=":")
    ax.text(KD_TO, gd.ZETA_ONSET + 0.004, f"ZETA_ONSET {gd.ZETA_ONSET}", ha="right", va="bottom", fontsize=8)
    ax.plot([], [], "ko", label="6-DOF wing flies (jsbsim)")
    ax.plot([], [], "kx", mew=2, label="6-DOF wing breaks (limit cycle)")
    ax.set_xlim(0.0, KD_TO)
    ax.set_ylim(0.0, 0.45)
    ax.set_xlabel("guidance gain kd (1/s)")
    ax.set_ylabel("closed-loop dutch roll's damping zeta_cl")
    ax.set_title("guidance.kd: auto: kd_onset where zeta_cl falls to the onset, kd auto = kd_onset / "
                 f"{gd.ONSET_MARGIN} (ticks)", fontsize=10)
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    out = HERE / "gain_design.png"
    save_figure(fig, out, dpi=120)
    plt.close(fig)
    return out


if __name__ == "__main__":
    print(main())
