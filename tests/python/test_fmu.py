"""The exported FMUs in fmpy and ecospy: validation, inputs, FMU state,
parallel instances, and the free response against the eigenvalues."""
import json
import shutil

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import builtin_vehicles, railfmu


@pytest.mark.parametrize("vehicle", builtin_vehicles())
def test_every_builtin_vehicle_validates(export, vehicle):
    assert validate_fmu(export(vehicle)) == []


def test_track_alignment_input_moves_the_vehicle(export):
    """A constant lateral alignment of 2 mm, applied from t = 0.5 s: the vehicle
    has no connection to the ground, so at rest every wheelset follows the
    track and sits at y = 2 mm (rigid translation costs no force)."""
    fmu = export("wickens-three-axle")
    t = np.array([0.0, 0.5, 0.5, 20.0])
    y0 = np.array([0.0, 0.0, 0.002, 0.002])
    signal = np.array(list(zip(t, y0)), dtype=[("time", np.float64), ("track.y0", np.float64)])
    res = simulate_fmu(fmu, stop_time=20.0, output_interval=0.01, input=signal,
                       start_values={"V": 20.0},
                       output=["wheelset[1].y", "wheelset[2].y", "wheelset[3].y", "body.y"])
    before = res[res["time"] <= 0.5]
    assert np.all(before["wheelset[1].y"] == 0.0)
    for name in ["wheelset[1].y", "wheelset[2].y", "wheelset[3].y", "body.y"]:
        assert res[name][-1] == pytest.approx(0.002, rel=1e-3), name
    # The trailing wheelset (16.5 m behind) meets the step 16.5/20 s later.
    late = res[(res["time"] > 0.52) & (res["time"] < 0.5 + 16.5 / 20.0 - 0.02)]
    assert np.abs(late["wheelset[3].y"]).max() < 0.5 * np.abs(late["wheelset[1].y"]).max()


def _slave(fmu, name):
    md = read_model_description(fmu)
    unzip = extract(fmu)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, unzip


def test_fmu_state_round_trip_is_bit_exact(export):
    fmu = export("wickens-three-axle")
    s, vr, unzip = _slave(fmu, "state")
    try:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setReal([vr["wheelset[1].y_start"], vr["V"]], [0.004, 40.0])
        s.enterInitializationMode()
        s.exitInitializationMode()
        outs = [vr[n] for n in ["wheelset[1].y", "wheelset[2].psi", "body.y", "wheelset[1].left.Fy"]]
        h, t = 1e-3, 0.0
        for _ in range(300):
            s.doStep(t, h)
            t += h
        state = s.getFMUstate()
        blob = s.serializeFMUstate(state)
        ref = []
        for k in range(500):
            s.setReal([vr["track.y0"]], [1e-3 * np.sin(0.01 * k)])
            s.doStep(t + k * h, h)
            ref.append(s.getReal(outs))
        s.setFMUstate(state)
        again = []
        for k in range(500):
            s.setReal([vr["track.y0"]], [1e-3 * np.sin(0.01 * k)])
            s.doStep(t + k * h, h)
            again.append(s.getReal(outs))
        assert again == ref  # bit for bit
        restored = s.deSerializeFMUstate(blob)
        s.setFMUstate(restored)
        third = []
        for k in range(500):
            s.setReal([vr["track.y0"]], [1e-3 * np.sin(0.01 * k)])
            s.doStep(t + k * h, h)
            third.append(s.getReal(outs))
        assert third == ref
        s.freeFMUstate(state)
        s.freeFMUstate(restored)
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(unzip, ignore_errors=True)


def _start(fmu, name, kyd):
    s, vr, unzip = _slave(fmu, name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["kyd"], vr["wheelset[1].y_start"]], [kyd, 0.003])
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, vr, unzip


def _finish(s, unzip):
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzip, ignore_errors=True)


def test_two_instances_side_by_side(export):
    """Two instances of one FMU, stepped in turn with different parameters,
    do not interfere: each gives bit for bit what the same calls give alone."""
    fmu = export("wickens-three-axle")
    h, n = 1e-3, 1000
    kyds = [0.7e6, 0.1e6]

    alone = []
    for kyd in kyds:
        s, vr, unzip = _start(fmu, f"alone{kyd}", kyd)
        for k in range(n):
            s.doStep(k * h, h)
        alone.append(s.getReal([vr["wheelset[1].y"]])[0])
        _finish(s, unzip)

    pair = [_start(fmu, f"pair{kyd}", kyd) for kyd in kyds]
    try:
        for k in range(n):
            for s, _, _ in pair:
                s.doStep(k * h, h)
        together = [s.getReal([vr["wheelset[1].y"]])[0] for s, vr, _ in pair]
    finally:
        for s, _, unzip in pair:
            _finish(s, unzip)
    assert together[0] != together[1]
    assert together == alone


