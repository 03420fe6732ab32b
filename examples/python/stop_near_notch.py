"""A stop rule of one's own: run the CCNBD test until the first bond breaks
within 2 mm of a notch tip, then save the scene there.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/stop_near_notch.py --particles 800 --out first.bin
"""
import argparse
import math

import numpy as np

import dsem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--beta", type=float, default=0.0)
parser.add_argument("--particles", type=int, default=800)
parser.add_argument("--material", default="brisbane-tuff")
parser.add_argument("--radius", type=float, default=2e-3, help="m from a notch tip")
parser.add_argument("--out", default="first_break_at_tip.bin")
a = parser.parse_args()

scene = dsem.ccnbd(beta=a.beta, particles=a.particles, material=a.material)
half = float(scene.info["notch_half_length_m"])
beta = math.radians(float(scene.info["beta_deg"]))
# The notch runs along (-sin beta, cos beta) through the disc's centre: the
# loading axis y at beta = 0 (specimens/DiscMesh.cpp, notchFrame).
tips = np.array([[-s * half * math.sin(beta), s * half * math.cos(beta), 0.0] for s in (1, -1)])


def broke_near_a_tip(s):
    bonds = s.bonds()
    broken = ~bonds["intact"]
    if not broken.any():
        return False
    ends = s.positions[bonds["bodies"][broken]]  # (broken, 2, 3)
    middle = ends.mean(axis=1)
    nearest = np.linalg.norm(middle[:, None, :] - tips[None, :, :], axis=2).min()
    return bool(nearest <= a.radius)


summary = scene.run(until_failure=True, callback=broke_near_a_tip, every=100)
scene.save(a.out)
print(f"{summary['stop_reason']}; load {scene.history()['load_N'][-1]:.0f} N; scene saved to {a.out}")
