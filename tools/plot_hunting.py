#!/usr/bin/env python3
"""Bifurcation diagrams from vdsim hunting tables (CSV or HDF5, written by `vdsim hunting`).

Examples:
  plot_hunting.py hunt.csv --list
  plot_hunting.py hunt.csv --speed-unit ft/s -o hunt.png           # every amplitude channel
  plot_hunting.py hunt.h5 -c ws1.y --log-y
  plot_hunting.py hunt.csv hunt_noflange.csv bisect.csv --label flanges --label "no flanges" \\
                  --label bisection --speed-unit ft/s -o overlay.png

Limit-cycle amplitude (max |channel| over the measuring window) against speed, one curve per
channel and file: filled markers where the limit cycle is sustained, open where it decays. The
linear critical speed is a dashed vertical line, the lowest sustained speed a dotted one, and the
onset classification (supercritical/soft or subcritical/hard) goes into the title. A bisection
file (`vdsim hunting --mode bisection`) adds its nonlinear critical speed and bracket. A
continuation file (`vdsim hunting --mode continuation`: the periodic-orbit branch) is drawn as
lines, stable solid and unstable dashed, from its Hopf point, with its folds (stars, speed
labelled) and other bifurcations marked; time-domain files given beside it appear as markers.
Needs only numpy, matplotlib (and h5py for .h5 files).

  plot_hunting.py cont.csv bif.csv --label continuation --label "time runs" -o branch.png
"""

import argparse
import difflib
import math
import os
import re
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only: works without a display (CI, ssh)
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from vdsim_tables import read_tables, TableError
except ImportError as e:  # reported as it is: usually a second python3 first on PATH
    sys.exit(f"plot_hunting.py: {e}. It needs numpy and matplotlib (and h5py for .h5 files; "
             f"Debian: apt install python3-numpy python3-matplotlib python3-h5py); if they are "
             f"installed, run it as /usr/bin/python3 {sys.argv[0]} (this is {sys.executable})")

# Speed units: value in the unit = value in m/s * factor.
SPEED_UNITS = {"m/s": 1.0, "km/h": 3.6, "ft/s": 1.0 / 0.3048, "mph": 1.0 / 0.44704}
SWEEP_COLUMNS = ("speed", "sustained")
ONSET_COLUMNS = ("linear_critical_speed", "lowest_sustained_speed")
BISECTION_COLUMNS = ("nonlinear_critical_speed", "bracket_low")
CONTINUATION_COLUMNS = ("speed", "period", "max_multiplier", "stable")
SPECIAL_COLUMNS = ("speed", "period", "refined")
PREFIX = "amplitude_"


class UserError(Exception):
    """A problem with the command line or the file, shown without a traceback."""


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="plot_hunting.py",
        description="Plot the bifurcation diagram (limit-cycle amplitude vs speed) of one or "
                    "more vdsim hunting tables (CSV or HDF5) to a PNG/PDF/SVG file.",
        epilog="Exit status: 0 ok, 2 bad arguments, unknown channel or unreadable file.")
    p.add_argument("tables", nargs="+", metavar="TABLE",
                   help="table files written by `vdsim hunting` (.csv or .h5): bifurcation or "
                        "ramp tables, overlaid; bisection tables add their nonlinear critical "
                        "speed")
    p.add_argument("--label", action="append", default=[], metavar="TEXT",
                   help="legend label of each file, in order, one --label per file (default: "
                        "the file names)")
    p.add_argument("-c", "--channels", action="append", default=[], metavar="CH1,CH2",
                   help="comma-separated amplitude channels, e.g. ws1.y (default: every "
                        "amplitude_<channel> column); may be repeated")
    p.add_argument("--speed-unit", choices=tuple(SPEED_UNITS), default="m/s",
                   help="unit of the speed axis (default m/s; the tables hold m/s)")
    p.add_argument("--amplitude-unit", metavar="UNIT",
                   help="unit of amplitude columns the table gives none for (e.g. m); "
                        "amplitudes in m are plotted in mm")
    p.add_argument("--log-y", action="store_true",
                   help="logarithmic amplitude axis (shows the decaying branch too)")
    p.add_argument("-o", "--output", help="image file (default: the first TABLE without "
                   "extension, plus .png); the extension picks the format")
    p.add_argument("--title", help="figure title (default: table title, file names and onset)")
    p.add_argument("--list", action="store_true",
                   help="list what each file holds (speeds, channels, onset) and exit")
    return p.parse_args(argv)


