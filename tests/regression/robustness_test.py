#!/usr/bin/python3
"""Robustness of the vdsim command line (issue 16), run by CTest one scenario at a time:

    robustness_test.py VDSIM CONFIGS_DIR WORK_DIR SCENARIO

Each scenario is one defect class of issue 16: arguments and outputs checked before any file
is touched, an existing file kept, Ctrl-C seen by long operations (exit 130, partial results
written and marked), inputs that are not text / not regular files named as such, the exit code
of bad input (2). Every wait is a poll with a deadline; a vdsim that hangs is killed.
"""
import os
import signal
import subprocess
import sys
import time


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def run(cmd, timeout=120):
    print("running: " + " ".join(cmd))
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    out = p.stdout + p.stderr
    print(out)
    return p.returncode, out


def expect(cmd, rc, *needles, absent=()):
    code, out = run(cmd)
    if code != rc:
        fail("exit code %d, expected %d" % (code, rc))
    for n in needles:
        if n not in out:
            fail("output lacks %r" % n)
    for n in absent:
        if n in out:
            fail("output has %r" % n)
    return out


def write(path, text, mode="w"):
    with open(path, mode) as f:
        f.write(text)
    return path


def interrupt_after(cmd, seconds, deadline=60):
    """Starts cmd, sends SIGINT after `seconds`, returns (rc, output, seconds to exit)."""
    print("running: " + " ".join(cmd))
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(seconds)
    if proc.poll() is not None:
        out, err = proc.communicate()
        fail("ended (exit %d) before the signal; make it longer:\n%s%s" % (proc.returncode, out, err))
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    try:
        out, err = proc.communicate(timeout=deadline)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        fail("still running %d s after SIGINT (the signal is ignored)" % deadline)
    took = time.monotonic() - t0
    print(out + err)
    print("exit %d, %.2f s after the signal" % (proc.returncode, took))
    return proc.returncode, out + err, took


