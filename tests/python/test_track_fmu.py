"""An FMU that runs its own track: the Manchester coach exported with
`railfmu export --track FILE` (a tangent, a transition and a canted left-hand
curve of R = 1000 m) and simulated by fmpy with only V set — no track input.

Independent check: on the steady curve the car body's lateral acceleration
in the track plane is the uncompensated acceleration V²/R − g·φ0 (in the
steady state the body does not accelerate relative to the track, so the
suspension carries exactly the uncompensated centrifugal force; the same
balance as in test_nonlinear_coach.py, there with the curve given as inputs).
On the perfect tangent before the curve nothing drives the vehicle: 0."""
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
    res = simulate_fmu(fmu, stop_time=t_end, output_interval=0.05, start_values={"V": V},
                       output=["body.ay", "wheelset[1].y"])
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
    # the wheelsets move outwards (−y on a left-hand curve with cant deficiency)
    assert res["wheelset[1].y"][-1] < 0.0


def test_inspect_describes_the_embedded_track(export, track_file):
    fmu = export("manchester-coach", "--track", track_file)
    out = railfmu("inspect", fmu)
    assert "track        3 sections over 2200 m, curve radius 1000 m, perfect alignment" in out, out
    assert "none failed" in out