def to_ms(table, column, path):
    """A speed column in m/s, whatever speed unit the table gives it in."""
    unit = table.unit(column) or "m/s"
    if unit not in SPEED_UNITS:
        raise UserError(f"{path}: column '{column}' has unit '{unit}', not a speed unit "
                        f"({', '.join(SPEED_UNITS)})")
    return table.column(column) / SPEED_UNITS[unit]


def finite(x):
    return x is not None and math.isfinite(x)


def vlin_from_notes(notes):
    """The linear critical speed (m/s) from a table note "linear critical speed X m/s"."""
    vlin = None
    for n in notes:
        m = re.search(r"linear critical speed\s+(\S+)\s*m/s", n)
        if m:
            try:
                vlin = float(m.group(1))
            except ValueError:
                pass
    return vlin


class Input:
    """One hunting file: a sweep (bifurcation/ramp + onset tables) or a bisection result."""

    def __init__(self, path, label, amplitude_unit=None):
        self.path, self.label = path, label
        tables = read_tables(path)
        sweep = next((t for t in tables if all(t.has(c) for c in SWEEP_COLUMNS) and
                      any(c.startswith(PREFIX) for c in t.columns)), None)
        bis = next((t for t in tables if all(t.has(c) for c in BISECTION_COLUMNS)), None)
        cont = next((t for t in tables if all(t.has(c) for c in CONTINUATION_COLUMNS) and
                     any(c.startswith(PREFIX) for c in t.columns)), None)
        if cont is not None and sweep is None:
            self.read_continuation(path, cont, tables, amplitude_unit)
            return
        if sweep is None and bis is None:
            have = "; ".join(f"'{t.title or t.name}' ({', '.join(t.columns) or 'no columns'})"
                             for t in tables)
            raise UserError(f"{path}: no hunting table (a bifurcation/ramp table with columns "
                            f"speed, sustained, amplitude_<channel>, a bisection table with "
                            f"nonlinear_critical_speed, bracket_low, or a continuation table "
                            f"with speed, period, max_multiplier, stable); the file has: {have}")
        self.kind = "sweep" if sweep is not None else "bisection"
        self.vlin = None
        if self.kind == "bisection":
            self.table = bis
            if bis.rows < 1:
                raise UserError(f"{path}: the bisection table has no rows")
            self.v_nl = float(to_ms(bis, "nonlinear_critical_speed", path)[0])
            self.bracket_low = float(to_ms(bis, "bracket_low", path)[0])
            if bis.has("linear_critical_speed"):
                self.vlin = float(to_ms(bis, "linear_critical_speed", path)[0])
            self.cycle_amplitude = (float(bis.column("limit_cycle_amplitude")[0])
                                    if bis.has("limit_cycle_amplitude") else None)
            return
        t = self.table = sweep
        if t.rows == 0:
            raise UserError(f"{path}: the table '{t.title or t.name}' has no rows")
        self.mode = re.sub(r"\s*\(.*$", "", t.title).strip() or t.name
        self.speed = to_ms(t, "speed", path)
        self.sustained = t.column("sustained") > 0.5
        self.status = t.text if t.text is not None else ["completed"] * t.rows
        self.channels = [c[len(PREFIX):] for c in t.columns if c.startswith(PREFIX)]
        self.units = {c: t.unit(PREFIX + c) or (amplitude_unit or "") for c in self.channels}
        self.unit_given = {c: bool(t.unit(PREFIX + c)) for c in self.channels}
        onset = next((o for o in tables if o is not t and all(o.has(c) for c in ONSET_COLUMNS)),
                     None)
        if onset is not None and onset.rows > 0:
            self.vlin = float(to_ms(onset, "linear_critical_speed", path)[0])
            self.lowest = float(to_ms(onset, "lowest_sustained_speed", path)[0])
            if onset.notes:
                self.onset = onset.notes[0]
            elif onset.has("subcritical"):
                self.onset = ("subcritical (hard)" if onset.column("subcritical")[0] > 0.5
                              else "supercritical (soft)")
            else:
                self.onset = "not classified in the file"
        else:  # no onset table: the note of the sweep table and vdsim's rule (classify_onset)
            self.vlin = vlin_from_notes(t.notes)
            self.lowest = float(self.speed[self.sustained].min()) if self.sustained.any() \
                else math.inf
            if not math.isfinite(self.lowest):
                self.onset = "none"
            elif finite(self.vlin) and self.lowest < 0.99 * self.vlin:
                self.onset = "subcritical (hard)"
            else:
                self.onset = "supercritical (soft)"
            self.onset += " (classified here: the file has no onset table)"
        if self.vlin is not None and not math.isfinite(self.vlin):
            self.vlin = None  # vdsim writes nan when no linear critical speed is in range

    def read_continuation(self, path, t, tables, amplitude_unit):
        """A periodic-orbit branch (vdsim hunting --mode continuation) and its special points."""
        self.kind, self.table = "continuation", t
        if t.rows == 0:
            raise UserError(f"{path}: the branch table '{t.title or t.name}' has no points")
        self.mode = "continuation"
        self.speed = to_ms(t, "speed", path)  # in branch order: not sorted
        self.stable = t.column("stable") > 0.5
        self.channels = [c[len(PREFIX):] for c in t.columns if c.startswith(PREFIX)]
        self.units = {c: t.unit(PREFIX + c) or (amplitude_unit or "") for c in self.channels}
        self.unit_given = {c: bool(t.unit(PREFIX + c)) for c in self.channels}
        self.vlin, self.lowest = vlin_from_notes(t.notes), math.inf
        if self.vlin is not None and not math.isfinite(self.vlin):
            self.vlin = None
        sp = next((o for o in tables if o is not t and all(o.has(c) for c in SPECIAL_COLUMNS)
                   and o.text is not None), None)
        self.special = []  # (kind, speed m/s, {channel: amplitude}, refined)
        if sp is not None:
            v = to_ms(sp, "speed", path)
            for i in range(sp.rows):
                amps = {c: float(sp.column(PREFIX + c)[i]) for c in self.channels
                        if sp.has(PREFIX + c)}
                self.special.append((sp.text[i].strip(), float(v[i]), amps,
                                     sp.column("refined")[i] > 0.5))
        folds = [v for k, v, _, _ in self.special if k == "fold"]
        self.lowest_fold = min(folds) if folds else math.inf
        self.onset = ("branch with folds: lowest fold " if folds else "branch without folds")
        if self.stable.any():
            self.lowest = float(self.speed[self.stable].min())

    def branch(self, channel):
        """(speed m/s, amplitude in display units, stable, display unit), in branch order, with
        the Hopf point (amplitude 0) first when the branch starts there."""
        a = self.table.column(PREFIX + channel)
        v, st = self.speed, self.stable
        hopf = [x for x in self.special if x[0] == "hopf"]
        if hopf:
            v = np.concatenate([[hopf[0][1]], v])
            a = np.concatenate([[0.0], a])
            st = np.concatenate([[st[0]], st])
        unit = self.units[channel]
        k = 1e3 if unit == "m" else 1.0
        return v, a * k, st, ("mm" if unit == "m" else unit), k

    def amplitude(self, channel):
        """(speed m/s, amplitude in display units, sustained, stopped, display unit), by speed."""
        order = np.argsort(self.speed, kind="stable")
        a = self.table.column(PREFIX + channel)[order]
        unit = self.units[channel]
        if unit == "m":
            a, unit = a * 1e3, "mm"
        self.status_sorted = [self.status[i] for i in order]
        stopped = np.array([x.strip().lower() not in ("completed", "")
                            for x in self.status_sorted], dtype=bool)
        return self.speed[order], a, self.sustained[order], stopped, unit


