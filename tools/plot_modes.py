#!/usr/bin/env python3
"""Plot the modes of a vdsim modes table (CSV or HDF5, written by `vdsim modes`).

Examples:
  plot_modes.py modes.csv --list
  plot_modes.py modes.csv -o modes.png                       # frequency and damping vs speed
  plot_modes.py modes.h5 --modes 0-4 --fmax 6 --zeta-range -0.05:0.06
  plot_modes.py modes.csv --root-locus -o locus.png          # real vs imaginary part

One line per mode_id (vdsim has already tracked the modes across speeds), labelled with the
mode's most frequent dominant states. The damping plot marks zero damping, and the speeds in
the "crossings" table are drawn as dotted vertical lines on both plots. Needs only numpy,
matplotlib (and h5py for .h5 files).
"""

import argparse
import collections
import os
import re
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only: works without a display (CI, ssh)
    import matplotlib.pyplot as plt
    from vdsim_tables import read_tables, find_table, TableError
except ImportError as e:  # reported as it is: usually a second python3 first on PATH
    sys.exit(f"plot_modes.py: {e}. It needs numpy and matplotlib (and h5py for .h5 files; "
             f"Debian: apt install python3-numpy python3-matplotlib python3-h5py); if they are "
             f"installed, run it as /usr/bin/python3 {sys.argv[0]} (this is {sys.executable})")

MODE_COLUMNS = ("speed", "mode_id", "real", "imag", "frequency_hz", "damping_ratio")
CROSSING_COLUMNS = ("speed", "mode_id", "destabilising")


class UserError(Exception):
    """A problem with the command line or the file, shown without a traceback."""


def parse_range(text, what):
    """"A:B" (or "A,B") -> (A, B) floats."""
    parts = re.split(r"[:,]", text.strip())
    try:
        lo, hi = (float(p) for p in parts)
    except ValueError:
        raise UserError(f"{what}: expected FROM:TO (e.g. -0.05:0.1), got '{text}'") from None
    if not lo < hi:
        raise UserError(f"{what}: FROM must be below TO, got '{text}'")
    return lo, hi


def parse_ids(text):
    """"0,3,5" or "0-4,7" -> sorted list of ints."""
    ids = set()
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        m = re.fullmatch(r"(\d+)\s*-\s*(\d+)", part)
        try:
            if m:
                ids.update(range(int(m.group(1)), int(m.group(2)) + 1))
            else:
                ids.add(int(part))
        except ValueError:
            raise UserError(f"--modes: expected mode ids like 0,3,5 or 0-4, got '{part}'") \
                from None
    if not ids:
        raise UserError("--modes: no mode ids given")
    return sorted(ids)


def parse_args(argv):
    # "--zeta-range -0.05:0.1": argparse would take the negative value for an option.
    argv, i = list(argv), 0
    while i < len(argv) - 1:
        if argv[i] in ("--zeta-range", "--real-range") and argv[i + 1].startswith("-"):
            argv[i:i + 2] = [f"{argv[i]}={argv[i + 1]}"]
        i += 1
    p = argparse.ArgumentParser(
        prog="plot_modes.py",
        description="Plot frequency and damping ratio vs speed (or a root locus) from a vdsim "
                    "modes table (CSV or HDF5) to a PNG/PDF/SVG file.",
        epilog="Exit status: 0 ok, 2 bad arguments, unknown mode or unreadable file.")
    p.add_argument("table", help="table file written by `vdsim modes` (.csv or .h5)")
    p.add_argument("-o", "--output", help="image file (default: TABLE without extension, plus "
                   ".png, or _root_locus.png); the extension picks the format")
    p.add_argument("--modes", metavar="IDS", help="mode ids to plot, e.g. 0,3,5 or 0-4 "
                   "(default: every mode that oscillates at some speed)")
    p.add_argument("--fmax", type=float, metavar="HZ",
                   help="upper limit of the frequency axis [Hz] (root locus: imag <= 2π·HZ)")
    p.add_argument("--zeta-range", metavar="LO:HI", help="damping-ratio axis limits, e.g. "
                   "-0.05:0.1")
    p.add_argument("--root-locus", action="store_true",
                   help="plot real vs imaginary part of each mode instead, coloured by speed")
    p.add_argument("--real-range", metavar="LO:HI",
                   help="root locus: real-part axis limits [1/s], e.g. -1:0.5")
    p.add_argument("--si", action="store_true",
                   help="speed axis in m/s even when the table has a speed_in_<unit> column")
    p.add_argument("--title", help="figure title (default: table title and file name)")
    p.add_argument("--list", action="store_true",
                   help="list the modes (ids, dominant states, ranges) and crossings, and exit")
    return p.parse_args(argv)


