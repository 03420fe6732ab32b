"""The Python module against the command line: the same scenes, the same
bits, the command's refusals, the stop rules, interruption, the arrays'
shapes and units, and the engines' fields by their scene-file names."""
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import dsem

DSEM = os.environ.get("DSEM_BINARY", "dsem")
SMALL = dict(particles=150, material="brisbane-tuff-eq2", threads=1)


def run_cli(*args):
    done = subprocess.run([DSEM, *args], capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return done


def test_a_scene_from_flags_is_the_scene_the_command_writes(tmp_path):
    scene = dsem.ccnbd(beta=30, **SMALL)
    scene.save(str(tmp_path / "py.xml"))
    run_cli("ccnbd", "--beta", "30", "--particles", "150", "--material", "brisbane-tuff-eq2", "--threads", "1",
            "-o", str(tmp_path / "cli.xml"))
    assert (tmp_path / "py.xml").read_bytes() == (tmp_path / "cli.xml").read_bytes()


def test_a_run_in_python_gives_the_bits_of_dsem_run(tmp_path):
    scene = dsem.ccnbd(**SMALL)
    scene.save(str(tmp_path / "s.bin"))
    summary = scene.run(until_load=500)
    assert summary["exit_status"] == 0
    run_cli("run", str(tmp_path / "s.bin"), "--until-load", "500", "--no-vtk", "--no-pictures", "--quiet",
            "--out", str(tmp_path / "r"))
    cli = dsem.load(str(tmp_path / "r" / "final.bin"))
    assert cli.step == scene.step > 0
    for name in ("positions", "velocities", "angular_velocities", "orientations"):
        assert np.array_equal(getattr(cli, name), getattr(scene, name)), name
    assert np.array_equal(cli.bonds()["eps_n"], scene.bonds()["eps_n"])
    # The history as the command wrote it (history.csv, in %.17g) and as Python holds it.
    written = np.genfromtxt(tmp_path / "r" / "history.csv", delimiter=",", names=True)
    history = scene.history()
    for column in ("step", "load_N", "cmod_m", "platen_disp_m"):
        assert np.array_equal(written[column], history[column]), column


def test_the_arrays_have_their_shapes_units_and_kinds():
    scene = dsem.ccnbd(**SMALL)
    n = len(scene)
    assert scene.positions.shape == (n, 3) and scene.positions.dtype == np.float64
    assert scene.orientations.shape == (n, 4)
    assert np.allclose(np.linalg.norm(scene.orientations, axis=1), 1.0)
    # Views: read-only, and they follow the scene as it runs.
    view = scene.positions
    assert not view.flags.writeable
    before = view.copy()
    scene.run(steps=50)
    assert not np.array_equal(view, before)
    # Positions in metres: every body within the 75 mm disc or its platens.
    assert np.abs(view[:, 0]).max() < 0.075
    bonds = scene.bonds()
    assert bonds["bodies"].shape == (len(bonds["eps_n"]), 2)
    assert bonds["intact"].all() and (bonds["break_step"] == -1).all()
    assert (bonds["area_m2"] > 0).all() and (bonds["length_m"] > 0).all()
    history = scene.history()
    assert set(history) >= {"step", "time_s", "platen_disp_m", "load_N", "cmod_m"}
    assert (np.diff(history["step"]) > 0).all()
    assert scene.contacts()["bodies"].shape[1] == 2


def test_bad_input_is_refused_with_the_commands_message():
    with pytest.raises(ValueError, match=r"--kn must be > 0"):
        dsem.ccnbd(kn=-1e7, **SMALL)
    with pytest.raises(ValueError, match=r"--beta"):
        dsem.ccnbd(beta="steep", **SMALL)
    with pytest.raises(ValueError, match="no engine type"):
        dsem.ccnbd(**SMALL).insert_engine(0, "NoSuchEngine")
    with pytest.raises(ValueError):
        dsem.load("/nonexistent/scene.xml")
    with pytest.raises(ValueError, match="every"):
        dsem.ccnbd(**SMALL).run(steps=10, callback=lambda s: False, every=0)


def test_the_engines_fields_are_read_and_set_by_their_scene_file_names():
    scene = dsem.ccnbd(**SMALL)
    types = [e.type for e in scene.engines]
    assert "PlatenLoader" in types and "HistoryRecorder" in types
    loader = scene.engines[types.index("PlatenLoader")]
    assert "period" in loader.fields
    recorder = scene.engines[types.index("HistoryRecorder")]
    recorder["row_every"] = 7
    assert recorder["row_every"] == 7
    with pytest.raises(ValueError, match="period"):
        loader["period"] = 0
    assert loader["period"] == 1  # the refused value was put back
    with pytest.raises(KeyError):
        loader["no_such_field"]
    with pytest.raises(TypeError):
        recorder["rows"]  # internal state
    scene.insert_engine(0, "VtkRecorder")
    assert scene.engines[0].type == "VtkRecorder"
    scene.remove_engine(0)
    assert [e.type for e in scene.engines] == types


def test_a_callback_stops_the_run():
    scene = dsem.ccnbd(**SMALL)
    seen = []

    def stop_at_200(s):
        seen.append(s.step)
        return s.step >= 200

    summary = scene.run(until_failure=True, callback=stop_at_200, every=50)
    assert seen == [50, 100, 150, 200]
    assert scene.step == 200
    assert summary["exit_status"] == 0 and "caller" in summary["stop_reason"]


def test_an_exception_in_the_callback_stops_the_run_and_propagates(tmp_path):
    scene = dsem.ccnbd(**SMALL)

    def interrupt(s):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        scene.run(until_failure=True, callback=interrupt, every=20)
    assert scene.step == 20
    scene.save(str(tmp_path / "after.xml"))
    assert dsem.load(str(tmp_path / "after.xml")).step == 20


def test_ctrl_c_stops_a_run_cleanly_and_the_scene_stays_saveable(tmp_path):
    scene = dsem.ccnbd(particles=800, material="brisbane-tuff-eq2", threads=1)
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        scene.run(until_failure=True)
    timer.join()
    assert scene.step > 0
    scene.save(str(tmp_path / "stopped.bin"))
    again = dsem.load(str(tmp_path / "stopped.bin"))
    assert np.array_equal(again.positions, scene.positions)
    # Python's own Ctrl-C handling is back: a SIGINT now is a KeyboardInterrupt here.
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)