def split_channels(groups):
    names = [c.strip() for g in groups for c in g.split(",") if c.strip()]
    if groups and not names:
        raise UserError("-c: no channel names given (see them with --list)")
    names = [n[len(PREFIX):] if n.startswith(PREFIX) else n for n in names]
    return list(dict.fromkeys(names))


def select_channels(sweeps, wanted):
    have = list(dict.fromkeys(c for s in sweeps for c in s.channels))
    if not wanted:
        return have
    unknown = [n for n in wanted if n not in have]
    if unknown:
        lines = []
        for n in unknown:
            near = difflib.get_close_matches(n, have, n=3)
            hint = f" (did you mean {', '.join(near)}?)" if near else ""
            lines.append(f"no channel '{n}' in {', '.join(s.path for s in sweeps)}{hint}")
        lines.append("amplitude channels: " + " ".join(have))
        raise UserError("\n".join(lines))
    return wanted


def fmt_speed(v_ms, unit):
    return f"{v_ms * SPEED_UNITS[unit]:.4g} {unit}"


def list_inputs(inputs, unit):
    for s in inputs:
        t = s.table
        if s.kind == "continuation":
            print(f"{s.path}: '{t.title}', {t.rows} points, {fmt_speed(s.speed.min(), unit)} … "
                  f"{fmt_speed(s.speed.max(), unit)}, stable at {int(s.stable.sum())}")
            for n in t.notes:
                print(f"  note: {n}")
            for kind, v, amps, refined in s.special:
                a = ", ".join(f"{c} {x:.4g}" for c, x in amps.items())
                print(f"  {kind} at {fmt_speed(v, unit)}{' (refined)' if refined else ''}"
                      f"{': ' + a if a else ''}")
            print(f"  channels: {' '.join(s.channels)}")
            continue
        if s.kind == "bisection":
            print(f"{s.path}: '{t.title}'")
            print(f"  nonlinear critical speed {fmt_speed(s.v_nl, unit)} (bracket "
                  f"{fmt_speed(s.bracket_low, unit)} … {fmt_speed(s.v_nl, unit)})")
            if s.vlin is not None:
                print(f"  linear critical speed {fmt_speed(s.vlin, unit)}")
            if s.cycle_amplitude is not None:
                print(f"  limit-cycle amplitude at the top speed {s.cycle_amplitude:.4g} "
                      "(not plotted: the table does not give that speed)")
            continue
        print(f"{s.path}: '{t.title}', {t.rows} speeds, {fmt_speed(s.speed.min(), unit)} … "
              f"{fmt_speed(s.speed.max(), unit)}, sustained at {int(s.sustained.sum())}")
        for n in t.notes:
            print(f"  note: {n}")
        width = max(len(c) for c in s.channels)
        for c in s.channels:
            a = t.column(PREFIX + c)
            u = s.units[c] if s.unit_given[c] else (f"{s.units[c]} (--amplitude-unit)"
                                                    if s.units[c] else "no unit in the table")
            print(f"  {c:<{width}}  {u}  (max {np.nanmax(a):.4g})")
        stopped = [(s.speed[i], x) for i, x in enumerate(s.status)
                   if x.strip().lower() not in ("completed", "")]
        for v, x in stopped:
            print(f"  stopped at {fmt_speed(v, unit)}: {x}")
        print(f"  linear critical speed "
              f"{fmt_speed(s.vlin, unit) if s.vlin is not None else 'none in range'}; lowest "
              f"sustained {fmt_speed(s.lowest, unit) if finite(s.lowest) else 'none'}; "
              f"onset: {s.onset}")


