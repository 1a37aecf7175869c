"""The user story of issue #5: an S1002/UIC60 bogie vehicle (the Manchester
coach, nonlinear model, profiles from data/profiles) exported as an
FMU, run through a curve and over an irregular track from fmpy, and its
nonlinear critical speed found with one command.

Independent check: on a steady curve the axle forces ΣY, which the model
computes from creepages, contact angles and wheel loads, add up to the
uncompensated centrifugal force of the whole vehicle, −M·(V²/R − g·φ0), with
M the masses of body, frames and wheelsets (in the steady state nothing
accelerates relative to the track, and the suspension forces are internal),
to 2e-3 over the last 2 s (measured 5.1e-4: 6 s after the ramp the bogies
still settle). body.ay (the output ÿ + V²κ − g·φ0) is compared with the same
V²/R − g·φ0: in the steady state that checks its curve and cant terms only."""
import json
import pathlib

import numpy as np
from fmpy import simulate_fmu

from conftest import ROOT, railfmu

PROFILES = ROOT / "data" / "profiles"
WHEEL = PROFILES / "MBench_S1002_v3.prw"
RAIL = PROFILES / "MBench_UIC60_v3.prr"
G = 9.81


def coach(export):
    return export("manchester-coach", "--wheel", WHEEL, "--rail", RAIL)


def test_coach_runs_a_curve_with_cant_deficiency(export):
    fmu = coach(export)
    v, radius, cant, t_end = 30.0, 1000.0, 0.04, 8.0
    # curvature and cant ramp in over 2 s (60 m), then constant
    t = np.linspace(0.0, t_end, 801)
    ramp = np.clip(t / 2.0, 0.0, 1.0)
    signals = np.array(list(zip(t, ramp / radius, ramp * cant)),
                       dtype=[("time", float), ("track.curvature", float), ("track.cant", float)])
    out = ["body.ay", "wheelset[1].sumY", "wheelset[2].sumY", "wheelset[3].sumY", "wheelset[4].sumY",
           "wheelset[1].left.YQ", "wheelset[1].right.YQ", "wheelset[1].psi"]
    res = simulate_fmu(fmu, stop_time=t_end, output_interval=0.01, input=signals,
                       start_values={"V": v}, output=out)
    expected = v * v / radius - G * cant  # uncompensated lateral acceleration
    ay = res["body.ay"][-1]
    assert abs(ay - expected) < 0.02 * abs(expected), (ay, expected)
    # The four axles press the track outwards (−y on this left curve) with
    # the uncompensated centrifugal force of the whole vehicle: body 32 t,
    # two frames 2.615 t, four wheelsets 1.813 t (the coach's data).
    mass = 32000 + 2 * 2615 + 4 * 1813
    steady = res["time"] >= t_end - 2.0
    sum_y = sum(res[f"wheelset[{k}].sumY"][steady] for k in range(1, 5))
    err = np.abs(sum_y / (-mass * expected) - 1.0).max()
    print(f"ΣY {sum_y.min():.1f}..{sum_y.max():.1f} N, −M·a = {-mass * expected:.1f} N, worst {err:.2e} relative")
    assert err < 2e-3, (sum_y.min(), sum_y.max(), -mass * expected)
    yq = max(abs(res["wheelset[1].left.YQ"]).max(), abs(res["wheelset[1].right.YQ"]).max())
    assert yq < 0.8, yq  # far from Nadal's limit on a gentle curve


def test_coach_runs_over_an_irregular_track(export):
    fmu = coach(export)
    v, t_end = 50.0, 3.0
    rng = np.random.default_rng(7)
    t = np.linspace(0.0, t_end, 3001)
    s = v * t
    y0 = np.zeros_like(s)
    # a band of alignment wavelengths 10–60 m, 1 mm in all
    for lam in np.linspace(10.0, 60.0, 12):
        y0 += 1e-3 / 12 * np.sin(2 * np.pi * s / lam + rng.uniform(0, 2 * np.pi))
    signals = np.array(list(zip(t, y0)), dtype=[("time", float), ("track.y0", float)])
    res = simulate_fmu(fmu, stop_time=t_end, output_interval=1e-3, input=signals,
                       start_values={"V": v}, output=["wheelset[1].y", "wheelset[4].y", "wheelset[1].left.utilisation"])
    y1 = res["wheelset[1].y"]
    assert np.isfinite(y1).all()
    assert 1e-4 < abs(y1).max() < 5e-3, abs(y1).max()  # follows the track, no flanging
    # the trailing wheelset meets the same alignment later: it moves too
    assert abs(res["wheelset[4].y"]).max() > 1e-4


def test_nonlinear_critical_speed_with_one_command():
    out = railfmu("hunting", "manchester-coach", "--wheel", WHEEL, "--rail", RAIL,
                  "--from", "48", "--to", "64", "--step", "8", "--pattern", "leading", "--json")
    d = json.loads(out)
    vb, vnc = d["linear_critical_speed"], d["nonlinear_critical_speed"]
    # Regression value: 55.1 m/s measured with a 4 m/s continuation from 120 m/s over every
    # pattern (one branch); the profile model linearised about its equilibrium gives V_B 84.8 m/s.
    assert vnc is not None and 30.0 < vnc < vb, (vnc, vb)
    assert abs(vnc - 55.1) < 1.0, vnc
    assert abs(vb - 84.8) < 0.1, vb
    crit = d["branches"][d["critical_branch"] - 1]
    assert crit["hunting"], crit
    # a cycle exists at every speed of the grid above the fold, none below it
    alive = [p for p in crit["points"] if p["outcome"] == "settled"]
    assert alive and min(p["speed"] for p in alive) >= vnc - 1.0, crit["points"]
    top = max(crit["points"], key=lambda p: p["speed"])
    assert top["speed"] == 64.0 and 1e-3 < top["amplitude"] < 12e-3, top  # measured 1.85 mm
