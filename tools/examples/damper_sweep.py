#!/usr/bin/python3
"""Linear critical speed of the POLY552 vehicle against its lateral damper value (vdsim module).

    PYTHONPATH=build/release/python /usr/bin/python3 tools/examples/damper_sweep.py [-o out.png]

For each lateral damping C2 (per damper) the config is loaded with the value as an override (the
same path as `vdsim critical-speed --set model.parameters.lateral_damping=...`) and the lowest
speed at which the linearised vehicle goes unstable is found (eigenvalues, bisected). The other
two dampers keep the damped reference case's values. Writes a PNG and prints the table.
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import vdsim

ROOT = pathlib.Path(__file__).resolve().parents[2]
FT_S = 0.3048  # m/s per ft/s (exact)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--config", default=ROOT / "configs/weinstock/poly552_damped.yaml")
    ap.add_argument("--dampings", default="0:600:25", help="FROM:TO:STEP in lbf*s/ft")
    ap.add_argument("--speeds", default="5:400", help="FROM:TO in ft/s scanned in 200 steps")
    ap.add_argument("-o", "--output", default="damper_sweep.png")
    a = ap.parse_args()
    lo, hi, step = (float(x) for x in a.dampings.split(":"))
    dampings = np.arange(lo, hi + step / 2, step)
    v0, v1 = (float(x) * FT_S for x in a.speeds.split(":"))
    speeds = np.linspace(v0, v1, 201)
    critical = []
    print(f"{'C2 [lbf*s/ft]':>14} {'V_crit [ft/s]':>14}")
    for c in dampings:
        cfg = vdsim.load(a.config, set={"model.parameters.lateral_damping": f"{c} lbf*s/ft"})
        v = cfg.critical_speed(speeds).speed  # NaN when stable over the whole range
        critical.append(v / FT_S)
        print(f"{c:14.6g} {v / FT_S:14.6g}")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(dampings, critical, "o-")
    ax.set_xlabel("lateral damping C2 per damper [lbf·s/ft]")
    ax.set_ylabel("linear critical speed [ft/s]")
    ax.set_title("POLY552 two-axle vehicle: hunting onset vs lateral damping")
    ax.grid(True, alpha=0.4)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)
    print(f"wrote {a.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
