"""A Python function of distance as a profile channel (vdsim.Callback).

1. With its derivatives, computed as the built-in sinusoid computes them (same operations in
   the same order, libm sin/cos through math.sin/cos), the callback gives the engine the very
   same inputs, so the run equals the `type: sinusoid` run bit for bit.
2. Returning z only (derivatives by central differences), against the same signal sampled into a
   CSV profile file (`type: file`, natural cubic spline): equal within the tolerance derived
   below.
Both also time the callback run against the built-in one (printed; README gives the numbers)."""
import math
import time

import numpy as np
import pytest

import vdsim

A = 0.00254        # m
WAVELENGTH = 11.8872  # m
SECONDS = 2.0

CONFIG = """
model:
  type: two_axle_vehicle
  parameters:
    conicity: 0.4
    spring_half_spacing: "3.25 ft"
    wheelset_yaw_inertia: "360 slug*ft^2"
    body_cg_height: "4 ft"
    lateral_creep_coefficient: "3e6 lb"
    longitudinal_creep_coefficient: "3e6 lb"
    semi_wheelbase_factor: 2
    body_roll_inertia: "4e3 slug*ft^2"
    body_yaw_inertia: "12e3 slug*ft^2"
    gravitational_yaw_stiffness: "1787 lb*ft/rad"
    gravitational_stiffness: "9.49e4 lb/ft"
    contact_half_distance: "2.5 ft"
    body_mass: "400 slug"
    wheelset_mass: "90 slug"
    rolling_radius: "1.75 ft"
    longitudinal_damping: "102.6 lb*s/ft"
    lateral_damping: "141.4 lb*s/ft"
    vertical_damping: "252.7 lb*s/ft"
    longitudinal_stiffness: "5e3 lb/ft"
    lateral_stiffness: "5e3 lb/ft"
    vertical_stiffness: "5e4 lb/ft"
speed: "18.288 m/s"
TRACK
simulation: {duration: "%g s", output_interval: "0.01 s"}
integrator: {method: bdf, rtol: 1e-6, max_steps: 100000}
""" % SECONDS

SINUSOID = f"track:\n  alignment: {{type: sinusoid, amplitude: '{A} m', wavelength: '{WAVELENGTH} m'}}"


def config(track):
    return CONFIG.replace("TRACK", track)


def sinusoid_with_derivatives(s):
    # excitation/profile.cpp Sinusoid::at, operation for operation.
    k = 2.0 * math.pi / WAVELENGTH
    z, dz, ddz = [], [], []
    for x in s:
        a = k * x + 0.0
        sn, cs = math.sin(a), math.cos(a)
        z.append(A * sn)
        dz.append(A * k * cs)
        ddz.append(-A * k * k * sn)
    return np.array(z), np.array(dz), np.array(ddz)


def sinusoid(s):
    return A * np.sin(2 * np.pi / WAVELENGTH * s)


def timed(f):
    t0 = time.perf_counter()
    r = f()
    return r, time.perf_counter() - t0


def test_callback_equals_the_built_in_sinusoid():
    builtin, t_builtin = timed(lambda: vdsim.loads(config(SINUSOID), name="sinusoid").run())
    cb = vdsim.Callback(sinusoid_with_derivatives)
    cfg = vdsim.loads(config(""), name="callback")
    r, t_cb = timed(lambda: cfg.run(profiles={"alignment": cb}))
    assert r.completed and builtin.completed
    assert np.array_equal(r.inputs.data, builtin.inputs.data)
    assert np.array_equal(r.states.data, builtin.states.data)
    assert cb.calls > 0
    print(f"built-in sinusoid {t_builtin:.3f} s, Python callback {t_cb:.3f} s "
          f"({cb.calls} calls, {t_cb / t_builtin:.1f}× slower)")


def test_callback_against_the_same_signal_from_a_file(tmp_path):
    # The file: the signal sampled every 5 cm over the distance the wheels cover, written with
    # repr() (exact doubles).
    dx = 0.05
    s = np.arange(-10.0, 18.288 * SECONDS + 10.0, dx)
    path = tmp_path / "alignment.csv"
    with open(path, "w") as f:
        f.write("distance [m],alignment [m]\n")
        for x, z in zip(s, sinusoid(s)):
            f.write(f"{x!r},{z!r}\n")
    from_file = vdsim.loads(config(f"track:\n  alignment: {{type: file, path: '{path}', "
                                   "column: alignment}"), name="file").run()
    cb = vdsim.Callback(sinusoid, step=1e-3)
    r = vdsim.loads(config(""), name="callback").run(profiles={"alignment": cb})
    assert r.completed and from_file.completed
    # Inputs: the spline's error on a sinusoid is (5/384) h⁴ max|z⁗| = (5/384) h⁴ A k⁴ ≈ 1.6e-11 m
    # for h = 5 cm (k = 2π/λ = 0.529 1/m); the central difference's is h_fd² A k³/6 ≈ 6e-14 for
    # the rate term (per unit speed). The rates are V dz/ds with the spline's derivative error
    # (1/24) h³ A k⁴ ≈ 1e-9 (m/m) × V = 18 m/s: 2e-8 m/s. Bound: 1e-10 m on positions and 5e-8
    # m/s on rates (both a few times the estimates, far below A = 2.5e-3 m, A k V = 2.5e-2 m/s).
    for j, name in enumerate(r.inputs.names):
        bound = 5e-8 if "rate" in name or name.endswith("_dot") else 1e-10
        assert np.max(np.abs(r.inputs.data[:, j] - from_file.inputs.data[:, j])) <= bound, name
    # States: inputs differing by ≤ 1e-10 m move the linear response by the same relative
    # amount (gain O(1) at these frequencies), far below what the solver's tolerance allows
    # between two runs that take different steps: rtol 1e-6 per step, accumulated over the
    # ~300 steps of 2 s of a damped system is ≲ 1e-4 of the amplitude; bound 1e-4 × max|x|.
    scale = np.max(np.abs(from_file.states.data), axis=0) + 1e-12
    err = np.max(np.abs(r.states.data - from_file.states.data), axis=0) / scale
    assert np.all(err <= 1e-4), dict(zip(r.states.names, err))


def test_callback_errors_are_raised():
    def broken(s):
        if np.any(s > 5.0):
            raise ValueError("no track beyond 5 m")
        return np.zeros_like(s)

    cfg = vdsim.loads(config(""), name="callback")
    with pytest.raises(ValueError, match="no track beyond 5 m") as info:
        cfg.run(profiles={"alignment": broken})
    r = info.value.result
    assert r.status == "failed" and "no track beyond 5 m" in r.stop_reason and r.samples >= 1
    # A result of the wrong shape is an engine-side failure: the run fails (as any run that
    # fails midway) and says why.
    r = cfg.run(profiles={"alignment": lambda s: np.zeros(2)})
    assert r.status == "failed" and "one value per distance" in r.stop_reason
    with pytest.raises(vdsim.Error, match="unknown|channel"):
        cfg.run(profiles={"alinement": sinusoid})
