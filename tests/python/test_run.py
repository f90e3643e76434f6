"""Runs from Python: the same files as the CLI's, results as numpy arrays."""

import json
import os
import signal
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import packsim
from conftest import HSP, cli


@pytest.fixture(scope="module")
def py_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("py") / "hsp30"
    calls = []
    run = packsim.run(packsim.Scenario.load(HSP, overrides={"particles.count": 30}), out=out,
                      progress=lambda placed, t_s: calls.append((placed, t_s)))
    return run, calls


def test_a_run_from_python_writes_the_cli_run_byte_for_byte(py_run, small_run_dir):
    run, _ = py_run
    for name in ["packing.dump", "timeseries.csv", "scenario.resolved.toml", "vacancies.csv", "efficiency.csv",
                 "fcc_vs_height.csv"]:
        assert (small_run_dir / name).read_bytes() == open(os.path.join(run.dir, name), "rb").read(), name


def test_the_summary_is_summary_json_and_differs_from_the_cli_only_in_wall_time(py_run, small_run_dir):
    run, _ = py_run
    with open(os.path.join(run.dir, "summary.json")) as f:
        assert run.summary == json.load(f)
    cli_summary = json.loads((small_run_dir / "summary.json").read_text())
    for key in ["status", "particles", "steps", "simulated_seconds", "analysis", "settings"]:
        assert run.summary[key] == cli_summary[key], key
    assert run.analysis == run.summary["analysis"]
    assert run.status == "settled" and run.exit_status == 0


def test_arrays_have_the_documented_shapes_dtypes_and_units(py_run):
    run, _ = py_run
    n = 30
    assert run.positions.shape == (n, 3) and run.positions.dtype == np.float64
    assert run.quaternions.shape == (n, 4) and run.quaternions.dtype == np.float64
    assert run.radii.shape == (n,) and run.half_extents.shape == (n, 3)
    assert run.types.shape == (n,) and run.types.dtype == np.int32
    assert run.ids.dtype == np.int64 and list(run.ids) == list(range(1, n + 1))
    # Metres: 5 mm spheres in a 0.15 m HSP, apex at the origin, z up.
    np.testing.assert_array_equal(run.radii, 0.0025)
    assert np.all(run.positions[:, 2] > 0) and np.all(run.positions[:, 2] < 0.15)
    # Unit quaternions to float Bullet's precision (2^-23 = 1.2e-7 per component).
    np.testing.assert_allclose(np.linalg.norm(run.quaternions, axis=1), 1, rtol=0, atol=3e-7)
    np.testing.assert_array_equal(run.half_extents, 0)
    # The labels are packing.dump's analysis columns.
    assert set(run.labels) >= {"structure", "interior", "node_distance_d"}
    assert run.labels["structure"].shape == (n,)


def test_the_arrays_are_the_packing_dump(py_run):
    run, _ = py_run
    dump = packsim.read_dump(os.path.join(run.dir, "packing.dump"))
    np.testing.assert_array_equal(dump.positions, run.positions)
    np.testing.assert_array_equal(dump.quaternions, run.quaternions)
    for name, values in run.labels.items():
        np.testing.assert_array_equal(dump.columns[name], values)


def test_progress_reports_placed_particles_and_simulated_time(py_run):
    run, calls = py_run
    assert len(calls) >= 2
    placed = [p for p, _ in calls]
    times = [t for _, t in calls]
    assert placed == sorted(placed) and times == sorted(times)
    assert calls[-1] == (30, run.summary["simulated_seconds"])


def test_out_none_leaves_no_directory(tmp_path, monkeypatch):
    monkeypatch.setenv("TMPDIR", str(tmp_path))
    import tempfile
    monkeypatch.setattr(tempfile, "tempdir", None)
    run = packsim.run(packsim.Scenario.load(HSP, overrides={"particles.count": 5}))
    assert run.dir is None and run.positions.shape == (5, 3)
    assert list(tmp_path.iterdir()) == []


def test_an_existing_directory_is_kept_unless_force(py_run):
    run, _ = py_run
    s = packsim.Scenario.load(HSP, overrides={"particles.count": 30})
    with pytest.raises(packsim.InputError) as e:
        packsim.run(s, out=run.dir)
    assert "--force" in str(e.value) or "exists" in str(e.value)


def test_bad_scenario_raises_before_anything_is_written(tmp_path):
    out = tmp_path / "never"
    with pytest.raises(packsim.InputError) as e:
        packsim.run(packsim.Scenario.load(HSP, overrides={"particles.diameter": -1}), out=out)
    assert "particles.diameter" in str(e.value)
    assert not out.exists()


def test_an_exception_in_progress_stops_the_run_cleanly(tmp_path):
    def fail(placed, t_s):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        packsim.run(packsim.Scenario.load(HSP, overrides={"particles.count": 200}), out=tmp_path / "r", progress=fail)
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    frame = packsim.read_dump(tmp_path / "r" / "packing.dump")
    assert 0 < len(frame) < 200


def test_ctrl_c_stops_the_run_like_the_cli_and_it_resumes_to_the_same_end(tmp_path, small_run_dir):
    # In a child interpreter: SIGINT arrives while C++ runs, as Ctrl-C on a terminal would.
    script = textwrap.dedent(f"""
        import os, signal, packsim
        s = packsim.Scenario.load({str(HSP)!r}, overrides={{"particles.count": 30, "output.checkpoint_every": 1,
                                                            "output.checkpoint_interval": 0}})
        def progress(placed, t_s):
            if placed >= 10:
                os.kill(os.getpid(), signal.SIGINT)
        try:
            packsim.run(s, out={str(tmp_path / "r")!r}, progress=progress)
        except KeyboardInterrupt:
            print("KeyboardInterrupt")
    """)
    child = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert child.returncode == 0, child.stderr
    assert child.stdout.strip() == "KeyboardInterrupt"
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["exit_status"] == 130
    stopped = packsim.read_dump(tmp_path / "r" / "packing.dump")
    assert 10 <= len(stopped) < 30
    # Resumed, it ends as the uninterrupted run of the same scenario (checkpoints change no result).
    resumed = packsim.resume(tmp_path / "r")
    assert resumed.status == "settled"
    uninterrupted = cli_dump(tmp_path / "u")
    assert open(os.path.join(resumed.dir, "packing.dump"), "rb").read() == uninterrupted