def test_free_response_decays_like_least_damped_eigenvalue(export):
    """The exported three-axle vehicle (kt = kyd = 0.1 MN/m, V = 45 m/s) released
    from a 3 mm offset: after the fast modes have died out, wheelset 1 oscillates
    with the frequency and decay rate of the least-damped eigenvalue printed by
    `railfmu eigen` for the same vehicle."""
    sets = ["--set", "kt=0.1e6", "--set", "kyd=0.1e6"]
    fmu = export("wickens-three-axle", *sets)
    modes = json.loads(railfmu("eigen", "wickens-three-axle", "--speed", "45", "--json", *sets))["modes"]
    lam = max(modes, key=lambda m: m["re"])
    res = simulate_fmu(fmu, stop_time=10.0, output_interval=1e-3, relative_tolerance=1e-9,
                       start_values={"V": 45.0, "wheelset[1].y_start": 0.003}, output=["wheelset[1].y"])
    t, y = res["time"], res["wheelset[1].y"]
    keep = t >= 2.0
    t, y = t[keep], y[keep]
    crossings = [t[i - 1] - y[i - 1] * (t[i] - t[i - 1]) / (y[i] - y[i - 1])
                 for i in range(1, len(y)) if y[i - 1] < 0 <= y[i]]
    omega = 2 * np.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])
    peaks = [(t[i], abs(y[i])) for i in range(1, len(y) - 1) if abs(y[i - 1]) < abs(y[i]) >= abs(y[i + 1])]
    pt, pa = np.array(peaks).T
    sigma = np.polyfit(pt, np.log(pa), 1)[0]
    assert omega == pytest.approx(abs(lam["im"]), rel=2e-3)
    assert sigma == pytest.approx(lam["re"], rel=1e-2)


def test_ecospy_runs_the_fmu(export, tmp_path):
    """The same FMU inside an ecospy simulation structure with a parameter set
    and a CSV writer (ecospy steps instances in its own threads)."""
    from ecospy import EcosSimulation, EcosSimulationStructure

    fmu = export("wickens-three-axle")
    csv = tmp_path / "ecos.csv"
    with EcosSimulationStructure() as ss:
        ss.add_model("vehicle", fmu)
        ss.add_parameter_set("initial", {"vehicle::wheelset[1].y_start": 0.003, "vehicle::V": 30.0})
        with EcosSimulation(structure=ss, step_size=1e-3) as sim:
            sim.add_csv_writer(str(csv))
            sim.init(parameter_set="initial")
            sim.step_until(2.0)
            y = sim.get_real("vehicle::wheelset[1].y")
            sim.terminate()
    reference = simulate_fmu(fmu, stop_time=2.0, output_interval=1e-3,
                             start_values={"wheelset[1].y_start": 0.003, "V": 30.0}, output=["wheelset[1].y"])
    assert y == pytest.approx(reference["wheelset[1].y"][-1], rel=1e-9, abs=1e-15)
    header = csv.read_text().splitlines()[0]
    assert "wheelset[1].y" in header


def test_nonlinear_fmu_runs_a_curve(export):
    """The nonlinear three-axle vehicle (coned geometry, Shen-Hedrick-Elkins
    creep) as an FMU: validates, and on a constant curve with cant deficiency
    the lateral wheel forces point outwards and stay below Nadal's limit."""
    from conftest import ROOT
    fmu = export(str(ROOT / "examples" / "vehicles" / "three-axle-nonlinear.toml"))
    assert validate_fmu(fmu) == []
    t = np.array([0.0, 0.5, 3.0])
    kappa = np.array([0.0, 1 / 600.0, 1 / 600.0])
    signal = np.array(list(zip(t, kappa)), dtype=[("time", np.float64), ("track.curvature", np.float64)])
    res = simulate_fmu(fmu, stop_time=3.0, output_interval=1e-3, input=signal, start_values={"V": 20.0},
                       output=["wheelset[1].y", "wheelset[1].right.YQ", "wheelset[1].right.nadal_margin",
                               "wheelset[1].sumY", "wheelset[1].omega"])
    end = res[-1]
    # Left-hand curve (κ > 0) with 0.67 m/s² cant deficiency: the wheelset
    # moves outwards (−y) and the outer (right) wheel pushes its rail outwards.
    assert end["wheelset[1].y"] < 0
    assert end["wheelset[1].sumY"] < 0
    assert 0 < end["wheelset[1].right.nadal_margin"]
    assert np.all(np.isfinite(res["wheelset[1].right.YQ"]))