def colours(n):
    cmap = plt.get_cmap("tab10" if n <= 10 else "tab20")
    return [cmap(k % cmap.N) for k in range(n)]


def group_close(values, tol):
    """Indices of values grouped where sorted neighbours are closer than tol."""
    order = np.argsort(values)
    groups = []
    for k in order:
        if groups and values[k] - values[groups[-1][-1]] < tol:
            groups[-1].append(k)
        else:
            groups.append([k])
    return groups


def vline_label(ax, x, text, colour, top, left):
    """Rotated label beside a vertical line: at the top or bottom, left or right of it."""
    ax.annotate(text, xy=(x, 0.98 if top else 0.02), xycoords=("data", "axes fraction"),
                xytext=(-3 if left else 3, 0), textcoords="offset points", rotation=90,
                ha="right" if left else "left", va="top" if top else "bottom",
                fontsize="small", color=colour, zorder=6,
                bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))


def title_for(sweeps, bisections, args, unit, conts=()):
    if args.title:
        return args.title
    conts = list(conts)
    modes = list(dict.fromkeys(s.mode for s in conts + sweeps))
    title = f"{' / '.join(modes)}: limit-cycle amplitude vs speed — " + \
        ", ".join(os.path.basename(s.path) for s in conts + sweeps + bisections)
    if conts and not sweeps:
        c = conts[0]
        line = "periodic-orbit branch"
        if c.vlin is not None:
            line += f" — Hopf (linear critical speed) {fmt_speed(c.vlin, unit)}"
        if finite(c.lowest_fold):
            line += f", lowest fold {fmt_speed(c.lowest_fold, unit)}"
        if finite(c.lowest):
            line += f", lowest stable orbit {fmt_speed(c.lowest, unit)}"
        return title + "\n" + line
    onsets = [s.onset for s in sweeps]
    if len(set(onsets)) == 1:
        line = f"onset: {onsets[0]}"
    else:
        line = "onset: " + "; ".join(f"{o} ({s.label})" for o, s in zip(onsets, sweeps))
    vl = [s.vlin for s in sweeps + bisections if s.vlin is not None]
    if vl and max(vl) - min(vl) <= 1e-3 * max(vl):
        line += f" — linear critical speed {fmt_speed(vl[0], unit)}"
    if len(sweeps) == 1 and finite(sweeps[0].lowest):
        line += f", lowest sustained {fmt_speed(sweeps[0].lowest, unit)}"
    for c in conts:
        if finite(c.lowest_fold):
            line += f", fold {fmt_speed(c.lowest_fold, unit)} ({c.label})"
    for b in bisections:
        line += f", nonlinear critical {fmt_speed(b.v_nl, unit)}"
    return title + "\n" + line


