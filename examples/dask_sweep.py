"""Curving acceptance study of the nonlinear Manchester coach on a Dask cluster.

    .venv/bin/python examples/dask_sweep.py [--scheduler tcp://HOST:PORT | --workers N]
        [--output out/dask_sweep] [--speeds 30,36,42,48] [--radii 1500,2500,4000]
        [--seeds 1,2] [--distance 180] [--step 0.002]

The Manchester benchmark coach with S1002 wheels on UIC60 1:40 rails (the
nonlinear model, wheel loads from roll equilibrium with the carried centre of
mass at its height above the rail) runs through a curve entry: 30 m of
tangent, a 50 m transition and the full curve of radius R, cant for a balance
speed of 33 m/s, with a lateral alignment irregularity of FRA class 6 (the
class for up to 49 m/s) whose random phases come from the seed. Every
(radius, seed) pair is one FMU exported with ``railfmu export --track``: it
runs its track by itself, the host sets only the speed V. The cases are
speeds × seeds × radii (24 by default); each runs ``--distance`` metres
(180 m: every wheelset spends the last 78 m in the full curve; 3.75–6 s of
simulated time, together 114 s) at a communication step of 2 ms.

Per case the quantities of an acceptance study, evaluated as EN 14363 does
for the running safety quantities, on the sliding mean over 2 m of track:

* ``YQ_max``: max |Y/Q| of any wheel (``YQ_peak``: of the raw 2 ms samples,
  flange impacts included);
* ``sumY_max_N``: max |ΣY| of any axle, and ``prudhomme_margin_min_N``: the
  least margin to the Prud'homme limit 10 kN + W/3 (the FMU's limit);
* ``nadal_margin_min``: the least margin between Nadal's limit at the
  flange contact angle and the 2 m mean of Y/Q, while a wheel is in flange
  contact (empty: no wheel touched its flange); ``flange_share``: the share
  of the run with any wheel in flange contact;
* ``body_ay_max``, ``body_ay_rms``, ``body_ay_mean`` (m/s²): the car body's
  lateral acceleration in the track plane: its largest magnitude over the run,
  and in the full curve its RMS about its mean and the mean itself (the
  quasi-static part, V²/R − g·φ);
* ``Tgamma_mean_N``, ``Tgamma_max_N``: the wear number Tγ of the wheel that
  wears most, its mean in the full curve and the largest value over the run.

Where the cases run
-------------------
``--scheduler tcp://HOST:PORT`` sends them to a running Dask cluster (an
address where no scheduler answers within 30 s, or a scheduler without
workers after 120 s, is refused before anything is exported);
``--workers N`` starts a ``LocalCluster`` of N worker processes on this
machine (one thread each); ``--workers 0`` runs them one after the other in
this process, without Dask. The FMU reaches the workers as bytes with the
task (no shared file system): the client scatters each FMU's bytes once,
each task names them, and a worker extracts an FMU the first time one of its
tasks needs it, into its own temporary folder under the FMU's SHA-256, where
its later tasks find it. The rows of OUTPUT.csv are ordered by case and the
numbers written with six significant digits, so the file is the same byte
for byte whatever the cluster, the number of workers or the order in which
the cases finish. A progress bar (tqdm) shows on a terminal.

Writes OUTPUT.csv (one row per case), OUTPUT.png (the quantities against
speed, one colour per radius) and OUTPUT.json (the cases with where each
ran, the workers, the wall time, the CPU time of the cases and the load
average before and after), and prints a one-line summary. Exits
with status 3, after writing them, if a case ended early (fmi2Discard: a
wheel lifting or a wheelset leaving the contact table).
"""
import argparse
import csv
import hashlib
import io
import json
import os
import pathlib
import shutil
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

from railfmu_common import CLI, G, ROOT

PROFILES = ROOT / "data" / "profiles"
WHEEL, RAIL = PROFILES / "MBench_S1002_v3.prw", PROFILES / "MBench_UIC60_v3.prr"
VEHICLE = "manchester-coach"
TANGENT, TRANSITION = 30.0, 50.0  # m
BALANCE_SPEED = 33.0  # m/s: the cant of every curve balances this speed
CANT_MAX = 0.105  # rad (about 160 mm on 1.5 m)
SPECTRUM = "fra-class-6"
SLIDING = 2.0  # m, the sliding mean of the running safety quantities
WHEELS = ("left", "right")