def _flange_setup(fmu):
    """The six flange flags, the contact angles in the same order, and the
    geometry of the independent check: with the coned geometry a wheel is in
    flange contact when σ(y − y0) > flange_clearance (σ = +1 left, −1
    right), and δ = δ0 + σε(y − y0)/l, so σ(y − y0) = (δ − δ0)l/ε."""
    import tomllib
    import zipfile
    md = read_model_description(fmu)
    with zipfile.ZipFile(fmu) as z:
        vehicle = tomllib.loads(z.read("resources/vehicle.toml").decode())
    start = {v.name: v.start for v in md.modelVariables}
    geometry = {
        "clearance": vehicle["contact"]["flange_clearance"],
        "delta0": float(start["delta0"]),
        "epsilon": float(start["epsilon"]),
        "l": float(start["l"]),
    }
    wheels = [f"wheelset[{k}].{side}" for k in (1, 2, 3) for side in ("left", "right")]
    return md, wheels, geometry


def _check_flags_against_geometry(flags, deltas, g):
    towards_rail = (np.asarray(deltas) - g["delta0"]) * g["l"] / g["epsilon"]
    decided = np.abs(towards_rail - g["clearance"]) > 1e-12
    assert np.array_equal(np.asarray(flags)[decided], (towards_rail > g["clearance"])[decided])


def test_nonlinear_flange_flags_are_booleans(export):
    """`export --nonlinear`: the flange flags are Boolean outputs (discrete),
    the FMU validates, and fmpy records them as booleans. On a straight track
    no wheel flanges; after a 10 mm alignment step (3 mm beyond the 7 mm
    clearance) the leading wheelset's right wheel, and only it, is in flange
    contact; at every output point every flag agrees with its contact angle
    and the leader's with y − y0."""
    fmu = export("wickens-three-axle", "--nonlinear")
    assert validate_fmu(fmu) == []
    md, wheels, g = _flange_setup(fmu)
    by_name = {v.name: v for v in md.modelVariables}
    assert [v.name for v in md.modelVariables if v.type == "Boolean"] == [w + ".flange" for w in wheels]
    for w in wheels:
        v = by_name[w + ".flange"]
        assert (v.causality, v.variability, v.initial, v.start) == ("output", "discrete", "calculated", None)
    assert {o.variable.name for o in md.outputs} >= {w + ".flange" for w in wheels}

    t_step, step = 0.1, 0.010
    signal = np.array([(0.0, 0.0), (t_step, 0.0), (t_step, step), (0.5, step)],
                      dtype=[("time", np.float64), ("track.y0", np.float64)])
    flags = [w + ".flange" for w in wheels]
    deltas = [w + ".delta" for w in wheels]
    res = simulate_fmu(fmu, stop_time=0.5, output_interval=1e-3, input=signal, start_values={"V": 30.0},
                       output=flags + deltas + ["wheelset[1].y", "track.y0"])
    assert all(res[f].dtype == np.bool_ for f in flags)
    f = np.column_stack([res[n] for n in flags])
    d = np.column_stack([res[n] for n in deltas])
    _check_flags_against_geometry(f, d, g)
    rel = res["wheelset[1].y"] - res["track.y0"]
    for j, sigma in enumerate((1.0, -1.0)):
        towards = sigma * rel
        decided = np.abs(towards - g["clearance"]) > 1e-12
        assert np.array_equal(f[decided, j], (towards > g["clearance"])[decided])
    assert not f[res["track.y0"] == 0.0].any(), "straight track before the step: no flange contact"
    first = np.argmax(res["track.y0"] == step)
    assert f[first].tolist() == [False, True, False, False, False, False]


