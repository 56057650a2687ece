#!/usr/bin/env python3
"""Plot channels of a vdsim run file (HDF5, written by `vdsim run`).

Examples:
  plot_run.py run.h5 --list
  plot_run.py run.h5 -c ws1.y,ws2.y -c ws1.psi -o lateral.png
  plot_run.py run.h5 -c ws1.y --x distance --title "Wheelset on tangent track"

Each -c group goes on its own subplot (sharing the x axis); channels are looked up by name in
/states, /outputs and /inputs. Needs only numpy, matplotlib and h5py.
"""

import argparse
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only: works without a display (CI, ssh)
    import matplotlib.pyplot as plt
    import h5py
    from vdsim_tables import UserError, check_channels, text
except ImportError as e:  # reported as it is: usually a second python3 first on PATH
    sys.exit(f"plot_run.py: {e}. It needs numpy, matplotlib and h5py (Debian: apt install "
             f"python3-numpy python3-matplotlib python3-h5py); if they are installed, run it "
             f"as /usr/bin/python3 {sys.argv[0]} (this is {sys.executable})")

TABLES = ("states", "outputs", "inputs")


def text_list(attrs, key, n):
    if key not in attrs:
        return [""] * n
    return [text(v) for v in np.atleast_1d(attrs[key])]


class Run:
    """The parts of a run file the plots need; columns are read on demand."""

    def __init__(self, path):
        if not os.path.exists(path):
            raise UserError(f"{path}: no such file")
        if not h5py.is_hdf5(path):
            raise UserError(f"{path}: not an HDF5 file (vdsim run files are written as .h5)")
        self.path = path
        self.file = h5py.File(path, "r")
        for name in ("time",) + TABLES + ("meta",):
            if name not in self.file:
                raise UserError(f"{path}: no '/{name}' (is this a vdsim run file?)")
        self.meta = {k: v for k, v in self.file["meta"].attrs.items()}
        # name -> (table, column, unit, description); states first, as the C++ reader does
        self.channels = {}
        for table in TABLES:
            ds = self.file[table]
            names = text_list(ds.attrs, "names", ds.shape[1])
            units = text_list(ds.attrs, "units", len(names))
            descriptions = text_list(ds.attrs, "descriptions", len(names))
            for j, name in enumerate(names):
                self.channels.setdefault(name, (table, j, units[j], descriptions[j]))

    def meta_text(self, key, default=""):
        return text(self.meta[key]) if key in self.meta else default

    def meta_number(self, key):
        return float(self.meta[key]) if key in self.meta else None

    def time(self):
        return self.file["time"][:]

    def column(self, name):
        table, j, _, _ = self.channels[name]
        return self.file[table][:, j]

    def unit(self, name):
        return self.channels[name][2]

    def events(self):
        if "events" not in self.file or "time" not in self.file["events"]:
            return [], []
        ev = self.file["events"]
        names = [text(n) for n in ev["name"][:]] if "name" in ev else []
        return ev["time"][:], names

    def check(self, names):
        """Raises UserError naming the unknown channels and what the file has."""
        check_channels(self.path, names, self.channels, "file")


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="plot_run.py",
        description="Plot channels of a vdsim run file (HDF5) to a PNG/PDF/SVG file.",
        epilog="Exit status: 0 ok, 2 bad arguments, unknown channel or unreadable file.")
    p.add_argument("run", help="run file written by vdsim (e.g. out/run.h5; a .part file works)")
    p.add_argument("-c", "--channels", action="append", default=[], metavar="CH1,CH2",
                   help="comma-separated channels for one subplot; repeat for more subplots")
    p.add_argument("--x", choices=("time", "distance"), default="time",
                   help="x axis: time [s], or distance travelled = speed x time [m]")
    p.add_argument("-o", "--output", help="image file (default: RUN without .h5, plus .png); "
                   "the extension picks the format")
    p.add_argument("--title", help="figure title (default: model type and speed)")
    p.add_argument("--events", action="store_true", help="mark event times with dotted lines")
    p.add_argument("--list", action="store_true", help="list the channels with units and exit")
    return p.parse_args(argv)


def list_channels(run):
    status = run.meta_text("status", "?")
    print(f"{run.path}: model {run.meta_text('model_type') or '?'}, status {status}, "
          f"{len(run.file['time'])} samples")
    if status != "completed" and run.meta_text("stop_reason"):
        print(f"  stopped: {run.meta_text('stop_reason')}")
    width = max((len(n) for n in run.channels), default=0)
    for table in TABLES:
        entries = [(n, c) for n, c in run.channels.items() if c[0] == table]
        if not entries:
            continue
        print(f"{table}:")
        for name, (_, _, unit, description) in entries:
            line = f"  {name:<{width}}  {unit or '-'}"
            if description:
                line += f"  ({description})"
            print(line)


