"""A sweep over the notch angle, collected into a pandas table: the CMOD at
2 kN and its sign (opening or closing) per angle.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/beta_sweep.py --betas 0,30,70 --particles 300
"""
import argparse

import numpy as np
import pandas as pd

import dsem

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--betas", default="0,28,30,33,45,70", help="notch angles, degrees")
parser.add_argument("--particles", type=int, default=800)
parser.add_argument("--material", default="brisbane-tuff")
a = parser.parse_args()

rows = []
for beta in [float(b) for b in a.betas.split(",")]:
    scene = dsem.ccnbd(beta=beta, particles=a.particles, material=a.material)
    summary = scene.run(until_load=2000)
    h = scene.history()
    cmod = float(np.interp(2000.0, h["load_N"], h["cmod_m"]))
    rows.append({"beta_deg": beta, "cmod_at_2kN_um": cmod * 1e6, "opens": cmod > 0, "steps": scene.step,
                 "stop": summary["stop_reason"]})
table = pd.DataFrame(rows)
print(table.to_string(index=False))
