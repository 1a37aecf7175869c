"""Curve entry with cant deficiency: Y/Q and angle of attack of a nonlinear vehicle FMU.

    .venv/bin/python examples/curve_negotiation.py [FMU] [--stop-time 8]
        [--output out/curve_negotiation] [--speed 40] [--radius 1200] [--cant 0.06]

``fmpy.simulate_fmu`` runs the FMU (without FMU argument:
``examples/vehicles/two-axle-nonlinear.toml`` exported with the release CLI)
along ``--tangent`` m of straight track, a ``--transition`` m long linear
transition in which curvature (input ``track.curvature``, 1/m, positive to
the left) and cant (input ``track.cant``, rad, positive raising the right
rail, the outer one of a left curve) ramp up together, and the full curve.
The inputs are a table of (time, value) rows that fmpy interpolates linearly
between the communication points; the FMU samples them at the start of each
step and delays the curvature and cant by each wheelset's distance behind the
leading one.

The steady values (mean of the last second) are compared with quasi-static
reasoning: the rails must supply the vehicle's unbalanced centripetal force,
so the lateral forces of all axles on the track add up to
``sum(sumY) = -M·(V²/R - g·φ)`` (``M = sum(Q)/g``; minus: outwards on a left
curve); the outer (right) wheel carries the larger Y/Q. When the CLI is
available the script also gives the steady-curving equilibrium of the same
vehicle (``railfmu curving`` on the FMU's ``resources/vehicle.toml``, which
solves the nonlinear model's equations with zero rates), which the run
approaches once the full curve is reached.

The ``wheelset[i].psi`` outputs are the yaw angles from the local radial
direction of the track (radial: 0); the angle of attack of a wheelset to
the rail, positive with the front towards the outer rail of a left curve, is
``-psi``. Writes OUTPUT.png and OUTPUT.json and prints a one-line summary.
"""
import argparse
import json
import pathlib
import subprocess
import sys
import tempfile
import zipfile

import numpy as np
from fmpy import read_model_description, simulate_fmu
from railfmu_common import CLI, G, default_fmu