class Modes:
    """The modes table and the crossings table of a `vdsim modes` file."""

    def __init__(self, path, si=False):
        self.path = path
        tables = read_tables(path)
        self.table = find_table(tables, path, MODE_COLUMNS, "modes table")
        t = self.table
        self.crossings = next((c for c in tables if c is not t and
                               all(k in c.columns for k in CROSSING_COLUMNS)), None)
        # Display speed: the first speed_in_<unit> column, if any (and not --si).
        display = [c for c in t.columns if c.startswith("speed_in_")]
        self.speed_col = display[0] if display and not si else "speed"
        self.speed_unit = t.unit(self.speed_col) or self.speed_col[len("speed_in_"):] or "m/s"
        self.ids = sorted({int(i) for i in t.column("mode_id")})
        if t.text is None:
            self.texts = [""] * t.rows
        else:
            self.texts = t.text

    def mode(self, mode_id):
        """Rows of one mode, sorted by speed: dict of column -> array, plus 'text'."""
        t = self.table
        rows = np.flatnonzero(t.column("mode_id") == mode_id)
        speed = t.column(self.speed_col)[rows]
        order = np.argsort(speed, kind="stable")
        rows = rows[order]
        out = {c: t.column(c)[rows] for c in MODE_COLUMNS}
        out["v"] = speed[order]
        out["text"] = [self.texts[i] for i in rows]
        return out

    def oscillating(self, mode_id):
        return bool(np.any(self.mode(mode_id)["imag"] != 0))

    def label(self, mode_id):
        return dominant_label(self.mode(mode_id)["text"])

    def crossing_rows(self):
        """(speed in display unit, mode id, frequency or nan, destabilising, text) per crossing."""
        c = self.crossings
        if c is None or c.rows == 0:
            return []
        col = self.speed_col if c.has(self.speed_col) else "speed"
        if col != self.speed_col:  # m/s only: convert with the modes table's ratio
            ratio = ratio_of(self.table, self.speed_col)
            v = c.column("speed") * ratio
        else:
            v = c.column(col)
        f = c.column("frequency_hz") if c.has("frequency_hz") else np.full(c.rows, np.nan)
        texts = c.text or [""] * c.rows
        return [(v[i], int(c.column("mode_id")[i]), f[i], c.column("destabilising")[i] > 0,
                 texts[i]) for i in range(c.rows)]


def ratio_of(table, col):
    s, d = table.column("speed"), table.column(col)
    ok = s != 0
    return float(np.median(d[ok] / s[ok])) if ok.any() else 1.0


def state_names(text):
    """"ws2.y(19%) ws1.y(19%)" -> ["ws2.y", "ws1.y"]."""
    return [re.sub(r"\(.*?\)$", "", w) for w in text.split()]


def dominant_label(texts):
    """The most frequent set of dominant states of a mode (shares and order ignored), shown in
    the order it appears most often; "" when the table has no dominant states."""
    keys = collections.Counter()
    shown = collections.defaultdict(collections.Counter)
    for t in texts:
        names = state_names(t)
        if not names:
            continue
        key = tuple(sorted(names))
        keys[key] += 1
        shown[key][" ".join(names)] += 1
    if not keys:
        return ""
    key, _ = keys.most_common(1)[0]
    return shown[key].most_common(1)[0][0]


def select_modes(modes, spec):
    if spec:
        ids = parse_ids(spec)
        unknown = [i for i in ids if i not in modes.ids]
        if unknown:
            raise UserError(f"{modes.path}: no mode {', '.join(map(str, unknown))}; the table "
                            f"has modes {compact_ids(modes.ids)} (see them with --list)")
        return ids
    ids = [i for i in modes.ids if modes.oscillating(i)]
    if not ids:
        raise UserError(f"{modes.path}: no mode oscillates at any speed; choose modes with "
                        f"--modes (the table has {compact_ids(modes.ids)})")
    return ids