def test_nonlinear_flange_flags_survive_the_fmu_state(export):
    """In flange contact: the flags saved with fmi2GetFMUstate (and through
    serialisation) are the flags read after restoring, once the live
    wheelset has left the flange."""
    fmu = export("wickens-three-axle", "--nonlinear")
    md, wheels, g = _flange_setup(fmu)
    s, vr, unzip = _slave(fmu, "flange-state")
    flags = [vr[w + ".flange"] for w in wheels]
    deltas = [vr[w + ".delta"] for w in wheels]
    try:
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.setReal([vr["V"]], [30.0])
        s.enterInitializationMode()
        s.exitInitializationMode()
        h, t = 1e-3, 0.0
        for _ in range(50):
            s.doStep(t, h)
            t += h
        s.setReal([vr["track.y0"]], [0.010])
        s.doStep(t, h)
        t += h
        saved = s.getBoolean(flags)
        assert saved == [False, True, False, False, False, False]
        _check_flags_against_geometry(saved, s.getReal(deltas), g)
        state = s.getFMUstate()
        blob = s.serializeFMUstate(state)
        for _ in range(500):
            if not s.getBoolean(flags)[1]:
                break
            s.doStep(t, h)
            t += h
        assert s.getBoolean(flags) != saved
        s.setFMUstate(state)
        assert s.getBoolean(flags) == saved
        restored = s.deSerializeFMUstate(blob)
        s.setFMUstate(restored)
        assert s.getBoolean(flags) == saved
        s.freeFMUstate(state)
        s.freeFMUstate(restored)
        s.terminate()
    finally:
        s.freeInstance()
        shutil.rmtree(unzip, ignore_errors=True)


def test_nonlinear_flange_flags_in_a_tight_curve(export):
    """Left-hand curve R = 150 m at 10 m/s without cant: pure rolling would
    need y = −r0·l·κ/λ = −19.6 mm, beyond the flangeway, so every wheelset
    runs against its outer (right) flange and no inner wheel flanges."""
    fmu = export("wickens-three-axle", "--nonlinear")
    md, wheels, g = _flange_setup(fmu)
    flags = [w + ".flange" for w in wheels]
    deltas = [w + ".delta" for w in wheels]
    signal = np.array([(0.0, 1 / 150.0), (4.0, 1 / 150.0)], dtype=[("time", np.float64), ("track.curvature", np.float64)])
    res = simulate_fmu(fmu, stop_time=4.0, output_interval=1e-2, input=signal, start_values={"V": 10.0},
                       output=flags + deltas)
    f = np.column_stack([res[n] for n in flags])
    _check_flags_against_geometry(f, np.column_stack([res[n] for n in deltas]), g)
    assert f[-1].tolist() == [False, True, False, True, False, True]
    assert not f[res["time"] > 2.0][:, [0, 2, 4]].any()


def test_rust_host_reads_the_flange_flags(export):
    """examples/host.rs prints a Boolean output (read with fmi2GetBoolean) as
    0/1; in a tight curve its columns equal fmpy's record of the same run, the
    Reals bit for bit: both load the same binary and make the same calls (the
    host steps from t_k = k·h by t_{k+1} − t_k as fmpy's simulateCS does, and
    prints round-trip numbers). The curvature is a start value on both sides:
    an fmpy input signal would be re-set every step as w0·κ + w1·κ, which
    need not be κ to the last bit."""
    import subprocess
    from conftest import ROOT
    exe = ROOT / "target" / "release" / "examples" / "host"
    if not exe.exists():
        pytest.fail(f"{exe} is missing: run `cargo build --release --example host` first")
    fmu = export("wickens-three-axle", "--nonlinear")
    names = ["wheelset[1].y", "wheelset[1].left.flange", "wheelset[1].right.flange"]
    kappa = 1 / 150.0
    args = [str(exe), fmu, "--stop-time", "1", "--every", "0.05", "--set", "V=10", "--set", f"track.curvature={kappa!r}"]
    r = subprocess.run(args + [a for n in names for a in ("--output", n)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].split() == ["time", *names]
    table = {float(ln.split()[0]): ln.split()[1:] for ln in lines[1:-1]}
    ref = simulate_fmu(fmu, stop_time=1.0, output_interval=1e-3,
                       start_values={"V": 10.0, "wheelset[1].y_start": 0.003, "track.curvature": kappa}, output=names)
    assert len(ref) == 1001 and len(table) == 21
    seen = set()
    for t, cells in table.items():
        k = int(round(t / 1e-3))
        assert ref["time"][k] == pytest.approx(t, abs=1e-9)
        assert float(cells[0]) == ref["wheelset[1].y"][k], (t, cells[0], repr(ref["wheelset[1].y"][k]))
        for name, cell in zip(names[1:], cells[1:]):
            assert cell in ("0", "1") and (cell == "1") == bool(ref[name][k]), (t, name)
            seen.add((name, cell))
    assert ("wheelset[1].right.flange", "1") in seen and ("wheelset[1].right.flange", "0") in seen