def test_the_three_scene_formats_round_trip(tmp_path):
    scene = dsem.ccnbd(**SMALL)
    scene.run(steps=30)
    for name in ("s.xml", "s.xml.gz", "s.bin"):
        scene.save(str(tmp_path / name))
        back = dsem.load(str(tmp_path / name))
        assert back.step == 30
        assert np.array_equal(back.positions, scene.positions), name


def test_a_run_writes_its_folder_on_request(tmp_path):
    scene = dsem.ccnbd(**SMALL)
    scene.run(until_load=300, out=str(tmp_path / "r"), vtk=True)
    for name in ("history.csv", "cracks.csv", "summary.json", "final.bin", "scene.pvd", "scene.pvsm"):
        assert (tmp_path / "r" / name).exists(), name


def test_ucs_and_brazilian_build():
    assert len(dsem.ucs(particles=200)) > 200
    assert len(dsem.brazilian(particles=150)) > 150


def test_the_scene_cannot_be_changed_while_it_runs():
    scene = dsem.ccnbd(**SMALL)

    def change(s):
        s.remove_engine(0)

    with pytest.raises(RuntimeError, match="running"):
        scene.run(steps=100, callback=change, every=10)
    assert scene.step == 10
    assert len(scene.engines) > 0 and scene.engines[0].type == "ForceResetter"


def test_an_engine_handle_follows_its_engine_when_the_list_changes():
    scene = dsem.ccnbd(**SMALL)
    loader = next(e for e in scene.engines if e.type == "PlatenLoader")
    scene.insert_engine(0, "VtkRecorder")
    assert loader.type == "PlatenLoader"
    scene.remove_engine(0)
    assert loader.type == "PlatenLoader"


def test_a_run_into_a_used_folder_keeps_the_earlier_results(tmp_path):
    out = tmp_path / "r"
    dsem.ccnbd(**SMALL).run(until_load=200, out=str(out))
    dsem.ccnbd(**SMALL).run(until_load=300, out=str(out))
    assert (out / "earlier-1" / "history.csv").exists()
    assert (out / "history.csv").exists()
