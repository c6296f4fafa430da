"""
Chapter 3: blow-by, the second-land pressure and new and worn rings
===================================================================

The built-in case ``crf450-7500rpm`` (Honda CRF450 at 7500 rpm, wide-open throttle): the pressure below the top
ring and behind it comes from the ring-pack gas-flow model (orifice flow between volumes, thesis eq. 3.1–3.3)
instead of a fixed fraction of the cylinder pressure. The new and the worn top ring at σ = 0.37 µm and 0.22 µm,
and the new ring with the scaled (chapter 2) land pressure: thesis figures 3.2 and 3.5–3.14. The comparison
with the thesis: :doc:`/cases` ("Built-in case crf450-7500rpm"); the model: :doc:`/guide/gas-flow`.

``CONJUNCT_FAST=1``: 50 nodes, 1° steps (the test suite); unset: the case's 200 nodes, 0.25°.
"""

import os

import matplotlib.pyplot as plt
import numpy as np

from conjunct import load_case, run_cycle

FAST = os.environ.get("CONJUNCT_FAST", "") not in ("", "0")
SOLVER = ["solver.nodes=50", "solver.crank_step=1 deg"] if FAST else []

VARIANTS = {
    "new, σ = 0.37 µm": [],
    "worn, σ = 0.37 µm": ["ring.profile=builtin:crf450-worn"],
    "new, σ = 0.22 µm": ["surface.roughness=0.22 um"],
    "worn, σ = 0.22 µm": ["ring.profile=builtin:crf450-worn", "surface.roughness=0.22 um"],
    "new, scaled land pressure": ["gas_flow.model=scaled"],
}
runs = {k: run_cycle(load_case("crf450-7500rpm", [*v, *SOLVER])) for k, v in VARIANTS.items()}
new, worn = runs["new, σ = 0.37 µm"], runs["worn, σ = 0.37 µm"]

# %%
# Cylinder and second-land pressure (figs 3.2, 3.12a)
# ---------------------------------------------------
# The predicted second-land pressure lags the cylinder pressure and exceeds it late in the expansion stroke
# (reverse blow-by); the chapter 2 model scales the cylinder pressure instead.

fig, axes = plt.subplots(1, 2, figsize=(12, 4))
axes[0].plot(new.crank_angle, new.cylinder_pressure / 1e6, label="cylinder (Wiebe model)")
axes[0].plot(new.crank_angle, new.land_pressure / 1e6, label="2nd land, predicted")
axes[0].plot(new.crank_angle, new.scaled_land_pressure / 1e6, "--", label="2nd land, scaled 25 %")
axes[1].plot(new.crank_angle, new.land_pressure / 1e6, label="2nd land, predicted")
axes[1].plot(new.crank_angle, new.cylinder_pressure / 1e6, label="cylinder")
axes[1].set_ylim(0, 1.0)
for ax in axes:
    ax.set(xlabel="crank angle (deg)", ylabel="pressure (MPa)")
    ax.grid(alpha=0.3)
    ax.legend()
fig.tight_layout()

# %%
# Minimum film and pressure (figs 3.5–3.7, 3.13)
# ----------------------------------------------
# The whole cycle, a zoom on the firing TDC, and the pressure across the face at 365°.

fig, axes = plt.subplots(1, 3, figsize=(15, 4))
for label, ds in runs.items():
    if "0.22" in label:
        continue
    axes[0].plot(ds.crank_angle, ds.h_min * 1e6, label=label)
    w = ds.sel(crank_angle=slice(340, 420))
    axes[1].plot(w.crank_angle, w.h_min * 1e6, label=label)
for ds, label in ((new, "new"), (worn, "worn")):
    p = ds.pressure.sel(crank_angle=365.0, method="nearest")
    axes[2].plot(ds.x * 1e3, p / 1e6, label=f"{label}, 365°")
axes[0].set(xlabel="crank angle (deg)", ylabel="minimum film (µm)")
axes[1].set(xlabel="crank angle (deg)", ylabel="minimum film (µm)")
axes[2].set(xlabel="x (mm)", ylabel="pressure (MPa)")
for ax in axes:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
fig.tight_layout()

# %%
# Boundary and total friction (figs 3.8–3.11, 3.14)
# -------------------------------------------------

fig, axes = plt.subplots(1, 2, figsize=(13, 4))
for label, ds in runs.items():
    axes[0].plot(ds.crank_angle, ds.friction_boundary, label=label)
    axes[1].plot(ds.crank_angle, ds.friction, label=label)
axes[0].set(xlabel="crank angle (deg)", ylabel="boundary friction (N)")
axes[1].set(xlabel="crank angle (deg)", ylabel="total friction (N)")
for ax in axes:
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()

# %%
# The numbers quoted in docs/cases.md
# -----------------------------------

print("variant: min film (um) at (deg); min film 340-420; peak |f_b| (N); peak |f_v| (N); power (W)")
for label, ds in runs.items():
    t = ds.sel(crank_angle=slice(340, 420))
    print(f"  {label:26s} {float(ds.h_min.min()) * 1e6:.3f} at {float(ds.h_min.idxmin()):.1f}; "
          f"{float(t.h_min.min()) * 1e6:.3f}; {float(np.abs(ds.friction_boundary).max()):.2f}; "
          f"{float(np.abs(ds.friction_viscous).max()):.2f}; {float(ds.power_loss.mean()):.1f}")
p2, pc = new.land_pressure.values, new.cylinder_pressure.values
a = new.crank_angle.values
above = a[(p2 > pc) & (a > 360)]
print(f"  second land above cylinder pressure from {above.min():.1f} deg; peak p2 "
      f"{p2.max() / 1e6:.3f} MPa at {a[p2.argmax()]:.1f} deg; blow-by {new.attrs['blow_by_l_per_min']:.2f} L/min")
for lo, hi in ((0, 180), (360, 540)):
    d = runs["new, scaled land pressure"].sel(crank_angle=slice(lo, hi)).h_min.mean()
    e = new.sel(crank_angle=slice(lo, hi)).h_min.mean()
    print(f"  mean film {lo}-{hi} deg: predicted {float(e) * 1e6:.3f} um, scaled {float(d) * 1e6:.3f} um")