def default_title(run):
    title = run.meta_text("model_type") or "vdsim run"
    speed = run.meta_number("speed")
    if speed:
        title += f" at {speed:g} m/s ({speed * 3.6:.1f} km/h)"
    return title


def plot(run, groups, args):
    t = run.time()
    speed = run.meta_number("speed")
    start = run.meta_number("start_distance") or 0.0
    if args.x == "distance":
        if "distance" in run.file:
            x = run.file["distance"][:]  # the recorder's own track position (newer files)
        elif speed:
            x = start + speed * t
        else:
            raise UserError(f"{run.path}: /meta has no speed, so there is no distance axis; "
                            "use --x time")
        xlabel = "distance [m]"
    else:
        x, xlabel = t, "time [s]"

    fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False,
                             figsize=(10, 2.2 + 2.3 * len(groups)))
    ev_t, ev_names = run.events() if args.events else ([], [])
    ev_x = start + np.asarray(ev_t) * (speed or 0.0) if args.x == "distance" else np.asarray(ev_t)
    # One colour per event name, named in a figure legend with its count, so each line says
    # which event it is.
    kinds = list(dict.fromkeys(ev_names))
    colour = {k: f"C{(i + 3) % 10}" for i, k in enumerate(kinds)}
    for ax, group in zip(axes[:, 0], groups):
        units = []
        for name in group:
            if run.unit(name) not in units:
                units.append(run.unit(name))
        for name in group:
            # Units go in the legend too when the subplot mixes them.
            label = f"{name} [{run.unit(name) or '-'}]" if len(units) > 1 else name
            ax.plot(x, run.column(name), label=label, linewidth=1.0)
        for xe, kind in zip(ev_x, ev_names or [""] * len(ev_x)):
            ax.axvline(xe, color=colour.get(kind, "0.5"), linestyle=":", linewidth=0.9)
        label = ", ".join(u or "-" for u in units)
        ax.set_ylabel(f"{group[0]} [{label}]" if len(group) == 1 else f"[{label}]")
        if len(group) > 1:
            ax.legend(loc="best", fontsize="small")
        ax.grid(True, linewidth=0.4, alpha=0.6)
    axes[-1, 0].set_xlabel(xlabel)
    if len(x):
        axes[-1, 0].set_xlim(x[0], x[-1])

    if kinds:
        from matplotlib.lines import Line2D
        handles = [Line2D([], [], color=colour[k], linestyle=":", linewidth=1.5,
                          label=f"{k} ({ev_names.count(k)}×)") for k in kinds]
        fig.legend(handles=handles, loc="lower center", ncol=min(len(kinds), 4),
                   fontsize="small", title="events", title_fontsize="small", frameon=False)
    title = args.title or default_title(run)
    status = run.meta_text("status", "?")
    if status != "completed":
        reason = run.meta_text("stop_reason")
        title += f"\n{status.upper()}" + (f": {reason}" if reason else "")
    # Long error texts would run off the figure: keep about the first 200 characters.
    fig.suptitle(title if len(title) < 200 else title[:197] + "...", fontsize="medium")
    fig.tight_layout()
    if kinds:  # room for the events legend below the x axis
        rows = (len(kinds) + 3) // 4
        fig.subplots_adjust(bottom=min(0.4, 0.05 + 0.05 * (rows + 1)))
    return fig


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        run = Run(args.run)
        if args.list:
            list_channels(run)
            return 0
        groups = [[c.strip() for c in g.split(",") if c.strip()] for g in args.channels]
        groups = [g for g in groups if g]
        if not groups:
            raise UserError("nothing to plot: give channels with -c CH1,CH2 "
                            "(see them with --list)")
        run.check([c for g in groups for c in g])
        fig = plot(run, groups, args)
        out = args.output
        if not out:
            base = args.run[:-5] if args.run.endswith(".part") else args.run
            out = os.path.splitext(base)[0] + ".png"
        fig.savefig(out, dpi=120)
        print(f"wrote {out}")
        return 0
    except UserError as e:
        print(f"plot_run.py: {e}", file=sys.stderr)
        return 2
    except (OSError, KeyError) as e:
        print(f"plot_run.py: {args.run}: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
