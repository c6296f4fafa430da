"""
Chapter 4: the Plint TE77 reciprocating rig, base oil and SAE 10W-40
====================================================================

The built-in cases ``te77-base-oil`` and ``te77-10w40``: a tapered ring segment reciprocating on a flat liner
at 7.5 Hz under 75 N (a ``[rig]`` section instead of ``[engine]``: scotch-yoke motion, constant load, 20 °C).
The film and the cavitation of the two oils (thesis figures 4.2–4.8), their friction (4.12–4.13), and sweeps
of the frequency and the load (4.10–4.11, 4.17–4.18) with :func:`conjunct.sweeps.run_sweep`, the function
behind ``conjunct sweep``. The comparison with the thesis: :doc:`/cases` ("Built-in cases te77-base-oil and
te77-10w40" and "Parameter sweeps"); the model: :doc:`/guide/rigs`.

``CONJUNCT_FAST=1``: 50 nodes, 1° steps (the test suite); unset: the cases' 200 nodes, 0.25°.
"""

import os
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from conjunct import load_case, run_cycle
from conjunct.sweeps import run_sweep

FAST = os.environ.get("CONJUNCT_FAST", "") not in ("", "0")
SOLVER = ["solver.nodes=50", "solver.crank_step=1 deg"] if FAST else []

OILS = {"base oil": "te77-base-oil", "SAE 10W-40": "te77-10w40"}
runs = {oil: run_cycle(load_case(case, SOLVER)) for oil, case in OILS.items()}

# %%
# Film and friction over two strokes (figs 4.2, 4.12–4.13)
# --------------------------------------------------------
# The rig's crank angle runs over two cycles (0–720°): reversals at 180°, 360° and 540°. The less viscous base
# oil gives the thinner film and the higher friction.

fig, axes = plt.subplots(1, 3, figsize=(15, 4))
for oil, ds in runs.items():
    axes[0].plot(ds.crank_angle, ds.h_min * 1e6, label=oil)
    axes[1].plot(ds.crank_angle, ds.friction, label=oil)
    axes[2].plot(ds.crank_angle, ds.friction_coefficient, label=oil)
for ax, label in zip(axes, ("minimum film (µm)", "friction (N)", "friction coefficient")):
    ax.set(xlabel="crank angle (deg)", ylabel=label, xticks=np.arange(0, 721, 180))
    ax.grid(alpha=0.3)
    ax.legend()
fig.tight_layout()

# %%
# Cavitation across the face (figs 4.3–4.8)
# -----------------------------------------
# Elrod's fractional film content θ (1: full film, < 1: cavitated) along the ring at mid-stroke, just after
# the 360° reversal (the trailing-edge cavity has become the inlet bubble) and after the 540° reversal.

angles = (270.0, 360.25, 370.0, 540.5)
fig, axes = plt.subplots(1, len(angles), figsize=(15, 3.6), sharey=True)
for ax, angle in zip(axes, angles):
    for oil, ds in runs.items():
        ax.plot(ds.x * 1e3, ds.theta.sel(crank_angle=angle, method="nearest"), label=oil)
    ax.set(title=f"{angle:g}°", xlabel="x (mm)")
    ax.grid(alpha=0.3)
axes[0].set_ylabel("θ (film content)")
axes[0].legend()
fig.tight_layout()

# %%
# Frequency and load (figs 4.10–4.11, 4.17–4.18)
# ----------------------------------------------
# Two sweeps, each over both oils (``te77-10w40`` is ``te77-base-oil`` with another lubricant preset). The
# points run in this process (``serial=True``); without it they run on a local Dask cluster. ``sweep.dataset``
# has one dimension per varied key, with its SI value as coordinate.

oils = "lubricant.preset=base-oil-20c,sae10w40-20c"
with tempfile.TemporaryDirectory() as tmp:
    by_frequency = run_sweep("te77-base-oil", ["rig.frequency=5Hz,7.5Hz,10Hz", oils], Path(tmp) / "frequency",
                             overrides=SOLVER, serial=True).dataset.load()
    by_load = run_sweep("te77-base-oil", ["rig.load=50N,75N,100N", oils], Path(tmp) / "load",
                        overrides=SOLVER, serial=True).dataset.load()

fig, axes = plt.subplots(1, 2, figsize=(12, 4))
for ax, (key, ds, unit) in zip(axes, (("rig.frequency", by_frequency, "Hz"), ("rig.load", by_load, "N"))):
    for preset, style in (("base-oil-20c", "o-"), ("sae10w40-20c", "s--")):
        line = ds.sel({"lubricant.preset": preset})
        ax.plot(line[key], line.min_film * 1e6, style, label=f"{preset}: min film")
    ax.set(xlabel=f"{key} ({unit})", ylabel="minimum film (µm)")
    ax.grid(alpha=0.3)
    twin = ax.twinx()
    for preset, style in (("base-oil-20c", "o:"), ("sae10w40-20c", "s:")):
        line = ds.sel({"lubricant.preset": preset})
        twin.plot(line[key], line.peak_friction, style, color="C3", label=f"{preset}: peak |f|")
    twin.set_ylabel("peak friction (N)", color="C3")
    ax.legend(fontsize=7, loc="upper left")
    twin.legend(fontsize=7, loc="upper right")
fig.tight_layout()

# %%
# The numbers of the table in docs/cases.md ("Parameter sweeps")

for key, ds in (("rig.frequency", by_frequency), ("rig.load", by_load)):
    for value in ds[key].values:
        for preset in ds["lubricant.preset"].values:
            point = ds.sel({key: value, "lubricant.preset": preset})
            print(f"{key} = {value:g}, {preset}: min film {float(point.min_film) * 1e6:.3f} um, "
                  f"peak |f| {float(point.peak_friction):.2f} N")