def draw_continuations(ax, conts, channels, chan_cols, k_unit, unit, many, handles):
    """Branches: stable solid, unstable dashed; folds as stars (speed labelled), other
    bifurcations as diamonds. Returns the amplitude units drawn."""
    units = set()
    kinds = set()
    for k, s in enumerate(conts):
        for j, c in enumerate(channels):
            if c not in s.channels:
                continue
            v, a, st, u, scale = s.branch(c)
            units.add(u)
            col = chan_cols[c] if not many else colours(len(conts))[k]
            x = v * k_unit
            # runs of equal stability, each joined to the next point so the line is unbroken
            start = 0
            for i in range(1, len(x) + 1):
                if i == len(x) or st[i] != st[start]:
                    end = min(i + 1, len(x))
                    ax.plot(x[start:end], a[start:end], "-" if st[start] else "--", color=col,
                            linewidth=2.0 if st[start] else 1.4, zorder=4)
                    start = i
            name = f"{s.label}: {c}" if many else f"{c} (continuation)"
            handles.append(Line2D([], [], color=col, linewidth=2.0, label=name))
            for kind, vs, amps, refined in s.special:
                if kind == "hopf":
                    ax.plot(vs * k_unit, 0.0, "o", color=col, markersize=7, zorder=6,
                            clip_on=False)
                    kinds.add("hopf")
                    continue
                if c not in amps:
                    continue
                y = amps[c] * scale
                if kind == "fold":
                    ax.plot(vs * k_unit, y, "*", color="tab:red", markersize=15,
                            markeredgecolor="k", zorder=7)
                    if j == 0:
                        ax.annotate(f"fold {vs * k_unit:.4g} {unit}", xy=(vs * k_unit, y),
                                    xytext=(8, -14), textcoords="offset points",
                                    fontsize="small", color="tab:red", zorder=7,
                                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none",
                                              alpha=0.8))
                    kinds.add("fold")
                else:
                    ax.plot(vs * k_unit, y, "D", color="tab:purple", markersize=8,
                            markeredgecolor="k", zorder=7)
                    if j == 0:
                        ax.annotate(kind, xy=(vs * k_unit, y), xytext=(8, 6),
                                    textcoords="offset points", fontsize="small",
                                    color="tab:purple", zorder=7)
                    kinds.add("other")
    handles.append(Line2D([], [], color="0.3", linewidth=2.0, label="stable periodic orbit"))
    handles.append(Line2D([], [], color="0.3", linestyle="--", linewidth=1.4,
                          label="unstable periodic orbit"))
    if "hopf" in kinds:
        handles.append(Line2D([], [], color="0.3", marker="o", linestyle="none",
                              label="Hopf point (linear critical speed)"))
    if "fold" in kinds:
        handles.append(Line2D([], [], color="tab:red", marker="*", markersize=12,
                              markeredgecolor="k", linestyle="none", label="fold"))
    if "other" in kinds:
        handles.append(Line2D([], [], color="tab:purple", marker="D", markeredgecolor="k",
                              linestyle="none", label="branch point / period doubling / torus"))
    return units


