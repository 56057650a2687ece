#!/usr/bin/python3
"""Bit-for-bit regression aid for behaviour-preserving refactors.

  results_baseline.py capture VDSIM DIR   run every shipped config under configs/ that `vdsim run`
                                          accepts to DIR/<group>_<name>.h5, and write the
                                          modes / reproduce / hunting CSVs the README and the CLI
                                          tests use to DIR/*.csv
                                          (and, as text, `check --verbose` of every config and
                                          `vdsim models [TYPE]`)
  results_baseline.py compare DIR_A DIR_B compare /time, /states, /outputs, /inputs and /events
                                          (every dataset) of every run file bit for bit, and
                                          the /meta facts that do not depend on the clock; the
                                          CSVs and texts byte for byte

Exit status 0 when everything is identical, 1 on any difference (each one printed), 2 for bad
arguments. Needs python3-h5py and python3-numpy (Debian); run with /usr/bin/python3 when another
python3 comes first on PATH.

Typical use: build main, `capture` to a directory outside the work tree, then after every
refactoring step rebuild, `capture` again to a second directory and `compare` the two.
"""
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
CFG = ROOT / "configs"

# Short studies over shipped configs, as the README and tests/regression/cli_tests.cmake run
# them (kept short: the machine is shared). Each writes OUT/<name>.csv.
STUDIES = {
    "modes_poly552": ["modes", "weinstock/poly552_sample.yaml", "--speeds", "5:205:20 ft/s"],
    "modes_full_car": ["modes", "weinstock/app_c_full_car_time.yaml", "--speeds", "50:60:10 mph"],
    "modes_half_car": ["modes", "road/half_car_bump.yaml", "--speeds", "10:20:10"],
    "modes_golden_car": ["modes", "road/golden_car.yaml", "--speeds", "40:120:40 km/h"],
    "modes_bogie": ["modes", "manchester/vehicle1.yaml", "--speeds", "20:80:20"],
    "modes_semitrailer": ["modes", "chapman/semitrailer.yaml", "--speeds", "10:30:10"],
    "critical_poly552": ["critical-speed", "weinstock/poly552_sample.yaml", "--linear",
                         "--speeds", "5:205 ft/s"],
    "critical_bogie": ["critical-speed", "manchester/vehicle1.yaml", "--linear", "--speeds",
                       "20:150"],
    "reproduce_app_c": ["reproduce", "weinstock/app_c_full_car.yaml", "--set", "variant=as_run"],
    "reproduce_app_c_intended": ["reproduce", "weinstock/app_c_full_car.yaml"],
    "reproduce_app_b": ["reproduce", "weinstock/app_b_half_car.yaml", "--set", "variant=as_run"],
    "hunting_poly552": ["hunting", "weinstock/poly552_nonlinear.yaml", "--speeds",
                        "80:110:10 ft/s", "--settle", "10", "--measure", "3"],
}

def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def capture(vdsim, out):
    out.mkdir(parents=True, exist_ok=True)
    for cfg in sorted(CFG.rglob("*.yaml")):
        name = f"{cfg.parent.name}_{cfg.stem}"
        rc, text = run([vdsim, "check", str(cfg)])
        if rc != 0:
            print(f"skip {name}: `vdsim check` rc {rc} (not a run config)")
            continue
        # The resolved configuration: the registry and the readers must not change it.
        (out / f"{name}.check.txt").write_text(run([vdsim, "check", "--verbose", str(cfg)])[1])
        rc, text = run([vdsim, "run", str(cfg), "-o", str(out / f"{name}.h5"), "--force"])
        print(f"run {name}: rc {rc}")
        (out / f"{name}.run.txt").write_text(f"rc {rc}\n")
    listing = run([vdsim, "models"])[1]
    (out / "models.txt").write_text(listing)
    for line in listing.splitlines():
        if line.startswith("  ") and line.split():
            t = line.split()[0]
            (out / f"models_{t}.txt").write_text(run([vdsim, "models", t])[1])
    for name, args in STUDIES.items():
        cmd = [vdsim, args[0], str(CFG / args[1]), *args[2:], "--csv", str(out / f"{name}.csv"),
               "--force"]
        rc, text = run(cmd)
        print(f"{name}: rc {rc}")
        # The printed results too, without the lines that carry a wall time.
        kept = [l for l in text.splitlines() if " s\n" not in l + "\n" or "speeds" not in l]
        kept = [l for l in kept if not l.rstrip().endswith(" s") and "wrote" not in l]
        (out / f"{name}.study.txt").write_text(f"rc {rc}\n" + "\n".join(kept) + "\n")


def h5_items(path):
    import h5py
    import numpy as np
    items = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                items[name] = np.asarray(obj[()])
        f.visititems(visit)
    return items


def wanted(name):
    # /time, /states, /outputs, /inputs, /events and the channel tables: every dataset (the
    # file's clock-dependent facts, wall_time and created, are attributes of /meta).
    return True


META = ["model_type", "speed", "status", "stop_reason", "t_reached", "samples", "events",
        "solver", "last_state"]


def meta(path):
    import h5py
    with h5py.File(path, "r") as f:
        m = f["meta"].attrs if "meta" in f else {}
        return {k: repr(m[k]) for k in META if k in m}


def compare(a, b):
    import numpy as np
    diffs = 0
    files = sorted({p.name for p in a.iterdir()} | {p.name for p in b.iterdir()})
    for fn in files:
        pa, pb = a / fn, b / fn
        if not pa.exists() or not pb.exists():
            print(f"DIFF {fn}: only in {'B' if not pa.exists() else 'A'}")
            diffs += 1
            continue
        if fn.endswith(".h5"):
            ia, ib = h5_items(pa), h5_items(pb)
            ma, mb = meta(pa), meta(pb)
            for k in sorted(set(ma) | set(mb)):
                if ma.get(k) != mb.get(k):
                    print(f"DIFF {fn}:/meta@{k} {ma.get(k)} vs {mb.get(k)}")
                    diffs += 1
            for k in sorted(set(ia) | set(ib)):
                if not wanted(k):
                    continue
                if k not in ia or k not in ib:
                    print(f"DIFF {fn}:/{k} only in one file")
                    diffs += 1
                    continue
                x, y = ia[k], ib[k]
                same = x.shape == y.shape and x.dtype == y.dtype and (
                    x.tobytes() == y.tobytes() if x.dtype.kind != "O" else
                    bool(np.all(x == y)))
                if not same:
                    detail = ""
                    if x.shape == y.shape and x.dtype.kind == "f":
                        detail = f", max |diff| {np.nanmax(np.abs(x - y)):.3g}"
                    print(f"DIFF {fn}:/{k} shape {x.shape} vs {y.shape}{detail}")
                    diffs += 1
        elif pa.read_bytes() != pb.read_bytes():
            print(f"DIFF {fn}: contents differ")
            diffs += 1
    print(f"{len(files)} files compared, {diffs} differences")
    return diffs


def main(argv):
    if len(argv) != 4 or argv[1] not in ("capture", "compare"):
        print(__doc__, file=sys.stderr)
        return 2
    if argv[1] == "capture":
        capture(argv[2], pathlib.Path(argv[3]))
        return 0
    return 1 if compare(pathlib.Path(argv[2]), pathlib.Path(argv[3])) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