def cli_dump(out):
    cli("run", HSP, "--set", "particles.count=30", "--set", "output.checkpoint_every=1", "--set",
        "output.checkpoint_interval=0", "--out", out)
    return (out / "packing.dump").read_bytes()


def test_load_run_reads_a_cli_run(small_run_dir):
    run = packsim.load_run(small_run_dir)
    assert run.status == "settled" and run.positions.shape == (30, 3)
    assert run.summary == json.loads((small_run_dir / "summary.json").read_text())
    np.testing.assert_array_equal(run.positions, packsim.read_dump(small_run_dir / "packing.dump").positions)


def test_a_double_precision_scenario_is_handed_to_packsim_double(tmp_path):
    s = packsim.Scenario.load(HSP, overrides={"particles.count": 5, "solver.precision": "double"})
    run = packsim.run(s, out=tmp_path / "d")
    assert run.summary["bullet_precision"] == "double"
    cli("run", HSP, "--set", "particles.count=5", "--set", "solver.precision=\"double\"", "--out", tmp_path / "c")
    assert (tmp_path / "d" / "packing.dump").read_bytes() == (tmp_path / "c" / "packing.dump").read_bytes()


def test_other_python_threads_run_while_a_run_works(tmp_path):
    import threading
    ticks, stop = [0], threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1

    thread = threading.Thread(target=count)
    thread.start()
    try:
        run = packsim.run(packsim.Scenario.load(HSP, overrides={"particles.count": 60}), out=tmp_path / "r")
    finally:
        stop.set()
        thread.join()
    assert run.summary["wall_seconds"] > 0.2
    # A thread holding no GIL counts millions of times a second; with the GIL held by the run it
    # would get only the 5 ms switch slices of the 50 ms polls.
    assert ticks[0] > 100000, ticks[0]


def test_sigint_from_outside_while_cpp_works_stops_the_run(tmp_path):
    script = textwrap.dedent(f"""
        import sys, packsim
        s = packsim.Scenario.load({str(HSP)!r}, overrides={{"particles.count": 400}})
        def progress(placed, t_s):
            if placed >= 3:
                print("running", flush=True)
        try:
            packsim.run(s, out={str(tmp_path / "r")!r}, progress=progress)
            print("finished")
        except KeyboardInterrupt:
            print("KeyboardInterrupt")
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "running"
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=120)
    assert out.strip().splitlines()[-1] == "KeyboardInterrupt"
    summary = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    assert (tmp_path / "r" / "checkpoint.txt").exists()  # resumable


@pytest.mark.parametrize("scenario, overrides", [
    ("corner-dice.toml", ["particles.count=4"]),
    ("hsp-spheres.toml", ["particles.count=12", "vibration.amplitude=0.001", "vibration.frequency=30"]),
])
def test_dice_and_shaken_runs_from_python_are_the_cli_runs(tmp_path, scenario, overrides):
    path = HSP.parent / scenario
    args = []
    for o in overrides:
        args += ["--set", o]
    cli("run", path, *args, "--out", tmp_path / "cli")
    pairs = dict(o.split("=") for o in overrides)
    run = packsim.run(packsim.Scenario.load(path, overrides={k: float(v) if "." in v else int(v) for k, v in pairs.items()}),
                      out=tmp_path / "py")
    for name in ["packing.dump", "timeseries.csv"]:
        assert (tmp_path / "cli" / name).read_bytes() == (tmp_path / "py" / name).read_bytes(), name


def test_a_refused_run_leaves_the_folder_as_it_was(py_run):
    run, _ = py_run
    before = {p: os.stat(os.path.join(run.dir, p)).st_mtime_ns for p in os.listdir(run.dir)}
    with pytest.raises(packsim.InputError):
        packsim.run(packsim.Scenario.load(HSP, overrides={"particles.count": 30}), out=run.dir)
    assert {p: os.stat(os.path.join(run.dir, p)).st_mtime_ns for p in os.listdir(run.dir)} == before


def test_a_run_keeps_its_scenario_even_without_its_folder(tmp_path):
    s = packsim.Scenario.load(HSP, overrides={"particles.count": 15})
    kept = packsim.run(s, out=tmp_path / "kept")
    gone = packsim.run(s)
    assert gone.dir is None
    assert gone.scenario.to_toml() == (tmp_path / "kept" / "scenario.resolved.toml").read_text()
    # Drawn in its container, as the run whose folder stayed; without it the picture differs.
    with_walls = packsim.render(gone, size=(80, 60), supersample=1)
    np.testing.assert_array_equal(with_walls, packsim.render(kept, size=(80, 60), supersample=1))
    bare = packsim.render(gone.frame, size=(80, 60), supersample=1)
    assert not np.array_equal(with_walls, bare)
    # And analysed in it: the run's own analysis.
    assert packsim.analyze(gone).measures == gone.analysis


def test_a_scenario_pickles_for_other_processes():
    import pickle
    s = packsim.Scenario.load(HSP, overrides={"feed.batch": 3})
    t = pickle.loads(pickle.dumps(s))
    assert t.to_toml() == s.to_toml() and t.overrides == {"feed.batch": 3}