def main():
    vdsim, configs, work, scenario = sys.argv[1:5]
    os.makedirs(work, exist_ok=True)
    os.chdir(work)
    damped = os.path.join(configs, "weinstock", "poly552_damped.yaml")
    nonlinear = os.path.join(configs, "weinstock", "poly552_nonlinear.yaml")

    if scenario == "bad_channels_keep_file":
        # Defect 1: --force with a bad --channels must not destroy or replace the user's file.
        for f in ("keep.h5", "keep.csv"):
            write(f, "the user's earlier results\n")
        expect([vdsim, "run", damped, "-o", "keep.h5", "--force", "--csv", "keep.csv",
                "--channels", "ws1.y,bogus"], 2, "--channels", "no channel 'bogus'")
        for f in ("keep.h5", "keep.csv"):
            if open(f).read() != "the user's earlier results\n":
                fail(f + " was changed")
        for f in ("keep.h5.part", "keep.csv.part"):
            if os.path.exists(f):
                fail(f + " left behind")
        # ... and without --force a rerun is not blocked by a stub.
        os.remove("keep.h5")
        expect([vdsim, "run", damped, "-o", "keep.h5", "--csv", "new.csv", "--channels", "bogus"], 2)
        if os.path.exists("keep.h5") or os.path.exists("new.csv"):
            fail("a file was created by a refused run")
    elif scenario == "bad_outputs":
        # Defect 1 / 7: every output is checked before work; wrong kinds and places named.
        expect([vdsim, "run", damped, "-o", "x.csv"], 2, "HDF5 under a .csv name")
        expect([vdsim, "run", damped, "-o", "x.h5", "--csv", "y.h5"], 2, "CSV text under an HDF5")
        expect([vdsim, "run", damped, "-o", "x.h5", "--channels", "ws1.y"], 2, "no CSV is written")
        expect([vdsim, "run", damped, "-o", "/sys/vdsim_test.h5"], 2, "Permission denied",
               absent=("HDF5 error",))
        expect([vdsim, "modes", damped, "--speeds", "10:20:5", "-o", "m.csv"], 2, "HDF5 under a .csv")
        expect([vdsim, "modes", damped, "--speeds", "10:20:5", "--csv", "/sys/m.csv"], 2,
               "Permission denied")
        for f in ("x.h5", "x.csv", "y.h5", "m.csv"):
            if os.path.exists(f):
                fail(f + " was created by a refused command")
        write("exists.csv", "mine\n")
        expect([vdsim, "modes", damped, "--speeds", "10:20:5", "--csv", "exists.csv"], 2, "--force")
        if open("exists.csv").read() != "mine\n":
            fail("exists.csv was changed")
    elif scenario == "disk_space_warning":
        # Defect 7: a run whose file will not fit the free disk space is warned about at once.
        import shutil
        samples = 9e8  # just under the 1e9 limit
        if shutil.disk_usage(work).free > samples * 8 * 20:
            print("ok (skipped: more free disk space than this run could need)")
            return
        rc, out, took = interrupt_after([vdsim, "run", damped, "-o", "huge.h5", "--force",
                                         "--no-progress", "--set", "simulation.duration=9e4 s",
                                         "--set", "simulation.output_interval=1e-4 s"], 2)
        if "may need up to" not in out or "GB are free" not in out:
            fail("no disk space warning")
        if rc != 130:
            fail("exit %d, expected 130" % rc)
        os.remove("huge.h5")
    elif scenario == "hunting_sigint":
        # Defect 2: Ctrl-C during a long hunting study: exit 130 soon, partial table written.
        for f in ("hunt.csv",):
            if os.path.exists(f):
                os.remove(f)
        rc, out, took = interrupt_after([vdsim, "hunting", nonlinear, "--speeds", "90:100:5 ft/s",
                                         "--settle", "5000", "--csv", "hunt.csv"], 3)
        if rc != 130:
            fail("exit %d, expected 130" % rc)
        if took > 10:
            fail("took %.1f s to stop" % took)
        text = open("hunt.csv").read()
        if "interrupted by the user: partial results" not in text:
            fail("hunt.csv is not marked partial:\n" + text)
    elif scenario == "modes_sigint":
        # Defect 2: modes over very many speeds: exit 130, partial tables written and marked.
        rc, out, took = interrupt_after([vdsim, "modes", damped, "--speeds", "1:200:0.0001",
                                         "--csv", "modes.csv", "--force"], 3)
        if rc != 130:
            fail("exit %d, expected 130" % rc)
        if "interrupted by the user: partial results" not in open("modes.csv").read():
            fail("modes.csv is not marked partial")
    elif scenario == "profile_sigint":
        # Defect 2: reading a large profile stops at Ctrl-C.
        with open("big.csv", "w") as f:
            f.write("distance [m], alignment [mm]\n")
            for k in range(20):  # 4e6 lines, ~40 MB: seconds to read, well over 0.3 s
                f.write("".join("%d, 1\n" % (k * 200000 + i) for i in range(200000)))
        rc, out, took = interrupt_after([vdsim, "profile", "inspect", "big.csv"], 0.3)
        if rc not in (130, 2):  # 2: the (unsorted) file was already rejected: not this test
            fail("exit %d, expected 130" % rc)
        if rc == 2:
            fail("the file was rejected before the signal; make it bigger")
    elif scenario == "csv_units_required":
        # Defect 3: a header without units is refused, with the remedy.
        write("nounits.csv", "distance, alignment\n0, 0.1\n10, 0.2\n20, 0.1\n")
        expect([vdsim, "profile", "inspect", "nounits.csv"], 2,
               "nounits.csv:1: distance: the distance column 'distance' has no unit",
               "column 'alignment' has no unit", "units:")
        base = open(damped).read().replace("track:", "track_unused:")
        write("nounits.yaml", base + "\ntrack:\n  alignment: {type: file, path: nounits.csv}\n")
        expect([vdsim, "check", "nounits.yaml"], 2, "has no unit")
        # The config's units: supplies them.
        write("withunits.yaml", base + "\ntrack:\n  alignment: {type: file, path: nounits.csv, "
              "units: {distance: ft, alignment: in}}\n")
        expect([vdsim, "check", "withunits.yaml"], 2, "track_unused", absent=("has no unit",))
    elif scenario == "start_off_the_rail":
        # Defect 4: a start state beyond a terminal condition is bad input naming the state.
        out = expect([vdsim, "run", nonlinear, "--set", "initial_state.ws1.y=50 mm", "-o", "off.h5",
                      "--force"], 2, "ws1.y = 0.05 m", "derail_left", "0.0303187 m")
        if os.path.exists("off.h5"):
            fail("a run file was written")
    elif scenario == "not_text":
        # Defect 5 / 7: binary garbage, a directory, a FIFO, a missing file: one clear line each.
        with open("junk.csv", "wb") as f:
            f.write(b"\0" * (8 << 20))
        t0 = time.monotonic()
        out = expect([vdsim, "profile", "inspect", "junk.csv"], 2, "not a text file")
        if out.count("not a text file") != 1 or out.count("\n") > 3:
            fail("more than one line for a binary file")
        if time.monotonic() - t0 > 5:
            fail("too slow to reject binary data")
        os.makedirs("adir.csv", exist_ok=True)
        cfg = open(damped).read() + "\n"
        write("dir.yaml", cfg.replace("track:", "track_unused:") +
              "track:\n  alignment: {type: file, path: adir.csv}\n")
        expect([vdsim, "check", "dir.yaml"], 2, "is a directory", absent=("no header",))
        write("missing.yaml", cfg.replace("track:", "track_unused:") +
              "track:\n  alignment: {type: file, path: no_such.csv}\n")
        expect([vdsim, "check", "missing.yaml"], 2, "No such file or directory")
        if os.path.exists("fifo.yaml"):
            os.remove("fifo.yaml")
        os.mkfifo("fifo.yaml")
        expect([vdsim, "check", "fifo.yaml"], 2, "FIFO")
    elif scenario == "weak_answers":
        # Defect 7: each weak answer.
        expect([vdsim, "frobnicate"], 2, "unknown command 'frobnicate'")
        expect([vdsim, "check", damped, "--set", "foo.bar.baz=1"], 2, "--set foo")
        expect([vdsim, "check", os.path.join(configs, "weinstock", "app_b_half_car.yaml")], 2,
               "vdsim reproduce")
        write("quote.yaml", 'description: "unterminated\nspeed: "60 ft/s"\nmodel: {}\n'
              'simulation: {duration: "1 s"}\nx: [1\n')
        expect([vdsim, "check", "quote.yaml"], 2, "quote.yaml:1:14:", "quote is not closed")
        write("tab.yaml", "speed: 1\nmodel:\n\ttype: x\n")
        expect([vdsim, "check", "tab.yaml"], 2, "tab.yaml:3:1: a tab in the indentation")
        expect([vdsim, "frf", damped, "--input", "bogus"], 2, "--input")
        write("notrun.h5", "not a run file\n")
        expect([vdsim, "ride", "notrun.h5"], 2, "vdsim run")
        expect([vdsim, "check", damped, "--set", "integrator.rtol=1e-20"], 2, "1e-12")
        expect([vdsim, "check", damped, "--set", "integrator.method=rk4",
                "--set", "integrator.rk4_step=0.1 s"], 2, "longer than the output interval")
    else:
        fail("unknown scenario " + scenario)
    print("ok")


if __name__ == "__main__":
    main()