# The CSV's columns in order; every number is written with six significant digits.
COLUMNS = ["case", "radius_m", "cant_rad", "seed", "speed_m_s", "cant_deficiency_m_s2", "time_s",
           "YQ_max", "YQ_peak", "sumY_max_N", "prudhomme_margin_min_N", "nadal_margin_min", "flange_share",
           "body_ay_max_m_s2", "body_ay_rms_m_s2", "body_ay_mean_m_s2", "Tgamma_mean_N", "Tgamma_max_N", "status"]
MAX_UNPACKED = 512 * 2**20  # bytes: an FMU that unpacks to more is refused
MAX_MEMBERS = 10_000


# ---------------------------------------------------------------- the FMU on a worker

class FmuBytes:
    """An FMU as bytes with their SHA-256, the form in which it travels to the workers."""

    def __init__(self, data):
        self.data = data
        self.sha256 = hashlib.sha256(data).hexdigest()


def worker_folder():
    """The temporary folder of the Dask worker this runs on (removed with the
    worker), or the system's outside a worker."""
    try:
        from distributed import get_worker
        return get_worker().local_directory
    except (ImportError, ValueError):
        return tempfile.gettempdir()


def worker_name():
    """The address of the Dask worker this runs on, or 'local'."""
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return "local"


def safe_extract(data, target):
    """Unpacks the zip archive `data` into the new folder `target`, refusing
    members that would land outside it (absolute, '..', links) and archives
    that unpack to more than MAX_UNPACKED bytes or MAX_MEMBERS files."""
    with zipfile.ZipFile(io.BytesIO(data)) as z:
        members = z.infolist()
        if len(members) > MAX_MEMBERS or sum(m.file_size for m in members) > MAX_UNPACKED:
            raise ValueError(f"FMU refused: {len(members)} members, {sum(m.file_size for m in members)} bytes unpacked")
        root = os.path.realpath(target)
        for m in members:
            path = os.path.realpath(os.path.join(root, m.filename))
            is_link = (m.external_attr >> 16) & 0o170000 == 0o120000
            if m.filename.startswith("/") or is_link or os.path.commonpath([root, path]) != root:
                raise ValueError(f"FMU refused: member {m.filename!r} would be written outside its folder")
        z.extractall(root)


def extracted_fmu(fmu):
    """The folder of FmuBytes `fmu` unpacked in this worker's temporary
    folder, named by its SHA-256: unpacked by the first task that needs it
    (moved into place whole, so that a task running beside it never sees half
    an FMU), reused by the later ones. Returns (folder, whether this call
    unpacked it)."""
    if hashlib.sha256(fmu.data).hexdigest() != fmu.sha256:
        raise ValueError("FMU bytes do not match their SHA-256")
    cache = os.path.join(worker_folder(), "railfmu-fmus")
    target = os.path.join(cache, fmu.sha256)
    if os.path.isfile(os.path.join(target, "modelDescription.xml")):
        return target, False
    os.makedirs(cache, exist_ok=True)
    staging = tempfile.mkdtemp(prefix="unpacking-", dir=cache)
    try:
        safe_extract(fmu.data, staging)
        os.rename(staging, target)
    except OSError:
        if not os.path.isfile(os.path.join(target, "modelDescription.xml")):
            raise
        shutil.rmtree(staging, ignore_errors=True)  # another task of this worker was first
        return target, False
    return target, True


# ---------------------------------------------------------------- one case

def outputs_of(axles):
    """The FMU outputs a case records, in a fixed order."""
    names = ["body.ay"]
    for i in axles:
        names += [f"wheelset[{i}].sumY", f"wheelset[{i}].prudhomme_margin"]
        for w in WHEELS:
            names += [f"wheelset[{i}].{w}.{q}" for q in ("YQ", "nadal_margin", "Tgamma")]
    return names


