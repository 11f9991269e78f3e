#!/usr/bin/python3
"""tumbledock from Python, end to end (docs/python.md):

1. a sweep study built as a dict and run (the same run as `tumbledock run`), its cases plotted
   with matplotlib: the peak wheel momentum a capture demands against the debris' spin;
2. a user-defined objective — wheel momentum plus a price on capture time — minimised over the
   controller weights R_wheel and R_thrust with scipy's differential evolution, each generation
   one `tumbledock.evaluate` batch on all cores.

From a clean clone (Debian 12, as root):
    scripts/install-deps.sh && cmake -S . -B build && cmake --build build -j2 --target _tumbledock
    PYTHONPATH=build/python /usr/bin/python3 examples/python/sweep_and_optimise.py [OUT_DIR]
≈ 10 s on 2 cores; writes OUT_DIR/spin_sweep.png (default: examples/python/out/).
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import differential_evolution

import tumbledock

OUT = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent / "out"

# The base case: the paper's spherical debris, 2 mm misalignment, wheels not limited (so the
# peak is the momentum the capture demands), a short horizon to keep the example quick.
BASE = {
    "schema_version": 1, "kind": "sweep", "name": "python-spin-sweep", "seed": 1,
    "debris": {"inertia_kg_m2": [1.1, 1.1, 1.1], "spin_deg_s": [10, -10, 20]},
    "chaser": {"misalignment": {"magnitude_mm": 2, "direction_C": [1, 1, 1]}},
    "actuators": {"wheel_momentum_max_Nms": None},
    "control": {"mode": "sdre", "rate_hz": 10},
    "simulation": {"duration_s": 300, "output_step_s": 5},
    "campaign": {"grid": {"debris_spin_deg_s": {"min": 2, "max": 24, "points": 8}}},
}


def sweep():
    result = tumbledock.run(BASE, out=OUT / "sweep", force=True)
    cases = result.cases
    spin = cases["parameters.debris_spin_deg_s"]
    peak = cases["metrics.peak_wheel_momentum"]
    captured = cases["metrics.captured"] == 1
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(spin, peak, "o-", label="all cases")
    ax.plot(spin[~captured], peak[~captured], "rx", label="not captured in 300 s")
    ax.set_xlabel(f"debris spin [{cases.units['parameters.debris_spin_deg_s']}]")
    ax.set_ylabel(f"peak wheel momentum [{cases.units['metrics.peak_wheel_momentum']}]")
    ax.set_title("Demanded wheel momentum against debris spin")
    ax.grid(True)
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "spin_sweep.png", dpi=120)
    print(f"sweep: {cases.rows} cases, peak {peak.min():.3f}..{peak.max():.3f} N·m·s; "
          f"wrote {OUT / 'spin_sweep.png'}")


# The user's own objective: N·m·s of wheel plus 0.002 N·m·s per second of capture time, and a
# large price for a case that does not capture (a finite penalty, never NaN: LIBRARIES.md).
SECONDS_PRICE = 0.002
NOT_CAPTURED_PRICE = 10.0
STUDY = tumbledock.Study.from_dict(
    {key: value for key, value in BASE.items() if key != "campaign"}
    | {"kind": "simulation", "name": "python-weights",
       "debris": dict(BASE["debris"], spin_deg_s=[0, 0, 15])})


SIMULATIONS = [0]


def objective(x):
    """x: (2, S) weights [R_wheel, R_thrust] of S candidates (scipy's vectorized form)."""
    table = tumbledock.evaluate(STUDY, {"R_wheel": x[0], "R_thrust": x[1]})
    SIMULATIONS[0] += table.rows
    captured = table["metrics.captured"] == 1
    cost = table["metrics.peak_wheel_momentum"] + SECONDS_PRICE * np.nan_to_num(
        table["metrics.capture_time_s"], nan=0.0)
    return np.where(captured, cost, NOT_CAPTURED_PRICE)


def optimise():
    best = differential_evolution(objective, bounds=[(60, 300), (20, 300)], vectorized=True,
                                  updating="deferred", popsize=6, maxiter=10, seed=1, polish=False)
    print(f"optimised weights: R_wheel {best.x[0]:.1f}, R_thrust {best.x[1]:.1f}, "
          f"objective {best.fun:.4f} after {SIMULATIONS[0]} simulations in "
          f"{best.nit} generations ({best.message})")


if __name__ == "__main__":
    OUT.mkdir(parents=True, exist_ok=True)
    sweep()
    optimise()
