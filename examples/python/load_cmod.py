"""The load-CMOD curve of a CCNBD test to failure, drawn with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/load_cmod.py --beta 0 --particles 800 --out b0.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import dsem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--beta", type=float, default=0.0, help="notch angle, degrees")
parser.add_argument("--particles", type=int, default=800)
parser.add_argument("--material", default="brisbane-tuff")
parser.add_argument("--out", default="load_cmod.png")
a = parser.parse_args()

scene = dsem.ccnbd(beta=a.beta, particles=a.particles, material=a.material)
summary = scene.run(until_failure=True)
h = scene.history()
fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(h["cmod_m"] * 1e6, h["load_N"] / 1e3)
ax.set_xlabel("CMOD (um)")
ax.set_ylabel("load (kN)")
ax.set_title(f"CCNBD, beta = {a.beta:g} deg: peak {summary['peak_load_N'] / 1e3:.2f} kN")
fig.tight_layout()
fig.savefig(a.out, dpi=120)
print(f"peak {summary['peak_load_N']:.0f} N, {summary['stop_reason']}; picture {a.out}")