def plot(sweeps, bisections, channels, args, conts=()):
    unit, k_unit = args.speed_unit, SPEED_UNITS[args.speed_unit]
    fig, ax = plt.subplots(figsize=(13, 6.5))
    conts = list(conts)
    many = len(sweeps) > 1 or len(conts) > 1
    file_cols = colours(len(sweeps + bisections)) if many else ["k"] * (1 + len(bisections))
    chan_cols = dict(zip(channels, colours(len(channels))))
    markers = ["o", "s", "^", "D", "v", "P", "X", "<", ">"]
    styles = ["-", "--", "-.", ":"]
    curves = []  # (file index, channel index, channel, v, a, sustained, stopped, unit)
    for k, s in enumerate(sweeps):
        for j, c in enumerate(channels):
            if c in s.channels:
                curves.append((k, j, c) + s.amplitude(c))
    handles, stopped_any = [], []
    amp_units = {cv[-1] for cv in curves} | draw_continuations(
        ax, conts, channels, chan_cols, k_unit, unit, len(conts) > 1, handles)
    mixed = len(amp_units) > 1
    for k, j, c, v, a, sus, stopped, u in curves:
        s = sweeps[k]
        col = file_cols[k] if many else chan_cols[c]
        mk = markers[j % len(markers)]
        ls = styles[k % len(styles)]
        x = v * k_unit
        name = f"{s.label}: {c}" if many else c
        ok = ~stopped  # a run that stopped (derailment ...) has no amplitude: × on the axis
        ax.plot(x[ok], a[ok], ls, color=col, linewidth=1.2, alpha=0.8, zorder=2)
        ax.plot(x[ok & sus], a[ok & sus], mk, color=col, markersize=6, linestyle="none",
                zorder=3)
        ax.plot(x[ok & ~sus], a[ok & ~sus], mk, color=col, markerfacecolor="white",
                markersize=6, linestyle="none", zorder=3)
        if stopped.any():
            ax.plot(x[stopped], np.zeros(int(stopped.sum())), "x", color=col, markersize=10,
                    markeredgewidth=2, linestyle="none", zorder=5, clip_on=False,
                    transform=ax.get_xaxis_transform())
            for i in np.flatnonzero(stopped):
                m = re.search(r"\bby (\S+?):", s.status_sorted[i])
                stopped_any.append(m.group(1) if m else "run failed")
        if mixed:
            name += f" [{u or 'no unit'}]"
        handles.append(Line2D([], [], color=col, linestyle=ls, marker=mk, label=name))
    if args.log_y:
        ax.set_yscale("log")
    else:
        ax.set_ylim(bottom=0.0)

    # Vertical lines. Linear critical speeds that agree (0.1 %) share one line and label.
    lin = [(s.vlin, k) for k, s in enumerate(sweeps + bisections) if s.vlin is not None]
    if not lin:
        lin = [(s.vlin, 0) for s in conts if s.vlin is not None][:1]
    agree = bool(lin) and max(v for v, _ in lin) - min(v for v, _ in lin) <= \
        1e-3 * max(abs(v) for v, _ in lin)
    lines = lin[:1] if agree else lin
    for v, k in lines:
        col = "k" if agree or not many else file_cols[k]
        ax.axvline(v * k_unit, color=col, linestyle="--", linewidth=1.2, zorder=1)
        who = "" if agree or not many else f" ({(sweeps + bisections)[k].label})"
        vline_label(ax, v * k_unit, f"linear critical speed {fmt_speed(v, unit)}{who}", col,
                    top=True, left=True)
    if lines:
        handles.append(Line2D([], [], color="k", linestyle="--",
                              label="linear critical speed (eigenvalues)"))

    low = [(s.lowest, k) for k, s in enumerate(sweeps) if finite(s.lowest)]
    xs = np.concatenate([s.speed for s in sweeps + conts]) * k_unit
    span = (xs.max() - xs.min()) or 1.0
    for v, k in low:
        col = file_cols[k] if many else "0.25"
        ax.axvline(v * k_unit, color=col, linestyle=":", linewidth=1.4, zorder=1)
        ax.plot(v * k_unit, 0.0, "^", color=col, markersize=9, clip_on=False, zorder=5,
                transform=ax.get_xaxis_transform())
    if low:
        vals = np.array([v * k_unit for v, _ in low])
        for g in group_close(vals, 0.03 * span):
            if many:
                text = "lowest sustained\n" + "\n".join(
                    f"{vals[i]:.4g} {unit} ({sweeps[low[i][1]].label})" for i in g)
            else:
                text = f"lowest sustained {vals[g[0]]:.4g} {unit}"
            col = file_cols[low[g[0]][1]] if many and len(g) == 1 else "0.25"
            # horizontal, right of the line just above the axis: below the sustained branch
            ax.annotate(text, xy=(vals[g[-1]], 0.0),
                        xycoords=("data", "axes fraction"), xytext=(7, 4),
                        textcoords="offset points", ha="left", va="bottom",
                        fontsize="small", color=col, zorder=6,
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
        handles.append(Line2D([], [], color="0.25", linestyle=":", marker="^",
                              label="lowest speed with a sustained limit cycle"))

    for b in bisections:
        k = len(sweeps) + bisections.index(b)
        col = file_cols[k] if many else "tab:red"
        lo, hi = sorted((b.bracket_low * k_unit, b.v_nl * k_unit))
        ax.axvspan(lo, hi, color=col, alpha=0.15, zorder=0)
        ax.axvline(b.v_nl * k_unit, color=col, linestyle="-.", linewidth=1.4, zorder=1)
        handles.append(Line2D([], [], color=col, linestyle="-.",
                              label=f"nonlinear critical speed {fmt_speed(b.v_nl, unit)} "
                                    f"({b.label}; bracket shaded)"))

    if sweeps:
        handles.append(Line2D([], [], color="0.4", marker="o", linestyle="none",
                              label="sustained limit cycle" + (" (time runs)" if conts else "")))
        handles.append(Line2D([], [], color="0.4", marker="o", markerfacecolor="white",
                              linestyle="none", label="not sustained (decaying)"))
    if stopped_any:
        why = ", ".join(dict.fromkeys(stopped_any))
        handles.append(Line2D([], [], color="0.4", marker="x", markeredgewidth=2,
                              linestyle="none",
                              label=f"run stopped early, no amplitude ({why}; see --list)"))

    amp_units.discard("")
    if mixed:
        ylabel = "limit-cycle amplitude, max |channel| (units in the legend)"
    elif len(amp_units) == 1:
        u = next(iter(amp_units))
        ylabel = f"limit-cycle amplitude, max |channel| [{u}]"
        if u == "mm":
            ylabel += " (channel unit m, shown in mm)"
    else:
        ylabel = "limit-cycle amplitude, max |channel| (no unit in the table)"
    ax.set_ylabel(ylabel)
    ax.set_xlabel(f"speed [{unit}]")
    ax.set_xlim(xs.min() - 0.02 * span, xs.max() + 0.02 * span)
    ax.grid(True, linewidth=0.4, alpha=0.6)
    # outside, right of the plot: nothing on the axes (curves, line labels) is hidden
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize="small",
              borderaxespad=0.0)
    fig.suptitle(title_for(sweeps, bisections, args, unit, conts), fontsize="medium")
    fig.tight_layout()
    return fig