def flags_of(axles):
    """The Boolean outputs a case records: every wheel's flange contact."""
    return [f"wheelset[{i}].{w}.flange" for i in axles for w in WHEELS]


def simulate(folder, speed, stop_time, step, names, flags):
    """Runs the unpacked FMU in `folder` at forward speed `speed` (m/s) for
    `stop_time` s with communication step `step`, recording the Real outputs
    `names` and the Boolean outputs `flags`; returns (time, {output:
    samples}, None) or, if it ended early with fmi2Discard, the samples up to
    then and the reason."""
    from fmpy import read_model_description
    from fmpy.fmi2 import FMU2Slave, fmi2Discard

    md = read_model_description(folder)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    slave = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=f"V{speed:g}")
    n = int(round(stop_time / step))
    refs = [vr[name] for name in names]
    flag_refs = [vr[name] for name in flags]
    rows, flag_rows, ended = [], [], None
    try:
        slave.instantiate()
        slave.setupExperiment(startTime=0.0)
        slave.setReal([vr["V"]], [speed])
        slave.enterInitializationMode()
        slave.exitInitializationMode()
        for k in range(n + 1):
            rows.append(slave.getReal(refs))
            flag_rows.append(slave.getBoolean(flag_refs))
            if k == n:
                break
            try:
                # Communication points t_k = k·step, each step t_(k+1) − t_k
                # (what fmpy.simulate_fmu does: the same samples bit for bit;
                # in flange contact a step 1e-17 s longer changes the maxima
                # in their fourth digit).
                slave.doStep(k * step, (k + 1) * step - k * step)
            except Exception as e:  # wheel lift or flange climbing ends the run with fmi2Discard
                if getattr(e, "status", None) != fmi2Discard:
                    raise
                ended = f"ended at t = {(k + 1) * step:.3f} s (fmi2Discard)"
                break
        if ended is None:
            slave.terminate()
    finally:
        slave.freeInstance()
    data, flag_data = np.array(rows, dtype=float), np.array(flag_rows, dtype=bool)
    out = {name: data[:, j] for j, name in enumerate(names)}
    out.update({name: flag_data[:, j] for j, name in enumerate(flags)})
    return np.arange(len(rows)) * step, out, ended


def sliding_mean(x, n):
    """Means of every n consecutive samples (n >= 1)."""
    c = np.concatenate(([0.0], np.cumsum(x)))
    return (c[n:] - c[:-n]) / n


def prudhomme_margin(out, i, n):
    """Axle i's margin to the Prud'homme limit on the 2 m (n-sample) means:
    the FMU's margin is the limit minus |ΣY|, so the limit is their sum."""
    sum_y = out[f"wheelset[{i}].sumY"]
    limit = out[f"wheelset[{i}].prudhomme_margin"] + np.abs(sum_y)
    return sliding_mean(limit, n) - np.abs(sliding_mean(sum_y, n))