def steady_curving(fmu, radius, cant, speed):
    """`railfmu curving` of the vehicle inside the FMU, or None without the CLI."""
    if not CLI.exists():
        return None
    with tempfile.TemporaryDirectory() as d, zipfile.ZipFile(fmu) as z:
        # the whole of resources/: the description names its contact tables there
        for name in z.namelist():
            if name.startswith("resources/") and not name.endswith("/") and ".." not in name:
                out = pathlib.Path(d) / name[len("resources/"):]
                out.parent.mkdir(parents=True, exist_ok=True)
                out.write_bytes(z.read(name))
        toml = pathlib.Path(d) / "vehicle.toml"
        r = subprocess.run([str(CLI), "curving", str(toml), "--radius", str(radius), "--cant", str(cant),
                            "--speed", str(speed), "--json"], capture_output=True, text=True)
    return json.loads(r.stdout) if r.returncode == 0 else None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fmu", nargs="?", help="nonlinear vehicle FMU (default: export two-axle-nonlinear)")
    ap.add_argument("--stop-time", type=float, default=8.0, help="s")
    ap.add_argument("--output", default="out/curve_negotiation", help="output file stem")
    ap.add_argument("--speed", type=float, default=40.0, help="forward speed V, m/s")
    ap.add_argument("--radius", type=float, default=1200.0, help="curve radius, m (positive: left-hand curve)")
    ap.add_argument("--cant", type=float, default=0.06, help="cant angle of the full curve, rad")
    ap.add_argument("--tangent", type=float, default=20.0, help="straight track before the transition, m")
    ap.add_argument("--transition", type=float, default=60.0, help="transition length, m")
    a = ap.parse_args()
    if a.radius == 0:
        sys.exit("--radius 0: give a non-zero radius (m); its sign picks the direction")
    pathlib.Path(a.output).parent.mkdir(parents=True, exist_ok=True)
    fmu = a.fmu or default_fmu(a.output)

    md = read_model_description(fmu)
    names = {v.name for v in md.modelVariables}
    if "wheelset[1].left.YQ" not in names:
        sys.exit(f"{fmu}: no output wheelset[1].left.YQ: export a vehicle with [contact] model = \"nonlinear\"")
    axles = sorted({int(n.split("[")[1].split("]")[0]) for n in names if n.endswith("].sumY")})
    outputs = [f"wheelset[{i}].{q}" for i in axles
               for q in ("y", "psi", "sumY", "left.YQ", "right.YQ", "left.Q", "right.Q", "left.flange", "right.flange")]

    V = a.speed
    t_on, t_full = a.tangent / V, (a.tangent + a.transition) / V
    if a.stop_time <= t_full + 0.5:
        sys.exit(f"--stop-time {a.stop_time}: the full curve starts at {t_full:.2f} s; give at least {t_full + 0.5:.2f} s")
    t = np.array([0.0, t_on, t_full, a.stop_time])
    kappa = np.array([0.0, 0.0, 1 / a.radius, 1 / a.radius])
    cant = np.array([0.0, 0.0, a.cant, a.cant])
    # Every input gets a column (the others constant at their start values),
    # so that fmpy does not warn about missing inputs.
    columns = {v.name: np.full(len(t), float(v.start)) for v in md.modelVariables if v.causality == "input"}
    columns["track.curvature"], columns["track.cant"] = kappa, cant
    if "V" in columns:  # V may be an input rather than a tunable parameter
        columns["V"] = np.full(len(t), V)
    signal = np.array(list(zip(t, *columns.values())), dtype=[("time", np.float64)] + [(n, np.float64) for n in columns])
    res = simulate_fmu(fmu, stop_time=a.stop_time, output_interval=1e-3, input=signal,
                       start_values={"V": V}, output=outputs)

    steady = res["time"] >= a.stop_time - 1.0
    mean = {n: float(np.mean(res[n][steady])) for n in outputs}
    mass = sum(res[f"wheelset[{i}].{s}.Q"][0] for i in axles for s in ("left", "right")) / G
    a_cd = V * V / a.radius - G * a.cant
    sum_y = sum(mean[f"wheelset[{i}].sumY"] for i in axles)
    lin = steady_curving(fmu, a.radius, a.cant, V)
    outer, inner = ("right", "left") if a.radius > 0 else ("left", "right")
    summary = {
        "fmu": str(fmu), "speed": V, "radius": a.radius, "cant": a.cant, "cant_deficiency": a_cd,
        "mass": mass, "sum_Y": sum_y, "quasi_static_sum_Y": -mass * a_cd,
        "wheelsets": [{
            "wheelset": i,
            "y": mean[f"wheelset[{i}].y"], "psi": mean[f"wheelset[{i}].psi"],
            "angle_of_attack": -mean[f"wheelset[{i}].psi"], "sumY": mean[f"wheelset[{i}].sumY"],
            "outer_YQ": mean[f"wheelset[{i}].{outer}.YQ"], "inner_YQ": mean[f"wheelset[{i}].{inner}.YQ"],
            "max_outer_YQ": float(np.max(res[f"wheelset[{i}].{outer}.YQ"])),
            "flange_contact": bool(np.any(res[f"wheelset[{i}].left.flange"] > 0) or np.any(res[f"wheelset[{i}].right.flange"] > 0)),
            "steady_y": lin["wheelsets"][i - 1]["y"] if lin else None,
            "steady_psi": lin["wheelsets"][i - 1]["psi"] if lin else None,
        } for i in axles],
    }
    pathlib.Path(a.output + ".json").write_text(json.dumps(summary, indent=2))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axs = plt.subplots(4, 1, sharex=True, figsize=(9, 10))
    tt = res["time"]
    axs[0].plot(t, kappa * 1e3, "k", label="curvature at wheelset 1")
    axs[0].set_ylabel("curvature (1/km)")
    ax_cant = axs[0].twinx()
    ax_cant.plot(t, cant * 1e3, "tab:brown", ls="--", label="cant (right axis)")
    ax_cant.set_ylabel("cant (mrad)")
    ax_cant.legend(fontsize=7, loc="center right")
    for i in axles:
        axs[1].plot(tt, res[f"wheelset[{i}].{outer}.YQ"], label=f"wheelset {i}, outer ({outer})")
        axs[1].plot(tt, res[f"wheelset[{i}].{inner}.YQ"], ":", label=f"wheelset {i}, inner ({inner})")
        axs[2].plot(tt, -res[f"wheelset[{i}].psi"] * 1e3, label=f"wheelset {i}")
        axs[3].plot(tt, res[f"wheelset[{i}].y"] * 1e3, label=f"wheelset {i}")
        if lin:
            w = lin["wheelsets"][i - 1]
            axs[2].axhline(-w["psi"] * 1e3, color=axs[2].lines[-1].get_color(), ls="--", lw=0.8,
                           label=f"steady curving, wheelset {i}")
            axs[3].axhline(w["y"] * 1e3, color=axs[3].lines[-1].get_color(), ls="--", lw=0.8,
                           label=f"steady curving, wheelset {i}")
    axs[1].set_ylabel("Y/Q")
    axs[2].set_ylabel("angle of attack −ψ (mrad)")
    axs[3].set_ylabel("lateral y (mm)")
    axs[3].set_xlabel("time (s)")
    axs[0].set_title(f"{md.modelName}: curve entry R = {a.radius:g} m, cant {a.cant:g} rad, V = {V:g} m/s, "
                     f"cant deficiency {a_cd:.3f} m/s²", fontsize=10)
    for ax in axs:
        ax.grid(True)
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(a.output + ".png", dpi=110)

    w1 = summary["wheelsets"][0]
    print(f"{md.modelName}: R = {a.radius:g} m, V = {V:g} m/s, cant deficiency {a_cd:.3f} m/s²: "
          f"ΣY = {sum_y / 1e3:.2f} kN (quasi-static −M·a = {-mass * a_cd / 1e3:.2f} kN); wheelset 1 outer Y/Q "
          f"{w1['outer_YQ']:.3f}, inner {w1['inner_YQ']:.3f}, angle of attack {w1['angle_of_attack'] * 1e3:.2f} mrad"
          f"{', flange contact' if w1['flange_contact'] else ''}; wrote {a.output}.png and .json")


if __name__ == "__main__":
    main()
