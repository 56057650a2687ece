#!/usr/bin/env python3
"""Contact geometry of a wheel/rail profile pair, from `vdsim contact`.

Example:
  vdsim contact configs/contact/manchester_s1002_uic60.yaml --csv c.csv --profiles-csv p.csv \\
        --conicity-csv k.csv
  plot_contact.py c.csv p.csv k.csv -o contact.png [--every 0.5]

Four panels: the profile pair (left wheel in its wheelset frame over the left rail in the
track frame, centred) with the contact-point map — for every `--every` mm of shift a line
from the contact point on the wheel to the one on the rail, coloured by the shift, two-point
contacts drawn for both points; Δr(y); the contact angles of both wheels; tan γe against the
amplitude by both methods (EN 15302 harmonic linearisation, kinematic wheelset). Needs only
numpy and matplotlib.
"""

import argparse
import csv
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only: works without a display (CI, ssh)
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.exit(f"plot_contact.py: {e}. It needs numpy and matplotlib (Debian: apt install "
             f"python3-numpy python3-matplotlib)")


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.reader(f))
    except OSError as e:
        sys.exit(f"plot_contact.py: {path}: {e.strerror}")
    if not rows:
        sys.exit(f"plot_contact.py: {path}: empty file")
    header = [h.split(" [")[0].strip() for h in rows[0]]
    return header, rows[1:]


def column(header, rows, name, path):
    if name not in header:
        sys.exit(f"plot_contact.py: {path}: no column '{name}' (columns: {', '.join(header)})")
    j = header.index(name)
    return np.array([float(r[j]) if j < len(r) and r[j] != "" else np.nan for r in rows])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("table", help="per-shift CSV (vdsim contact --csv)")
    ap.add_argument("profiles", help="profile curves CSV (vdsim contact --profiles-csv)")
    ap.add_argument("conicity", nargs="?", help="conicity CSV (vdsim contact --conicity-csv)")
    ap.add_argument("-o", "--output", default="contact.png", help="image file (default contact.png)")
    ap.add_argument("--every", type=float, default=0.5, help="contact-map spacing in mm (default 0.5)")
    a = ap.parse_args()

    h, rows = read_csv(a.table)
    y = column(h, rows, "y", a.table) * 1e3
    dr = column(h, rows, "delta_r", a.table) * 1e3
    gl = column(h, rows, "gamma_left", a.table)
    gr = column(h, rows, "gamma_right", a.table)
    hp, prow = read_csv(a.profiles)
    if hp[:3] != ["curve", "lateral", "vertical"]:
        sys.exit(f"plot_contact.py: {a.profiles}: expected columns curve, lateral, vertical")
    curve = np.array([r[0] for r in prow])
    lat = np.array([float(r[1]) for r in prow]) * 1e3
    ver = np.array([float(r[2]) for r in prow]) * 1e3

    fig, ax = plt.subplots(2, 2, figsize=(13, 9))
    m = ax[0, 0]
    w, r = curve == "wheel", curve == "rail"
    # The wheel in its wheelset frame (lateral from the centre b, height above the axle), drawn
    # with its centred contact on the rail's: shifted down by the centred rolling radius and
    # lifted by `lift` mm for clarity. Each line joins a contact point on the wheel (at its b)
    # to the same contact on the rail (at its track lateral).
    lift = 3.0
    i0 = int(np.nanargmin(np.abs(y)))
    r0 = column(h, rows[i0:i0 + 1], "left1_radius", a.table)[0] * 1e3
    wy, wz = lat[w], ver[w] + r0 + lift
    m.plot(lat[r], ver[r], "k-", lw=1.5, label="rail (track frame)")
    m.plot(wy, wz, "b-", lw=1.5, label=f"wheel (wheelset frame, lifted {lift:g} mm)")
    cmap = plt.get_cmap("viridis")
    step = max(1, int(round(a.every / max(np.median(np.diff(y)), 1e-9))))
    lo, hi = np.nanmin(y), np.nanmax(y)
    for p in ("left1", "left2"):
        bw = column(h, rows, p + "_position", a.table) * 1e3
        yr = column(h, rows, p + "_lateral", a.table) * 1e3
        for k in range(0, len(y), step):
            if not (np.isfinite(bw[k]) and np.isfinite(yr[k])):
                continue
            c = cmap((y[k] - lo) / (hi - lo + 1e-12))
            zw = np.interp(bw[k], wy, wz)
            zr = np.interp(yr[k], lat[r], ver[r])
            m.plot([bw[k], yr[k]], [zw, zr], "-", color=c, lw=0.7)
            m.plot(yr[k], zr, "o", color=c, ms=2.5)
            m.plot(bw[k], zw, "s", color=c, ms=2.5)
    m.set_xlabel("lateral from the track centre [mm]")
    m.set_ylabel("height [mm]")
    m.set_title("profiles and contact-point map (colour: shift y)")
    sm = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(lo, hi))
    fig.colorbar(sm, ax=m, label="y [mm]")
    m.legend(loc="lower left", fontsize=8)
    m.set_aspect("equal", adjustable="datalim")

    ax[0, 1].plot(y, dr, "b-")
    ax[0, 1].set_xlabel("lateral shift y [mm]")
    ax[0, 1].set_ylabel("Δr = r_L − r_R [mm]")
    ax[0, 1].set_title("rolling-radius difference")
    ax[0, 1].grid(alpha=0.3)
    ax[1, 0].plot(y, gl, "b-", label="left")
    ax[1, 0].plot(y, gr, "r--", label="right")
    ax[1, 0].set_xlabel("lateral shift y [mm]")
    ax[1, 0].set_ylabel("contact angle [rad] (wheelset frame)")
    ax[1, 0].set_title("contact angles")
    ax[1, 0].legend()
    ax[1, 0].grid(alpha=0.3)
    if a.conicity:
        hc, crow = read_csv(a.conicity)
        amp = column(hc, crow, "amplitude", a.conicity) * 1e3
        ax[1, 1].plot(amp, column(hc, crow, "harmonic", a.conicity), "b-",
                      label="harmonic linearisation (EN 15302)")
        ax[1, 1].plot(amp, column(hc, crow, "kinematic", a.conicity), "g--",
                      label="kinematic wheelset (Klingel)")
        ax[1, 1].legend()
    ax[1, 1].set_xlabel("amplitude ŷ [mm]")
    ax[1, 1].set_ylabel("tan γe")
    ax[1, 1].set_title("equivalent conicity")
    ax[1, 1].grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(a.output, dpi=110)
    print(f"wrote {a.output}")


if __name__ == "__main__":
    main()
