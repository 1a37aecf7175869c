"""An FMU that runs its own track: the Manchester coach exported with
`railfmu export --track FILE` (a tangent, a transition and a canted left-hand
curve of R = 1000 m) and simulated by fmpy with only V set — no track input.

Independent check: on the steady curve the wheel–rail forces carry the
uncompensated centrifugal force of the whole vehicle, M·(V²/R − g·φ0), with
M the sum of the body's, the frames' and the wheelsets' masses (in the
steady state no body accelerates relative to the track, so the suspension
forces, internal to the vehicle, cancel). The model computes those forces
from creepages, contact angles and wheel loads, not from the masses, so
this holds only if the contact forces and the equations of motion agree:
for the linear model the creep forces of every wheel plus the normal
forces' lateral components −W·ε·y/l of each axle, for the nonlinear one
the axle forces ΣY (on the track, so −M·a). Tolerance 1e-5 (measured over the
last 5 s: 6e-8 linear, 1e-7 nonlinear). body.ay, the
output ÿ + V²κ − g·φ0, is checked against the same V²/R − g·φ0: in the
steady state that tests only the curve and cant terms of the output. On the
perfect tangent before the curve nothing drives the vehicle: 0."""
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

from conftest import ROOT, railfmu

PROFILES = ROOT / "data" / "profiles"
G = 9.81
V, RADIUS, CANT = 30.0, 1000.0, 0.04  # m/s, m, rad
TANGENT, TRANSITION = 100.0, 100.0  # m

TRACK = f"""
[[section]]
kind = "tangent"
length = {TANGENT}

[[section]]
kind = "transition"
length = {TRANSITION}

[[section]]
kind = "curve"
length = 2000.0
radius = {RADIUS}
cant = {CANT}
"""


@pytest.fixture(scope="module")
def track_file(tmp_path_factory):
    p = tmp_path_factory.mktemp("track with space") / "curve.toml"
    p.write_text(TRACK)
    return p


@pytest.mark.parametrize("model", ["linear", "nonlinear S1002/UIC60"])
def test_the_fmu_runs_its_embedded_curve(export, track_file, model):
    extra = [] if model == "linear" else ["--wheel", PROFILES / "MBench_S1002_v3.prw", "--rail", PROFILES / "MBench_UIC60_v3.prr"]
    fmu = export("manchester-coach", "--track", track_file, *extra)
    # The track is in the FMU, and fmpy sees the usual track inputs (which add to it).
    with zipfile.ZipFile(fmu) as z:
        assert "[[track.section]]" in z.read("resources/vehicle.toml").decode()
    names = {v.name: v for v in read_model_description(fmu).modelVariables}
    assert names["track.curvature"].causality == "input" and names["body.ay"].causality == "output"
    t_end = 25.0  # 750 m: the whole coach is on the curve after about 225 m (7.5 s)
    per_wheel = [f"wheelset[{k}].{side}.Fy" for k in range(1, 5) for side in ("left", "right")]
    per_axle = [f"wheelset[{k}].{'sumY' if model != 'linear' else 'y'}" for k in range(1, 5)]
    res = simulate_fmu(fmu, stop_time=t_end, output_interval=0.05, start_values={"V": V},
                       output=["body.ay", "wheelset[1].y", *per_wheel, *per_axle])
    t, ay = res["time"], res["body.ay"]
    s = V * t  # distance of the leading wheelset
    # the tangent: the leading wheelset has not reached the transition
    on_tangent = s < TANGENT - 5.0
    assert on_tangent.sum() > 10
    assert np.abs(ay[on_tangent]).max() < 1e-9, np.abs(ay[on_tangent]).max()
    # the steady curve: the last 5 s (600–750 m)
    expected = V ** 2 / RADIUS - G * CANT  # 0.5076 m/s²
    steady = t >= t_end - 5.0
    assert np.abs(ay[steady] - expected).max() < 0.02 * expected, (ay[steady].min(), ay[steady].max(), expected)
    # The whole vehicle's lateral balance (see the module docstring).
    start = {v.name: float(v.start) for v in read_model_description(fmu).modelVariables
             if v.name in ("mb", "mf", "m", "epsilon", "l")}
    mass = start["mb"] + 2 * start["mf"] + 4 * start["m"]
    # W is a calculatedParameter (no start value): the file's formula
    # W = (mb + 2 mf + 4 m)·g/4, the four axles sharing the whole weight.
    start["W"] = mass * G / 4
    if model == "linear":
        contact = sum(res[n][steady] for n in per_wheel)
        contact -= sum(start["W"] * start["epsilon"] / start["l"] * res[n][steady] for n in per_axle)
    else:
        contact = -sum(res[n][steady] for n in per_axle)
    err = np.abs(contact / (mass * expected) - 1.0).max()
    print(f"{model}: lateral contact force {contact.min():.1f}..{contact.max():.1f} N, M·a = {mass * expected:.1f} N, "
          f"worst {err:.2e} relative")
    assert err < 1e-5, (contact.min(), contact.max(), mass * expected)
    # the wheelsets move outwards (−y on a left-hand curve with cant deficiency)
    assert res["wheelset[1].y"][-1] < 0.0


def test_inspect_describes_the_embedded_track(export, track_file):
    fmu = export("manchester-coach", "--track", track_file)
    out = railfmu("inspect", fmu)
    assert "track        3 sections over 2200 m, curve radius 1000 m, perfect alignment" in out, out
    assert "none failed" in out
