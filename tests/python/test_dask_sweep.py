"""examples/dask_sweep.py on a real Dask cluster: a scheduler and two worker
processes on 127.0.0.1 (started here with the `dask` command, stopped at the
end whatever happens). The study's CSV must be the same byte for byte as the
one-process run's, the cases must have run on both workers with each FMU
unpacked at most once per worker, and one case's numbers must agree with a
direct fmpy run of its FMU evaluated here, and with the quasi-static body
acceleration V²/R − g·φ of the full curve."""
import csv
import io
import json
import pathlib
import socket
import subprocess
import sys
import time

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import RAILFMU, ROOT

EXAMPLE = ROOT / "examples" / "dask_sweep.py"
DASK = pathlib.Path(sys.executable).parent / "dask"
G = 9.81


def free_port():
    """A TCP port on 127.0.0.1 that nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_port(port, proc, timeout=60.0):
    """Waits until something accepts connections on 127.0.0.1:port."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if proc.poll() is not None:
            pytest.fail(f"the dask scheduler exited with {proc.returncode}")
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.2)
    pytest.fail(f"no dask scheduler on port {port} after {timeout} s")


def stop(procs):
    """Stops the processes this test started, newest first."""
    for p in reversed(procs):
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(timeout=30)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait()


@pytest.fixture
def cluster(tmp_path):
    """`dask scheduler` and two `dask worker` processes (one thread each, each
    with its own local directory); yields the scheduler's address."""
    if not DASK.exists():
        pytest.fail(f"{DASK} is missing: run scripts/setup.sh (it installs dask[distributed])")
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    procs = []
    log = open(tmp_path / "cluster.log", "w")
    try:
        procs.append(subprocess.Popen([str(DASK), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                                      stdout=log, stderr=subprocess.STDOUT))
        wait_for_port(port, procs[0])
        for k in range(2):
            procs.append(subprocess.Popen([str(DASK), "worker", address, "--nworkers", "1", "--nthreads", "1",
                                           "--no-dashboard", "--host", "127.0.0.1",
                                           "--local-directory", str(tmp_path / f"worker-{k}")],
                                          stdout=log, stderr=subprocess.STDOUT))
        from distributed import Client
        with Client(address, timeout=30) as client:
            client.wait_for_workers(2, timeout=120)
        yield address
    finally:
        stop(procs)
        log.close()


def run_study(out, *where):
    """Runs the study with OUTPUT `out`; returns its summary line."""
    r = subprocess.run([sys.executable, str(EXAMPLE), "--output", str(out), *where],
                       capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, f"dask_sweep {' '.join(where)} failed:\n{r.stdout}\n{r.stderr}"
    assert not r.stderr.count("\r"), "a progress bar was drawn into a pipe"
    return r.stdout.strip().splitlines()[-1]


def sliding(x, n):
    """2 m means, here by convolution."""
    return np.convolve(x, np.ones(n) / n, mode="valid")


def test_cluster_run_equals_one_process_run(cluster, tmp_path):
    assert RAILFMU.exists(), f"{RAILFMU} is missing: run `cargo build --release` first"
    line = run_study(tmp_path / "cluster", "--scheduler", cluster)
    assert "24 cases (4 speeds × 2 seeds × 3 radii)" in line, line
    serial_line = run_study(tmp_path / "serial", "--workers", "0")
    assert "on this process" in serial_line
    cluster_csv = (tmp_path / "cluster.csv").read_bytes()
    assert cluster_csv == (tmp_path / "serial.csv").read_bytes()
    assert (tmp_path / "cluster.png").stat().st_size > 20_000

    # Both workers ran cases; each unpacked an FMU at most once, and only
    # the FMUs it ran.
    s = json.loads((tmp_path / "cluster.json").read_text())
    assert len(s["workers"]) == 2 and s["workers_used"] == s["workers"], s["workers_used"]
    unpacks = {}
    for r in s["ran"]:
        key = (r["worker"], r["fmu"])
        unpacks[key] = unpacks.get(key, 0) + r["unpacked"]
    assert all(n == 1 for n in unpacks.values()), unpacks
    assert len(s["fmus"]) == 6

    # One case, run here with fmpy.simulate_fmu on its FMU and evaluated
    # here: R = 1500 m, seed 1, 48 m/s (flange contact, the largest cant deficiency).
    rows = list(csv.DictReader(io.StringIO(cluster_csv.decode())))
    assert [int(r["case"]) for r in rows] == list(range(1, 25))
    # The summary line's least Nadal margin is over the cases with flange
    # contact only (an empty cell is a case without).
    nadal = [float(r["nadal_margin_min"]) for r in rows if r["nadal_margin_min"]]
    assert nadal
    assert f"least Nadal margin {min(nadal):.3f} ({len(nadal)} cases in flange contact)" in line, line
    row = next(r for r in rows if r["radius_m"] == "1500" and r["seed"] == "1" and r["speed_m_s"] == "48")
    assert row["status"] == "completed"
    speed, radius, cant, step = 48.0, 1500.0, float(row["cant_rad"]), 0.002
    stop_time = 180.0 / speed
    axles = [1, 2, 3, 4]
    wheels = [f"wheelset[{i}].{w}" for i in axles for w in ("left", "right")]
    outputs = (["body.ay"] + [f"wheelset[{i}].{q}" for i in axles for q in ("sumY", "prudhomme_margin")]
               + [f"{w}.{q}" for w in wheels for q in ("YQ", "nadal_margin", "Tgamma", "flange")])
    fmu = tmp_path / "serial-fmus" / "R1500-seed1.fmu"
    res = simulate_fmu(str(fmu), start_values={"V": speed}, stop_time=stop_time, output_interval=step, output=outputs)
    n = int(round(2.0 / (speed * step)))  # samples in 2 m
    t = res["time"]
    full = speed * t >= 30.0 + 50.0 + 2 * (9.5 + 1.28)  # tangent, transition, the coach's wheelbase 2(c + h)
    yq_max = max(np.max(np.abs(sliding(res[f"{w}.YQ"], n))) for w in wheels)
    sum_y_max = max(np.max(np.abs(sliding(res[f"wheelset[{i}].sumY"], n))) for i in axles)
    limit = {i: res[f"wheelset[{i}].prudhomme_margin"] + np.abs(res[f"wheelset[{i}].sumY"]) for i in axles}
    prud = min(np.min(sliding(limit[i], n) - np.abs(sliding(res[f"wheelset[{i}].sumY"], n))) for i in axles)
    ay = res["body.ay"]
    tg_mean = max(np.mean(res[f"{w}.Tgamma"][full]) for w in wheels)
    expect = {"YQ_max": yq_max, "YQ_peak": max(np.max(np.abs(res[f"{w}.YQ"])) for w in wheels), "sumY_max_N": sum_y_max,
              "prudhomme_margin_min_N": prud, "body_ay_max_m_s2": np.max(np.abs(ay)),
              "body_ay_rms_m_s2": np.std(ay[full]), "body_ay_mean_m_s2": np.mean(ay[full]),
              "Tgamma_mean_N": tg_mean, "Tgamma_max_N": max(np.max(res[f"{w}.Tgamma"]) for w in wheels),
              "flange_share": np.mean(np.any([res[f"{w}.flange"] for w in wheels], axis=0)),
              "time_s": t[-1]}
    for key, value in expect.items():
        assert float(row[key]) == pytest.approx(value, rel=2e-5, abs=1e-9), key
    # Nadal: the limit at the flange angle (margin + Y/Q) minus the 2 m mean
    # of Y/Q around each sample in flange contact.
    least = np.inf
    for w in wheels:
        touch = np.asarray(res[f"{w}.flange"], dtype=bool)
        if touch.any():
            yq = res[f"{w}.YQ"]
            mean = np.array([np.mean(yq[min(max(k - n // 2, 0), len(yq) - n):][:n]) for k in range(len(yq))])
            least = min(least, np.min((res[f"{w}.nadal_margin"] + yq - mean)[touch]))
    assert np.isfinite(least), "the case was chosen for its flange contact"
    assert float(row["nadal_margin_min"]) == pytest.approx(least, rel=2e-5)
    # Independent: in the full curve the body's mean lateral acceleration in
    # the track plane is the cant deficiency V²/R − g·φ (quasi-static; the
    # irregularity adds a zero-mean part).
    a_cd = speed ** 2 / radius - G * cant
    assert float(row["cant_deficiency_m_s2"]) == pytest.approx(a_cd, rel=1e-5)
    assert float(row["body_ay_mean_m_s2"]) == pytest.approx(a_cd, rel=0.03)


def test_bad_options_are_refused(tmp_path):
    """Each refused option is named with what is allowed, before any export."""
    for args, word in [(["--speeds", "30,0"], "--speeds"), (["--radii", "abc"], "--radii"),
                       (["--workers", "-1"], "--workers"), (["--step", "1"], "--step"),
                       (["--distance", "50"], "--distance"), (["--scheduler", "nonsense://x"], "--scheduler")]:
        r = subprocess.run([sys.executable, str(EXAMPLE), "--output", str(tmp_path / "x"), *args],
                           capture_output=True, text=True, cwd=ROOT)
        assert r.returncode != 0 and word in r.stderr, (args, r.stderr)
    assert not (tmp_path / "x-fmus").exists()


def test_progress_bar_on_a_terminal_only(tmp_path):
    """The tqdm bar is drawn when standard error is a terminal (a pty of
    0 × 0, as `script` gives without a window) and not in a pipe; the table
    is the same either way."""
    import os
    import pty
    args = [sys.executable, str(EXAMPLE), "--workers", "0", "--speeds", "45", "--radii", "2500", "--seeds", "1",
            "--distance", "115"]
    master, slave = pty.openpty()
    try:
        p = subprocess.Popen([*args, "--output", str(tmp_path / "tty")], stdout=subprocess.PIPE, stderr=slave,
                             cwd=ROOT, env={**os.environ, "TERM": "xterm"})
        os.close(slave)
        drawn = b""
        while True:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # the pty closes when the process exits
                break
            if not chunk:
                break
            drawn += chunk
        assert p.wait(timeout=600) == 0, drawn.decode(errors="replace")
        p.stdout.close()
    finally:
        os.close(master)
    assert b"cases: 100%" in drawn and b"1/1" in drawn, drawn.decode(errors="replace")
    r = subprocess.run([*args, "--output", str(tmp_path / "pipe")], capture_output=True, text=True, cwd=ROOT,
                       env={**os.environ, "TERM": "xterm"})
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert (tmp_path / "tty.csv").read_bytes() == (tmp_path / "pipe.csv").read_bytes()