def compact_ids(ids):
    """[0,1,2,5] -> "0-2, 5"."""
    parts, ids = [], sorted(ids)
    i = 0
    while i < len(ids):
        j = i
        while j + 1 < len(ids) and ids[j + 1] == ids[j] + 1:
            j += 1
        parts.append(str(ids[i]) if i == j else f"{ids[i]}-{ids[j]}")
        i = j + 1
    return ", ".join(parts)


def list_modes(modes):
    t = modes.table
    v = t.column(modes.speed_col)
    print(f"{modes.path}: '{t.title}', {len(modes.ids)} modes at {len(np.unique(v))} speeds, "
          f"{v.min():g} … {v.max():g} {modes.speed_unit}")
    for n in t.notes:
        print(f"  note: {n}")
    print(f"  {'id':>3}  {'frequency [Hz]':>17}  {'damping ratio':>19}  dominant states")
    for i in modes.ids:
        m = modes.mode(i)
        kind = "" if np.any(m["imag"] != 0) else "  (real: not plotted by default)"
        print(f"  {i:>3}  {m['frequency_hz'].min():7.4g} … {m['frequency_hz'].max():<7.4g}  "
              f"{m['damping_ratio'].min():8.4g} … {m['damping_ratio'].max():<8.4g}  "
              f"{dominant_label(m['text']) or '-'}{kind}")
    rows = modes.crossing_rows()
    if modes.crossings is None:
        print("no crossings table")
    else:
        print(f"zero-damping crossings ({len(rows)}):")
        for v, i, f, up, text in rows:
            print(f"  {v:8.4g} {modes.speed_unit}  mode {i}  {f:.4g} Hz  "
                  f"{'destabilising' if up else 'restabilising'}  {text}")


def colours(n):
    cmap = plt.get_cmap("tab10" if n <= 10 else "tab20")
    return [cmap(k % cmap.N) for k in range(n)]


def mode_legend(modes, i):
    lab = modes.label(i)
    text = f"mode {i}: {lab}" if lab else f"mode {i}"
    # Two modes with the same dominant states (e.g. the two wheelset modes) would read the
    # same: the frequency at the lowest speed tells them apart.
    if lab and sum(1 for j in modes.ids if modes.label(j) == lab) > 1:
        m = modes.mode(i)
        k = int(np.argmin(m["v"]))
        text += f" ({m['frequency_hz'][k]:.3g} Hz at {m['v'][k]:.4g} {modes.speed_unit})"
    return text


def group_close(values, tol):
    """Indices of sorted values grouped where neighbours are closer than tol."""
    order = np.argsort(values)
    groups = []
    for k in order:
        if groups and values[k] - values[groups[-1][-1]] < tol:
            groups[-1].append(k)
        else:
            groups.append([k])
    return groups


def title_for(modes, args, extra=""):
    if args.title:
        return args.title
    t = modes.table
    title = f"{t.title or 'modes'}{extra} — {os.path.basename(modes.path)}"
    for n in t.notes[:2]:
        title += "\n" + (n if len(n) < 120 else n[:117] + "...")
    return title


