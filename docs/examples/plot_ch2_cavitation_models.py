"""
Chapter 2: three cavitation models over the engine cycle
========================================================

The built-in case ``thesis-ch2-2000rpm`` (the chapter 2 engine at 2000 rpm) run with the three cavitation
models of the thesis: the transient, mass-conserving modified Elrod algorithm, the same without film history
(steady Elrod) and transient Reynolds with the Swift–Stieber condition (thesis figures 2.8, 2.9, 2.15–2.16).
How the numbers compare with the thesis: :doc:`/cases` ("Chapter 2 comparisons"); the model:
:doc:`/guide/ring-liner`.

With ``CONJUNCT_FAST=1`` in the environment the cycles run on a coarse grid (50 nodes, 1° steps): what the test
suite checks. Unset, they run at the case's settings (200 nodes, 0.25°), about a second each.
"""

import os

import matplotlib.pyplot as plt
import numpy as np

from conjunct import load_case, run_cycle

FAST = os.environ.get("CONJUNCT_FAST", "") not in ("", "0")
SOLVER = ["solver.nodes=50", "solver.crank_step=1 deg"] if FAST else []

MODELS = {"elrod": "transient mod. Elrod", "steady-elrod": "steady-state mod. Elrod",
          "swift-stieber": "transient Reynolds"}
runs = {m: run_cycle(load_case("thesis-ch2-2000rpm", [f"solver.cavitation={m}", *SOLVER])) for m in MODELS}


def window(ds, lo, hi):
    """The part of a cycle between two crank angles (deg)."""
    return ds.sel(crank_angle=slice(lo, hi))


# %%
# Minimum film (fig. 2.9)
# -----------------------
# The whole cycle, and zooms on the suction BDC (180°) and the firing TDC (360°): both transient models reach
# their minimum a few degrees after the reversal (the squeeze film), the steady model exactly at it.

fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for m, ds in runs.items():
    for ax, (lo, hi) in zip(axes, ((0, 720), (160, 200), (340, 380))):
        w = window(ds, lo, hi)
        ax.plot(w.crank_angle, w.h_min * 1e6, label=MODELS[m])
        ax.set_xlim(lo, hi)
for ax in axes:
    ax.set_xlabel("crank angle (deg)")
    ax.grid(alpha=0.3)
axes[0].set_ylabel("minimum film (µm)")
axes[0].legend()
fig.tight_layout()

# %%
# Pressure at mid-stroke (fig. 2.8)
# ---------------------------------
# The pressure across the ring face at the mid-stroke points A, B, C of the thesis (90°, 270°, 450°).

fig, axes = plt.subplots(1, 3, figsize=(13, 4))
for ax, a in zip(axes, (90.0, 270.0, 450.0)):
    for m, ds in runs.items():
        p = ds.pressure.sel(crank_angle=a, method="nearest")
        ax.plot(ds.x * 1e3, p / 1e6, label=MODELS[m])
    ax.set_title(f"{a:.0f}°")
    ax.set_xlabel("x (mm)")
    ax.grid(alpha=0.3)
axes[0].set_ylabel("pressure (MPa)")
axes[0].legend()
fig.tight_layout()

# %%
# Friction (figs 2.15–2.16)
# -------------------------
# Viscous and boundary (asperity) friction, and their sum: boundary friction dominates at the dead centres,
# viscous friction at mid-stroke.

fig, axes = plt.subplots(1, 2, figsize=(12, 4))
for m, ds in runs.items():
    axes[0].plot(ds.crank_angle, ds.friction_viscous, label=f"viscous, {MODELS[m]}")
    axes[0].plot(ds.crank_angle, ds.friction_boundary, "--", label=f"boundary, {MODELS[m]}")
    axes[1].plot(ds.crank_angle, ds.friction, label=MODELS[m])
for ax in axes:
    ax.set_xlabel("crank angle (deg)")
    ax.set_ylabel("friction (N)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
fig.tight_layout()

# %%
# The numbers quoted in docs/cases.md
# -----------------------------------

for m, ds in runs.items():
    t, b = window(ds, 340, 380), window(ds, 160, 200)
    print(f"{m:14s} min film near power TDC {float(t.h_min.min()) * 1e6:.3f} um at {float(t.h_min.idxmin()):.2f} deg; "
          f"near BDC {float(b.h_min.min()) * 1e6:.3f} um at {float(b.h_min.idxmin()):.2f} deg; "
          f"peak |f| {float(np.abs(ds.friction).max()):.2f} N; mean power {float(ds.power_loss.mean()):.2f} W; "
          f"largest inlet bubble after 360 deg {float(window(ds, 360, 400).inlet_bubble_length.max()) * 1e3:.3f} mm")
