#!/usr/bin/python3
"""Fit a suspension parameter to a run's time history with scipy.optimize (vdsim module).

    PYTHONPATH=build/release/python /usr/bin/python3 tools/examples/fit_damping.py [-o out.png]

A "measured" body lateral displacement is made by running the demo config (POLY552 over a 39 ft
alignment sinusoid, disturbed start) with a known lateral damping C2 and adding Gaussian noise
(seeded). The fit then looks for the C2 whose simulated body.y best matches it in the least-
squares sense: scipy.optimize.minimize_scalar (bounded Brent) on the residual sum of squares,
one vdsim run per evaluation. It prints the true, starting and fitted values and writes a PNG
of the measured signal with the fitted run.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy import optimize

import vdsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
LBF_S_FT = 4.4482216152605 / 0.3048  # N*s/m per lbf*s/ft


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--config", default=ROOT / "configs/weinstock/poly552_damped.yaml")
    ap.add_argument("--true-damping", type=float, default=141.4, help="lbf*s/ft")
    ap.add_argument("--bounds", default="20:600", help="search interval, lbf*s/ft")
    ap.add_argument("--noise", type=float, default=2e-5, help="measurement noise RMS, m")
    ap.add_argument("--duration", default="8 s")
    ap.add_argument("--tolerance", type=float, default=None,
                    help="exit 1 unless the fit is within this of the true value (tests)")
    ap.add_argument("-o", "--output", default="fit_damping.png")
    a = ap.parse_args()
    channel = "body.y"

    def simulate(c2):
        return vdsim.run(a.config, set={"model.parameters.lateral_damping": f"{c2} lbf*s/ft",
                                        "simulation.duration": a.duration})

    truth = simulate(a.true_damping)
    rng = np.random.default_rng(1)
    measured = truth.states[channel] + rng.normal(0.0, a.noise, truth.samples)

    runs = []

    def cost(c2):
        r = simulate(c2)
        if not r.completed:
            return np.inf
        runs.append(c2)
        return float(np.sum((r.states[channel] - measured) ** 2))

    lo, hi = (float(x) for x in a.bounds.split(":"))
    fit = optimize.minimize_scalar(cost, bounds=(lo, hi), method="bounded",
                                   options={"xatol": 0.01})
    best = simulate(fit.x)
    rms = np.sqrt(np.mean((best.states[channel] - measured) ** 2))
    print(f"true C2 {a.true_damping:g} lbf*s/ft; fitted {fit.x:.4f} lbf*s/ft "
          f"({fit.x * LBF_S_FT:.2f} N*s/m) after {len(runs)} runs; residual RMS {rms:.3g} m "
          f"(noise {a.noise:g} m)")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(truth.time, measured * 1e3, ".", ms=2, color="0.6", label="measured (run + noise)")
    ax.plot(best.time, best.states[channel] * 1e3, "C3",
            label=f"fitted: C2 = {fit.x:.2f} lbf·s/ft")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"{channel} [mm]")
    ax.set_title(f"least-squares fit of the lateral damping (true {a.true_damping:g} lbf·s/ft)")
    ax.legend()
    ax.grid(True, alpha=0.4)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print(f"wrote {a.output}")
    if a.tolerance is not None and not abs(fit.x - a.true_damping) <= a.tolerance:
        print(f"fit off by {fit.x - a.true_damping:g} lbf*s/ft > {a.tolerance:g}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