def plot_vs_speed(modes, ids, args):
    fig, (axf, axz) = plt.subplots(2, 1, sharex=True, figsize=(11, 8.5))
    cols = dict(zip(ids, colours(len(ids))))
    styles = ["-", "--", "-.", ":"]
    handles = []
    widths = line_widths(len(ids))
    for k, i in enumerate(ids):
        m = modes.mode(i)
        ls = styles[(k // 10) % len(styles)] if len(ids) > 10 else "-"
        style = dict(color=cols[i], linewidth=widths[k], zorder=2 + k * 0.01)
        (h,) = axf.plot(m["v"], m["frequency_hz"], ls, label=mode_legend(modes, i), **style)
        axz.plot(m["v"], m["damping_ratio"], ls, **style)
        handles.append(h)
    axz.axhline(0.0, color="k", linewidth=1.0)
    axz.annotate("ζ = 0", xy=(1.0, 0.0), xycoords=("axes fraction", "data"),
                 xytext=(-4, 3), textcoords="offset points", ha="right", va="bottom",
                 fontsize="small")

    # Crossing speeds: dotted lines on both plots, a marker where the mode crosses, one label
    # per group of crossings too close together to be labelled apart.
    rows = [r for r in modes.crossing_rows() if r[1] in cols]
    if rows:
        v = np.array([r[0] for r in rows])
        vmin, vmax = modes.table.column(modes.speed_col).min(), \
            modes.table.column(modes.speed_col).max()
        for r in rows:
            for ax in (axf, axz):
                ax.axvline(r[0], color=cols[r[1]], linestyle=":", linewidth=1.0)
            marker = "v" if r[3] else "^"
            axz.plot(r[0], 0.0, marker, color=cols[r[1]], markersize=6, zorder=5)
            if np.isfinite(r[2]):
                axf.plot(r[0], r[2], "o", color=cols[r[1]], markersize=4, zorder=5)
        # Labels closer than one rotated label's height (plus a gap) are merged, so they never
        # overlap whatever the figure width: the height in pixels, converted to speed units.
        fig.canvas.draw()
        width_px = axz.get_window_extent().width or 1.0
        label_px = 1.6 * plt.rcParams["font.size"] * 0.83 * fig.dpi / 72.0
        tol = max(0.03, label_px / width_px) * (vmax - vmin or 1.0)
        for g in group_close(v, tol):
            text = ", ".join(f"{v[k]:.4g}" for k in g) + f" {modes.speed_unit}"
            axz.annotate(text, xy=(v[g[-1]], 1.0), xycoords=("data", "axes fraction"),
                         xytext=(3, -4), textcoords="offset points", rotation=90, ha="left",
                         va="top", fontsize="small", color="0.2",
                         bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
    axf.set_ylabel(modes.table.label("frequency_hz", "frequency"))
    axz.set_ylabel("damping ratio ζ")
    axz.set_xlabel(f"speed [{modes.speed_unit}]")
    if args.fmax:
        axf.set_ylim(0.0, args.fmax)
    else:
        axf.set_ylim(bottom=0.0)
    if args.zeta_range:
        axz.set_ylim(*args.zeta_range)
    v = modes.table.column(modes.speed_col)
    axz.set_xlim(v.min(), v.max())
    for ax in (axf, axz):
        ax.grid(True, linewidth=0.4, alpha=0.6)
    if rows:
        from matplotlib.lines import Line2D
        handles += [Line2D([], [], color="0.3", marker="v", linestyle=":",
                           label="zero-damping crossing\n(▼ destabilising, ▲ restabilising)")]
    fig.legend(handles=handles, loc="upper left", bbox_to_anchor=(0.70, 0.93),
               fontsize="small", title="mode: dominant states", title_fontsize="small")
    fig.suptitle(title_for(modes, args), fontsize="medium")
    fig.tight_layout(rect=(0, 0, 0.70, 0.95))
    return fig


def plot_root_locus(modes, ids, args):
    fig, ax = plt.subplots(figsize=(11, 7.5))
    cols = dict(zip(ids, colours(len(ids))))
    v_all = modes.table.column(modes.speed_col)
    norm = plt.Normalize(v_all.min(), v_all.max())
    cmap = plt.get_cmap("viridis")
    speeds = np.unique(v_all)
    step = max(1, len(speeds) // 40)  # about 40 speed dots per curve
    dotted = set(speeds[::step])
    handles = []
    widths = line_widths(len(ids))
    for k, i in enumerate(ids):
        m = modes.mode(i)
        x, y, v = m["real"], m["imag"], m["v"]
        if args.fmax:
            keep = m["frequency_hz"] <= args.fmax
            x, y, v = x[keep], y[keep], v[keep]
        if len(x) == 0:
            continue
        (h,) = ax.plot(x, y, "-", color=cols[i], linewidth=widths[k], zorder=2 + k * 0.01,
                       label=mode_legend(modes, i))
        handles.append(h)
        dots = np.array([s in dotted for s in v])
        ax.scatter(x[dots], y[dots], c=v[dots], cmap=cmap, norm=norm, s=9, zorder=3,
                   linewidths=0)
        ax.plot(x[0], y[0], "o", color=cols[i], markersize=6, markerfacecolor="white",
                zorder=4)
        # arrows in the direction of rising speed, at 1/3 and 2/3 of the curve's length
        seg = np.hypot(np.diff(x) / (np.ptp(x) or 1.0), np.diff(y) / (np.ptp(y) or 1.0))
        if len(seg) and seg.sum() > 0:
            s = np.concatenate([[0.0], np.cumsum(seg)]) / seg.sum()
            for frac in (1 / 3, 2 / 3):
                j = max(min(int(np.searchsorted(s, frac)), len(x) - 1), 1)
                ax.annotate("", xy=(x[j], y[j]), xytext=(x[j - 1], y[j - 1]), zorder=4,
                            arrowprops=dict(arrowstyle="-|>", color=cols[i], lw=1.2,
                                            mutation_scale=16))
    from matplotlib.lines import Line2D
    ax.axvline(0.0, color="k", linewidth=1.0, zorder=1)
    boundary = Line2D([], [], color="k", linewidth=1.0, label="stability boundary (real = 0)")
    rows = [r for r in modes.crossing_rows() if r[1] in cols and np.isfinite(r[2]) and
            (not args.fmax or r[2] <= args.fmax)]
    if rows:
        w = np.array([2 * np.pi * r[2] for r in rows])
        for r, wi in zip(rows, w):
            ax.plot(0.0, wi, "D", color=cols[r[1]], markeredgecolor="k", markersize=6, zorder=5)
        ylo, yhi = ax.get_ylim()
        for g in group_close(w, 0.025 * (yhi - ylo)):
            text = ", ".join(f"{rows[k][0]:.4g}" for k in g) + f" {modes.speed_unit}"
            ax.annotate(text, xy=(0.0, w[g[0]]), xytext=(8, 0), textcoords="offset points",
                        va="center", fontsize="small",
                        bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
        handles.append(Line2D([], [], color="0.5", marker="D", markeredgecolor="k",
                              linestyle="none", label="zero-damping crossing (speed)"))
    handles.append(boundary)
    if args.real_range:
        ax.set_xlim(*args.real_range)
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(sm, ax=ax, pad=0.01, label=f"speed [{modes.speed_unit}] (dots)")
    ax.set_xlabel(modes.table.label("real", "real part"))
    ax.set_ylabel(modes.table.label("imag", "imaginary part"))
    ax.grid(True, linewidth=0.4, alpha=0.6)
    ax.legend(handles=handles, loc="best", fontsize="small",
              title="mode: dominant states\n(○ lowest speed, arrows: rising speed)",
              title_fontsize="small")
    fig.suptitle(title_for(modes, args, ", root locus"), fontsize="medium")
    fig.tight_layout()
    return fig


def line_widths(n):
    """Wider lines for the first modes, so coinciding curves (pairs of nearly equal modes)
    show as a wide line with a thinner one on top, not as one."""
    return np.linspace(3.0, 1.2, n) if n > 1 else [1.5]


def main(argv=None):
    args = None
    try:
        args = parse_args(sys.argv[1:] if argv is None else argv)
        if args.zeta_range:
            args.zeta_range = parse_range(args.zeta_range, "--zeta-range")
        if args.real_range:
            args.real_range = parse_range(args.real_range, "--real-range")
        if args.fmax is not None and not args.fmax > 0:
            raise UserError(f"--fmax must be positive, got {args.fmax:g}")
        modes = Modes(args.table, si=args.si)
        if args.list:
            list_modes(modes)
            return 0
        ids = select_modes(modes, args.modes)
        fig = plot_root_locus(modes, ids, args) if args.root_locus else \
            plot_vs_speed(modes, ids, args)
        out = args.output or (os.path.splitext(args.table)[0] +
                              ("_root_locus.png" if args.root_locus else ".png"))
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")
        return 0
    except (UserError, TableError) as e:
        print(f"plot_modes.py: {e}", file=sys.stderr)
        return 2
    except (OSError, KeyError, ValueError) as e:
        print(f"plot_modes.py: {getattr(args, 'table', '')}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
