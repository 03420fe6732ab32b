"""The scripts of examples/python run, on small discs, and do what they say."""
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import dsem

EXAMPLES = pathlib.Path(os.environ.get("DSEM_SOURCE_DIR", pathlib.Path(__file__).parents[2])) / "examples" / "python"


def run_example(name, *args, cwd):
    env = dict(os.environ, PYTHONPATH=str(pathlib.Path(dsem.__file__).resolve().parents[1]))
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True, text=True, cwd=cwd,
                          env=env)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def test_the_load_cmod_picture(tmp_path):
    out = run_example("load_cmod.py", "--particles", "300", "--out", "b0.png", cwd=tmp_path)
    assert "peak" in out
    assert (tmp_path / "b0.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_beta_sweep_table(tmp_path):
    pytest.importorskip("pandas")
    out = run_example("beta_sweep.py", "--betas", "0,70", "--particles", "300", cwd=tmp_path)
    lines = out.strip().splitlines()
    assert lines[0].split()[:3] == ["beta_deg", "cmod_at_2kN_um", "opens"]
    # Opening at 0 degrees, closing at 70 (the paper's Table 3 signs).
    assert lines[1].split()[2] == "True" and lines[2].split()[2] == "False"


def test_the_stop_at_the_first_break_near_a_notch_tip(tmp_path):
    out = run_example("stop_near_notch.py", "--particles", "300", "--out", "first.bin", cwd=tmp_path)
    assert "caller" in out
    scene = dsem.load(str(tmp_path / "first.bin"))
    bonds = scene.bonds()
    broken = ~bonds["intact"]
    assert broken.any()
    half = float(scene.info["notch_half_length_m"])
    tips = np.array([[0.0, half, 0.0], [0.0, -half, 0.0]])  # beta = 0
    middle = scene.positions[bonds["bodies"][broken]].mean(axis=1)
    assert np.linalg.norm(middle[:, None, :] - tips[None, :, :], axis=2).min() <= 2e-3