def main(argv=None):
    args = None
    try:
        args = parse_args(sys.argv[1:] if argv is None else argv)
        if args.label and len(args.label) != len(args.tables):
            raise UserError(f"--label: {len(args.label)} labels for {len(args.tables)} files; "
                            "give one --label per file, in the order of the files")
        labels = args.label or [os.path.splitext(os.path.basename(p))[0] for p in args.tables]
        inputs = [Input(p, lab, args.amplitude_unit) for p, lab in zip(args.tables, labels)]
        sweeps = [s for s in inputs if s.kind == "sweep"]
        bisections = [s for s in inputs if s.kind == "bisection"]
        conts = [s for s in inputs if s.kind == "continuation"]
        if args.list:
            list_inputs(inputs, args.speed_unit)
            return 0
        if not sweeps and not conts:
            raise UserError(f"{', '.join(args.tables)}: only bisection tables; the plot needs a "
                            "bifurcation or ramp table (vdsim hunting --mode bifurcation, the "
                            "default) to draw the bisection result over")
        channels = select_channels(sweeps + conts, split_channels(args.channels))
        missing = sorted({c for s in sweeps + conts for c in channels if c in s.channels
                          and not s.units[c]})
        if missing:
            print(f"plot_hunting.py: note: the table gives no unit for {', '.join(missing)}; "
                  "plotted as written (--amplitude-unit m to plot metres in mm)",
                  file=sys.stderr)
        fig = plot(sweeps, bisections, channels, args, conts)
        out = args.output or os.path.splitext(args.tables[0])[0] + ".png"
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")
        return 0
    except (UserError, TableError) as e:
        print(f"plot_hunting.py: {e}", file=sys.stderr)
        return 2
    except (OSError, KeyError, ValueError, IndexError) as e:
        print(f"plot_hunting.py: {', '.join(getattr(args, 'tables', None) or [])}: {e}",
              file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
