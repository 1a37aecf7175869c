"""Hostile inputs through fmpy: a vehicle.toml nested 30 000 levels deep in an
FMU used to overflow the stack in fmi2Instantiate and kill fmpy's process
(SIGSEGV); speeds such as 1e300 used to be taken with fmi2OK and give NaN
outputs. fmpy must now see a refusal it can report, and live on."""
import math
import shutil
import zipfile

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave


def slave(path, name="bounds"):
    md = read_model_description(path)
    unzipdir = extract(path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    return md, unzipdir, s


def test_deeply_nested_vehicle_is_refused_and_fmpy_lives(export, tmp_path):
    good = export("wickens-wheelset")
    bad = tmp_path / "deep.fmu"
    deep = "(" * 30000 + "1" + ")" * 30000
    with zipfile.ZipFile(good) as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "resources/vehicle.toml":
                data = data.replace(b"[parameters.I]", f'[parameters.deep]\nvalue = "{deep}"\n\n[parameters.I]'.encode())
                assert b"[parameters.deep]" in data
            zout.writestr(item, data)
    md, unzipdir, s = slave(str(bad))
    with pytest.raises(Exception):
        s.instantiate(loggingOn=True)
    shutil.rmtree(unzipdir, ignore_errors=True)
    # The process lives: the good FMU still runs, with finite outputs.
    r = simulate_fmu(good, stop_time=0.1, output_interval=0.01, start_values={"wheelset[1].y_start": 0.002})
    assert all(math.isfinite(v) for v in r["wheelset[1].y"])


def test_speeds_outside_the_range_are_refused(export):
    path = export("wickens-wheelset")
    md, unzipdir, s = slave(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    v = next(x for x in md.modelVariables if x.name == "V")
    # The range is declared in modelDescription.xml.
    assert (float(v.min), float(v.max)) == (0.1, 500.0)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    for bad in (1e300, 5e-324, 1e-300):
        with pytest.raises(Exception, match="fmi2SetReal"):
            s.setReal([vr["V"]], [bad])
        s.reset()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
    s.setReal([vr["V"]], [40.0])
    for k in range(10):
        s.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    out = s.getReal([vr["wheelset[1].y"], vr["wheelset[1].left.Fx"]])
    assert all(math.isfinite(x) for x in out)
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzipdir, ignore_errors=True)