def centred_mean(x, n):
    """At every sample, the mean of the n samples around it (the window
    shifted inside the record at its ends)."""
    means = sliding_mean(x, n)
    start = np.clip(np.arange(len(x)) - n // 2, 0, len(x) - n)
    return means[start]


def nadal_margin_in_flange_contact(out, wheels, n):
    """The least Nadal margin of any wheel in flange contact, where Nadal's
    criterion applies: the FMU's limit at the actual (flange) contact angle,
    its margin plus Y/Q, minus the 2 m (n-sample) mean of Y/Q around the
    sample. NaN if no wheel touched its flange. (On the tread, at a contact
    angle of a few hundredths of a radian, the limit is below zero and says
    nothing about climbing.)"""
    least = float("nan")
    for w in wheels:
        touching = out[f"{w}.flange"]
        if touching.any():
            yq = out[f"{w}.YQ"]
            limit = out[f"{w}.nadal_margin"] + yq
            m = float(np.min((limit - centred_mean(yq, n))[touching]))
            least = m if not np.isfinite(least) else min(least, m)
    return least


def evaluate(t, out, case, geometry, step):
    """The case's acceptance quantities from its samples (see the module
    documentation); `geometry` gives the axles and the vehicle's length."""
    speed = case["speed"]
    n = max(1, int(round(SLIDING / (speed * step))))
    s = speed * t  # distance of the leading wheelset, m
    full = s >= TANGENT + TRANSITION + geometry["length"]  # every wheelset in the full curve
    axles = geometry["axles"]
    wheels = [f"wheelset[{i}].{w}" for i in axles for w in WHEELS]
    if len(t) < n:
        return {}
    ay = out["body.ay"]
    tgamma_mean = max(float(np.mean(out[f"{w}.Tgamma"][full])) for w in wheels) if full.any() else float("nan")
    return {
        "YQ_max": max(np.max(np.abs(sliding_mean(out[f"{w}.YQ"], n))) for w in wheels),
        "YQ_peak": max(np.max(np.abs(out[f"{w}.YQ"])) for w in wheels),
        "sumY_max_N": max(np.max(np.abs(sliding_mean(out[f"wheelset[{i}].sumY"], n))) for i in axles),
        "prudhomme_margin_min_N": min(np.min(prudhomme_margin(out, i, n)) for i in axles),
        "nadal_margin_min": nadal_margin_in_flange_contact(out, wheels, n),
        "flange_share": float(np.mean(np.any([out[f"{w}.flange"] for w in wheels], axis=0))),
        "body_ay_max_m_s2": float(np.max(np.abs(ay))),
        "body_ay_rms_m_s2": float(np.std(ay[full])) if full.any() else float("nan"),
        "body_ay_mean_m_s2": float(np.mean(ay[full])) if full.any() else float("nan"),
        "Tgamma_mean_N": tgamma_mean,
        "Tgamma_max_N": max(np.max(out[f"{w}.Tgamma"]) for w in wheels),
    }


def run_case(fmu, case, geometry, step):
    """One case on whatever process runs it: unpacks FmuBytes `fmu` there
    (once per worker), runs it and returns (row, where): the CSV row of the
    case and {"worker", "pid", "fmu" (its SHA-256), "unpacked" (whether this
    task unpacked it), "seconds" (wall), "cpu_seconds" (of its process)}."""
    started, cpu_started = time.perf_counter(), time.process_time()
    folder, unpacked = extracted_fmu(fmu)
    names = outputs_of(geometry["axles"])
    t, out, ended = simulate(folder, case["speed"], case["distance"] / case["speed"], step, names, flags_of(geometry["axles"]))
    row = dict(case=case["index"], radius_m=case["radius"], cant_rad=case["cant"], seed=case["seed"],
               speed_m_s=case["speed"], cant_deficiency_m_s2=case["speed"] ** 2 / case["radius"] - G * case["cant"],
               time_s=float(t[-1]), status=ended or "completed")
    row.update(evaluate(t, out, case, geometry, step))
    where = {"worker": worker_name(), "pid": os.getpid(), "fmu": fmu.sha256, "unpacked": unpacked,
             "seconds": time.perf_counter() - started, "cpu_seconds": time.process_time() - cpu_started}
    return row, where


# ---------------------------------------------------------------- the study

def number_list(text, name, kind=float):
    """'30,36,42' -> [30.0, 36.0, 42.0], refusing anything else."""
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise SystemExit(f"--{name} {text!r}: expected numbers separated by commas, e.g. 30,36,42")
    if not values:
        raise SystemExit(f"--{name} {text!r}: give at least one value")
    return values


def cant_for(radius):
    """Cant (rad) that balances BALANCE_SPEED on `radius`, at most CANT_MAX."""
    return min(CANT_MAX, BALANCE_SPEED ** 2 / (G * radius))


def track_toml(radius, cant, seed, length):
    """A track file: tangent, linear transition, full curve, the irregularity."""
    return (f'[[section]]\nkind = "tangent"\nlength = {TANGENT}\n\n'
            f'[[section]]\nkind = "transition"\nlength = {TRANSITION}\n\n'
            f'[[section]]\nkind = "curve"\nlength = {length}\nradius = {radius}\ncant = {cant!r}\n\n'
            f'[irregularity]\nspectrum = "{SPECTRUM}"\nseed = {seed}\nstart = 0.0\nfade_in = 20.0\n')


def vehicle_parameters():
    """Start values of the vehicle's parameters from its modelDescription (no export)."""
    import subprocess
    xml = subprocess.run([str(CLI), "model-description", VEHICLE], check=True, capture_output=True, text=True).stdout
    return {v.get("name"): float(v.find("Real").get("start")) for v in ET.fromstring(xml).iter("ScalarVariable")
            if v.get("causality") == "parameter" and v.find("Real") is not None}


def export_fmus(radii, seeds, distance, folder):
    """Exports one FMU per (radius, seed); returns {(radius, seed): FmuBytes}
    and the geometry the evaluation needs."""
    import subprocess
    if not CLI.exists():
        sys.exit(f"{CLI} is missing: run `cargo build --release`")
    p = vehicle_parameters()
    # What each wheelset carries: the body and the two frames, at their heights.
    load_height = (p["mb"] * p["hb"] + 2 * p["mf"] * p["hf"]) / (p["mb"] + 2 * p["mf"])
    geometry = {"axles": [1, 2, 3, 4], "length": 2 * (p["c"] + p["h"]), "load_height": load_height}
    folder.mkdir(parents=True, exist_ok=True)
    fmus = {}
    for radius in radii:
        for seed in seeds:
            stem = folder / f"R{radius:g}-seed{seed}"
            pathlib.Path(f"{stem}.toml").write_text(track_toml(radius, cant_for(radius), seed, distance))
            subprocess.run([str(CLI), "export", VEHICLE, "--wheel", str(WHEEL), "--rail", str(RAIL),
                            "--load-height", repr(load_height), "--track", f"{stem}.toml", "-o", f"{stem}.fmu"],
                           check=True, stdout=subprocess.DEVNULL)
            fmus[(radius, seed)] = FmuBytes(pathlib.Path(f"{stem}.fmu").read_bytes())
    return fmus, geometry


def cases_of(speeds, radii, seeds, distance):
    """The cases in their fixed order: radius, then seed, then speed."""
    out = []
    for radius in radii:
        for seed in seeds:
            for speed in speeds:
                out.append({"index": len(out) + 1, "radius": radius, "cant": cant_for(radius), "seed": seed,
                            "speed": speed, "distance": distance})
    return out


def progress_bar(total):
    """A tqdm bar on standard error when it is a terminal that can draw one
    (not a pipe or a file, TERM not 'dumb'), else None. Its width is the
    terminal's, or 80 × 24 when the terminal does not tell (a terminal of
    0 × 0, as under `script` without a window: tqdm would draw nothing)."""
    if not sys.stderr.isatty() or os.environ.get("TERM", "dumb") in ("", "dumb"):
        return None
    from tqdm import tqdm
    size = shutil.get_terminal_size((80, 24))
    return tqdm(total=total, unit="case", desc="cases", file=sys.stderr, ncols=size.columns, nrows=size.lines)


def run_serial(fmus, cases, geometry, step):
    """Every case in this process, in order."""
    bar = progress_bar(len(cases))
    results = []
    for c in cases:
        results.append(run_case(fmus[(c["radius"], c["seed"])], c, geometry, step))
        if bar:
            bar.update(1)
    if bar:
        bar.close()
    return results, ["local"]


def run_on_cluster(client, fmus, cases, geometry, step):
    """Every case as a task of `client`'s cluster; results in case order."""
    from distributed import as_completed
    if run_case.__module__ != "__main__":  # imported: ship this module's code with the tasks
        import cloudpickle
        cloudpickle.register_pickle_by_value(sys.modules[run_case.__module__])
    shipped = {key: client.scatter(fmu, hash=False) for key, fmu in fmus.items()}
    futures = [client.submit(run_case, shipped[(c["radius"], c["seed"])], c, geometry, step,
                             key=f"railfmu-case-{c['index']}-{fmus[(c['radius'], c['seed'])].sha256[:12]}", pure=False)
               for c in cases]
    bar = progress_bar(len(futures))
    for _ in as_completed(futures):
        if bar:
            bar.update(1)
    if bar:
        bar.close()
    results = client.gather(futures)
    return results, sorted(client.scheduler_info()["workers"])


def csv_text(rows):
    """The CSV: COLUMNS in order, numbers with six significant digits."""
    def cell(v):
        if isinstance(v, str):
            return v
        if isinstance(v, (int, np.integer)):
            return str(int(v))
        return "" if not np.isfinite(v) else f"{float(v):.6g}"
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in sorted(rows, key=lambda r: r["case"]):
        w.writerow([cell(r.get(c, float("nan"))) for c in COLUMNS])
    return buf.getvalue()


def plot(rows, radii, title, path):
    """The quantities against speed: one colour per radius, one marker per seed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("YQ_max", "max |Y/Q| (2 m mean)", 0.8, "EN 14363 limit 0.8"),
              ("prudhomme_margin_min_N", "least Prud'homme margin (kN)", 0.0, "limit"),
              ("nadal_margin_min", "least Nadal margin in flange contact\n(no marker: no flange contact)", 0.0, "limit"),
              ("body_ay_max_m_s2", "body lateral acceleration, max |ay| (m/s²)", None, None),
              ("body_ay_rms_m_s2", "body ay in the full curve, RMS about the mean (m/s²)", None, None),
              ("Tgamma_mean_N", "Tγ of the most worn wheel, mean in the full curve (N)", None, None)]
    fig, axs = plt.subplots(2, 3, figsize=(14, 8))
    seeds = sorted({r["seed"] for r in rows})
    markers = "osD^v<>"
    for ax, (key, label, limit, limit_label) in zip(axs.flat, panels):
        scale = 1e-3 if key.endswith("_N") and key.startswith("prud") else 1.0
        for k, radius in enumerate(radii):
            colour = f"C{k}"
            for m, seed in enumerate(seeds):
                pts = sorted((r["speed_m_s"], r.get(key, float("nan")) * scale) for r in rows
                             if r["radius_m"] == radius and r["seed"] == seed)
                ax.plot([p[0] for p in pts], [p[1] for p in pts], color=colour, marker=markers[m % len(markers)],
                        ls="-" if m == 0 else ":",
                        label=f"R = {radius:g} m, cant {cant_for(radius) * 1e3:.0f} mrad, seed {seed}")
        if limit is not None:
            ax.axhline(limit, color="k", ls="--", lw=1, label=limit_label)
        ax.set_xticks(sorted({r["speed_m_s"] for r in rows}))
        ax.set_xlabel("speed V (m/s)")
        ax.set_ylabel(label, fontsize=9)
        ax.grid(True, alpha=0.4)
    axs[0, 0].legend(fontsize=7)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://127.0.0.1:8786")
    where.add_argument("--workers", type=int, default=2,
                       help="worker processes of a LocalCluster (0: every case in this process, without Dask)")
    ap.add_argument("--output", default="out/dask_sweep", help="output file stem")
    ap.add_argument("--speeds", default="30,36,42,48", help="forward speeds, m/s, comma-separated")
    ap.add_argument("--radii", default="1500,2500,4000", help="curve radii, m (left-hand curves), comma-separated")
    ap.add_argument("--seeds", default="1,2", help="irregularity seeds, comma-separated integers")
    ap.add_argument("--distance", type=float, default=180.0, help="distance run per case, m")
    ap.add_argument("--step", type=float, default=0.002, help="communication step, s")
    a = ap.parse_args()
    speeds = number_list(a.speeds, "speeds")
    radii = number_list(a.radii, "radii")
    seeds = number_list(a.seeds, "seeds", int)
    if any(not (v > 0 and np.isfinite(v)) for v in speeds):
        sys.exit(f"--speeds {a.speeds}: every speed must be > 0 m/s")
    if any(not (r > 100 and np.isfinite(r)) for r in radii):
        sys.exit(f"--radii {a.radii}: every radius must be a left-hand curve of more than 100 m")
    if any(s < 0 for s in seeds):
        sys.exit(f"--seeds {a.seeds}: seeds are integers >= 0")
    if a.workers < 0:
        sys.exit(f"--workers {a.workers}: give 0 (this process) or more worker processes")
    if not (np.isfinite(a.distance) and a.distance > TANGENT + TRANSITION + 30.0):
        sys.exit(f"--distance {a.distance}: must exceed {TANGENT + TRANSITION + 30.0:g} m (tangent, transition, vehicle)")
    if not (np.isfinite(a.step) and 1e-4 <= a.step <= 0.01):
        sys.exit(f"--step {a.step}: allowed 1e-4 to 0.01 s")
    out = pathlib.Path(a.output)
    out.parent.mkdir(parents=True, exist_ok=True)

    client = None
    if a.scheduler:  # before the exports: a wrong address fails at once
        from dask.distributed import Client
        try:
            client = Client(a.scheduler, timeout=30)
        except (OSError, TimeoutError, ValueError) as e:
            sys.exit(f"--scheduler {a.scheduler}: no Dask scheduler answered there within 30 s "
                     f"(give tcp://HOST:PORT of a running `dask scheduler`): {e}")
        try:
            client.wait_for_workers(1, timeout=120)
        except TimeoutError:
            client.close()
            sys.exit(f"--scheduler {a.scheduler}: the scheduler has no workers after 120 s (start `dask worker {a.scheduler}`)")
    fmus, geometry = export_fmus(radii, seeds, a.distance, pathlib.Path(f"{a.output}-fmus"))
    cases = cases_of(speeds, radii, seeds, a.distance)
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    if a.scheduler or a.workers > 0:
        from dask.distributed import Client, LocalCluster
        cluster = None
        if not a.scheduler:
            cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                                   dashboard_address=None)
            client = Client(cluster)
        try:
            results, workers = run_on_cluster(client, fmus, cases, geometry, a.step)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    else:
        results, workers = run_serial(fmus, cases, geometry, a.step)
    wall = time.perf_counter() - started

    rows = [r for r, _ in results]
    pathlib.Path(f"{a.output}.csv").write_text(csv_text(rows))
    ran = [dict(case=r["case"], **w) for r, w in results]
    summary = {"vehicle": VEHICLE, "cases": len(rows), "scheduler": a.scheduler, "workers": workers,
               "workers_used": sorted({w["worker"] for w in ran}), "wall_time_s": wall,
               "cpu_time_s": sum(w["cpu_seconds"] for w in ran), "load_average": [load_before, os.getloadavg()[0]],
               "load_height_m": geometry["load_height"], "vehicle_length_m": geometry["length"],
               "fmus": {f"R{k[0]:g}-seed{k[1]}": v.sha256 for k, v in fmus.items()}, "ran": ran,
               "rows": json.loads(json.dumps(rows, default=float))}
    pathlib.Path(f"{a.output}.json").write_text(json.dumps(summary, indent=2))
    where_ran = a.scheduler or (f"{a.workers} local worker{'s' * (a.workers > 1)}" if a.workers else "this process")
    plot(rows, radii, f"{VEHICLE} S1002/UIC60, {SPECTRUM} irregularity: {len(rows)} cases on {where_ran}",
         f"{a.output}.png")

    worst = max(rows, key=lambda r: r.get("YQ_max", 0.0))
    ended = [r for r in rows if r["status"] != "completed"]
    nadal = [r["nadal_margin_min"] for r in rows if np.isfinite(r.get("nadal_margin_min", np.nan))]
    nadal_text = f"least Nadal margin {min(nadal):.3f} ({len(nadal)} cases in flange contact)" if nadal else "no flange contact"
    print(f"{len(rows)} cases ({len(speeds)} speeds × {len(seeds)} seeds × {len(radii)} radii) on {where_ran} in "
          f"{wall:.1f} s: max |Y/Q| {worst['YQ_max']:.3f} (R = {worst['radius_m']:g} m, V = {worst['speed_m_s']:g} m/s), "
          f"{nadal_text}, {len(ended)} ended early; wrote {a.output}.csv, .png and .json")
    if ended:
        sys.exit(3)


if __name__ == "__main__":
    main()
