"""The co-simulation examples (examples/*.py, examples/host.rs) run with short
horizons, and each one's summary figures are checked against an independent
calculation: the creep law, quasi-static force balances, the linear
eigen-analysis and critical speeds of the CLI, or fmpy itself."""
import json
import math
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import ROOT, railfmu

EXAMPLES = ROOT / "examples"
NONLINEAR_TWO_AXLE = str(EXAMPLES / "vehicles" / "two-axle-nonlinear.toml")
G = 9.81


def run_example(name, fmu, out, *args):
    """Runs examples/NAME.py on FMU with --output OUT; returns (summary line, JSON summary)."""
    stem = str(out / name)
    r = subprocess.run([sys.executable, str(EXAMPLES / f"{name}.py"), fmu, "--output", stem, *map(str, args)],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, f"{name} failed:\n{r.stdout}\n{r.stderr}"
    lines = [ln for ln in r.stdout.splitlines() if ln.strip()]
    assert lines, f"{name} printed no summary"
    assert pathlib.Path(stem + ".png").stat().st_size > 10_000, f"{name} wrote no plot"
    return lines[-1], json.loads(pathlib.Path(stem + ".json").read_text())


def she_force(f_lin_x, f_lin_y, mu_n):
    """Shen-Hedrick-Elkins longitudinal force (docs/EQUATIONS.md §6: F = μN(u − u²/3 + u³/27)
    for u = |F_lin|/(μN) < 3, else μN, along the linear force)."""
    f_lin = math.hypot(f_lin_x, f_lin_y)
    u = f_lin / mu_n
    f = mu_n * (u - u * u / 3 + u ** 3 / 27) if u < 3 else mu_n
    return f_lin_x * f / f_lin


def two_axle_parameters():
    vehicles = {v["name"]: v for v in json.loads(railfmu("vehicles", "--json"))}
    return vehicles["wickens-two-axle"]


def test_traction_slip_control(export, tmp_path):
    """Low-μ section from 30 m: the controller holds the slip at its
    set-point, below the limit, and the torque it settles at is what the
    creep law gives at that slip plus the wheelset's spin-up torque
    Iy·(dV/dt)/r0, recomputed here from Table 7.1's f11, f22, f23."""
    fmu = export(NONLINEAR_TWO_AXLE)
    line, s = run_example("traction_slip_control", fmu, tmp_path, "--stop-time", 5)
    assert "max slip" in line
    assert s["max_slip"] < s["slip_limit"]
    assert s["max_slip_before_low_mu"] < s["slip_set"]  # on dry rail the controller stays out
    assert s["low_mu_samples"] > 1000
    assert s["equilibrium_slip"] == pytest.approx(s["slip_set"], rel=1e-3)  # integral action
    assert s["equilibrium_torque"] < 0.5 * s["torque_demand"]
    # Independent: SHE at the set-point slip with the centred wheelset's spin
    # creepage δ0/r0 (ξy = 0), N = (W/2)/cos δ0, and the vehicle's
    # acceleration 4·Fx/M (M from the axle loads).
    f11, f22, f23, r0, delta0, iy = 8.83e6, 8.06e6, 17.7e3, 0.45, 0.0493, 250.0
    normal = s["mass"] * G / 4 / math.cos(delta0)
    fx = she_force(f11 * s["slip_set"], f22 * 0.0 + f23 * delta0 / r0, s["mu_low"] * normal)
    accel = 4 * fx / s["mass"]
    assert s["equilibrium_torque"] == pytest.approx(2 * r0 * fx + iy * accel / r0, rel=2e-3)
    assert s["creep_law_torque"] == pytest.approx(2 * r0 * fx + iy * accel / r0, rel=2e-3)


def test_braking_wsp(export, tmp_path):
    """Braking over μ = 0.05: the slide stays below the WSP threshold, the
    brake torque settles where the creep law (plus the spin inertia) puts it,
    and the vehicle decelerates at nearly μ·g (the creep force saturates at
    μN; N = Q/cos δ0 and the spin creepage's share of the adhesion move it by
    less than 1 %)."""
    fmu = export(NONLINEAR_TWO_AXLE)
    line, s = run_example("braking_wsp", fmu, tmp_path, "--stop-time", 5)
    assert "max slide" in line
    assert s["max_slide"] < s["slide_limit"]
    assert s["low_mu_samples"] > 1000
    assert s["equilibrium_slide"] == pytest.approx(s["slide_set"], rel=1e-3)
    assert s["equilibrium_brake_torque"] == pytest.approx(s["creep_law_torque"], rel=2e-3)
    assert s["low_mu_deceleration"] == pytest.approx(s["mu_low"] * G, rel=1e-2)
    assert s["final_speed"] < 30.0


def test_active_steering(export, tmp_path):
    """At 95 m/s the passive two-axle vehicle is above its critical speed
    (84.9 m/s) and hunts, the actively yaw-damped one decays. Independent
    check: the same vehicle with passive yaw dampers c to the track (what the
    controller emulates) has its critical speed above 95 m/s."""
    fmu = export(NONLINEAR_TWO_AXLE)
    c = 1.0e5
    line, s = run_example("active_steering", fmu, tmp_path, "--stop-time", 3, "--yaw-damping", c)
    assert s["passive_stability_margin"] > 0
    assert s["passive_growth_rate"] > 0
    assert s["active_growth_rate"] < 0
    assert s["active_last_second_amplitude"] < 0.1 * s["offset"]
    assert s["passive_last_second_amplitude"] > s["offset"]

    passive = json.loads(railfmu("critical-speed", "wickens-two-axle", "--json"))["bifurcations"]
    assert min(b["speed"] for b in passive) < s["speed"]
    toml = railfmu("vehicles", "--show", "wickens-two-axle")
    for w in ("w1", "w2"):
        toml += f'\n[[element]]\nname = "yaw damper {w}-track"\nkind = "yaw"\na = "{w}"\nstiffness = 0\ndamping = {c}\n'
    damped_file = tmp_path / "two-axle-yaw-damped.toml"
    damped_file.write_text(toml)
    damped = json.loads(railfmu("critical-speed", damped_file, "--json", "--vmax", "300"))["bifurcations"]
    assert min(b["speed"] for b in damped) > s["speed"]
    # The passive oscillation runs at the frequency of the unstable pair.
    modes = json.loads(railfmu("eigen", "wickens-two-axle", "--speed", s["speed"], "--json"))["modes"]
    unstable = [abs(m["im"]) for m in modes if m["re"] > 0]
    assert min(unstable) * 0.99 < s["passive_angular_frequency"] < max(unstable) * 1.01


def test_curve_negotiation(export, tmp_path):
    """Left-hand curve R = 1200 m, cant 0.06 rad, 40 m/s (0.745 m/s² cant
    deficiency): the axles' lateral forces on the track add up to
    −M·(V²/R − g·φ) (quasi-static force balance), each axle pushes outwards
    (−y), the outer (right) wheel carries the positive Y/Q; displacements
    and yaw angles approach the steady-curving equilibrium `railfmu curving`
    solves for the same vehicle (Newton on the nonlinear equations, an
    independent path from the FMU's time integration)."""
    fmu = export(NONLINEAR_TWO_AXLE)
    line, s = run_example("curve_negotiation", fmu, tmp_path, "--stop-time", 8)
    a_cd = 40.0 ** 2 / 1200.0 - G * 0.06
    assert s["cant_deficiency"] == pytest.approx(a_cd)
    # Residual of the body's lateral mode (re −0.45 1/s at 40 m/s, `railfmu
    # eigen`) 6 s into the full curve: about 0.1 %.
    assert s["sum_Y"] == pytest.approx(-s["mass"] * a_cd, rel=5e-3)
    for w in s["wheelsets"]:
        assert w["sumY"] < 0
        assert w["outer_YQ"] > 0 > w["inner_YQ"]
        assert not w["flange_contact"]
        assert w["y"] < 0 and w["steady_y"] < 0
        # the last second's mean, 6 s into the full curve (residual ≈ 0.1 %, see above)
        assert w["y"] == pytest.approx(w["steady_y"], rel=1e-2), w
        assert w["psi"] == pytest.approx(w["steady_psi"], rel=2e-2, abs=1e-6), w


def test_curve_negotiation_is_mirror_symmetric(export, tmp_path):
    """The two-axle vehicle is symmetric left to right: a right-hand curve
    with the cant on the other rail gives the mirrored forces."""
    fmu = export(NONLINEAR_TWO_AXLE)
    _, left = run_example("curve_negotiation", fmu, tmp_path, "--stop-time", 3)
    _, right = run_example("curve_negotiation", fmu, tmp_path / "right", "--stop-time", 3,
                           "--radius", -1200, "--cant", -0.06)
    assert right["sum_Y"] == pytest.approx(-left["sum_Y"], rel=1e-6)
    for l, r in zip(left["wheelsets"], right["wheelsets"]):
        assert r["outer_YQ"] == pytest.approx(l["outer_YQ"], rel=1e-6)
        assert r["psi"] == pytest.approx(-l["psi"], rel=1e-6)


def test_parameter_sweep(export, tmp_path):
    """Speed × conicity on two processes: each case's growth rate has the
    sign that the CLI's critical speeds give for that conicity."""
    fmu = export("wickens-two-axle")
    lams = [0.1143, 0.2]
    line, s = run_example("parameter_sweep", fmu, tmp_path, "--stop-time", 2,
                          "--speeds", "50:100:3", "--conicities", f"{lams[0]}:{lams[1]}:2")
    assert s["cases"] == 6
    assert s["sign_agrees"] == s["sign_checked"] > 0
    for lam in lams:
        crossings = json.loads(railfmu("critical-speed", "wickens-two-axle", "--set", f"lambda={lam}",
                                       "--json"))["bifurcations"]
        for row in (r for r in s["rows"] if r["conicity"] == pytest.approx(lam)):
            below = [b for b in crossings if b["speed"] < row["speed"]]
            unstable = sum(1 if b["destabilising"] else -1 for b in below) > 0
            if any(abs(b["speed"] - row["speed"]) < 0.03 * row["speed"] for b in crossings):
                continue  # too close to a crossing for a 2 s fit
            assert (row["growth_rate"] > 0 or row["diverged"]) == unstable, row
    csv_rows = (tmp_path / "parameter_sweep.csv").read_text().splitlines()
    assert len(csv_rows) == 1 + 6


def test_ecos_system(export, tmp_path):
    """ecospy with a parameter set and a CSV writer: after the 2 mm track
    shift every coordinate settles on the new alignment (no ground
    connection); what is left decays at least as fast as the least damped
    eigenvalue (stability.margin) from the shift's 2 mm error."""
    fmu = export("wickens-two-axle")
    line, s = run_example("ecos_system", fmu, tmp_path, "--stop-time", 10, "--speed", 60)
    assert s["csv_rows"] == 10001
    assert "vehicle::wheelset[1].y[REAL]" in s["csv_columns"]
    margin = s["final"]["stability.margin"]
    assert margin < 0
    bound = s["alignment"] * math.exp(margin * (10.0 - 2.0))
    for name in ("wheelset[1].y", "wheelset[2].y", "body.y"):
        assert abs(s["final"][name] - s["alignment"]) < bound, name


def _host_binary():
    exe = ROOT / "target" / "release" / "examples" / "host"
    if not exe.exists():
        r = subprocess.run(["cargo", "build", "--release", "--example", "host"], cwd=ROOT,
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
    return exe


def test_rust_host_matches_fmpy(export):
    """examples/host.rs steps the FMU with 1 ms steps; its printed table
    agrees with fmpy's simulate_fmu of the same FMU and start values, and a
    diverging run ends on fmi2Discard with the FMU's log message."""
    fmu = export("wickens-two-axle")
    r = subprocess.run([str(_host_binary()), fmu, "--stop-time", "1", "--every", "0.5",
                        "--set", "V=40", "--set", "wheelset[1].y_start=0.003"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    header = lines[0].split()
    assert header[0] == "time" and "wheelset[1].y" in header
    table = {float(ln.split()[0]): [float(x) for x in ln.split()[1:]] for ln in lines[1:-1]}
    ref = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3, start_values={"V": 40.0, "wheelset[1].y_start": 0.003},
                       output=header[1:])
    for t, values in table.items():
        k = int(round(t / 1e-3))
        for name, v in zip(header[1:], values):
            # Both run the same binary with the same doStep arguments (t_k = k·h),
            # and the host prints round-trip numbers: bit-equal.
            assert v == ref[name][k], (t, name)
    assert lines[-1].startswith("wickens-two-axle: 1000 steps")

    r = subprocess.run([str(_host_binary()), fmu, "--stop-time", "5", "--set", "V=95"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "discarded (terminated = true)" in r.stdout
    assert "Discard" in r.stderr and "exceeds" in r.stderr

    r = subprocess.run([str(_host_binary()), fmu, "--output", "no.such"], capture_output=True, text=True)
    assert r.returncode != 0 and "no.such" in r.stderr
