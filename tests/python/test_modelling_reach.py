"""Issue 12, point 6 in fmpy: the start rates are parameters of the exported
FMU (causality parameter, unit m/s or rad/s) that give the free response
that initial slope, and `railfmu simulate --ramp` gives the history of the
FMU whose input V fmpy drives with the same ramp."""
import shutil

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import railfmu


def _slave(fmu, name):
    md = read_model_description(fmu)
    unzip = extract(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    return s, md, unzip


def test_rate_start_parameters_and_initial_slope(export):
    fmu = export("wickens-two-axle")
    s, md, unzip = _slave(fmu, "rate start")
    var = {v.name: v for v in md.modelVariables}
    units = {u.name for u in md.unitDefinitions}
    for name, unit in [("wheelset[1].y_rate_start", "m/s"), ("wheelset[2].psi_rate_start", "rad/s"),
                       ("body.phi_rate_start", "rad/s")]:
        v = var[name]
        assert (v.causality, v.variability, v.unit, float(v.start)) == ("parameter", "fixed", unit, 0.0), name
        assert unit in units
    rates = {"wheelset[1].y": 0.01, "wheelset[2].psi": -0.004, "body.phi": 0.002}
    h = 1e-5
    try:
        s.instantiate()
        s.setupExperiment(tolerance=1e-10, startTime=0.0)
        s.setReal([var[c + "_rate_start"].valueReference for c in rates], list(rates.values()))
        s.enterInitializationMode()
        s.exitInitializationMode()
        outs = [var[c].valueReference for c in rates]
        y = [s.getReal(outs)]
        for k in range(2):
            s.doStep(k * h, h)
            y.append(s.getReal(outs))
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(unzip, ignore_errors=True)
    y = np.array(y)
    # Three-point one-sided difference, error h^2*y'''/3 (about 7e-6 of the
    # rate here, see tests/modelling_reach.rs); tolerance 1e-4 of the rate.
    slope = (-3 * y[0] + 4 * y[1] - y[2]) / (2 * h)
    for j, (c, r) in enumerate(rates.items()):
        assert abs(slope[j] - r) < 1e-4 * abs(r), (c, slope[j], r)


def test_simulate_ramp_equals_fmpy_driving_v(export, tmp_path):
    h, n = 2e-3, 150
    out = tmp_path / "ramp.csv"
    railfmu("simulate", "wickens-two-axle", "--speed", "20", "--ramp", "25", "--stop-time", str(n * h),
            "--step", str(h), "--start", "wheelset[1].y_start=0.002", "-o", out)
    cli = np.genfromtxt(out, delimiter=",", names=True, deletechars="")
    fmu = export("wickens-two-axle")
    s, md, unzip = _slave(fmu, "ramp")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    names = ["wheelset[1].y", "wheelset[2].psi", "body.y"]
    rows = []
    try:
        s.instantiate()
        s.setupExperiment(tolerance=1e-6, startTime=0.0)
        s.setReal([vr["V"], vr["wheelset[1].y_start"]], [20.0, 0.002])
        s.enterInitializationMode()
        s.exitInitializationMode()
        rows.append(s.getReal([vr[c] for c in names]))
        t = 0.0
        for k in range(n):
            s.doStep(t, h)
            t += h
            s.setReal([vr["V"]], [20.0 + 25.0 * ((k + 1) * h)])
            rows.append(s.getReal([vr[c] for c in names]))
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(unzip, ignore_errors=True)
    rows = np.array(rows)
    assert len(cli) == n + 1
    np.testing.assert_allclose(cli["V"], 20.0 + 25.0 * h * np.arange(n + 1), rtol=1e-12)
    for j, c in enumerate(names):
        np.testing.assert_allclose(cli[c], rows[:, j], rtol=1e-12, atol=1e-18, err_msg=c)
