"""
Chapter 9 (§9.1–9.5): statistical and fractal rough surfaces against a flat
===========================================================================

Rough surfaces made of the single asperities of chapter 6: Greenwood–Williamson surfaces of Gaussian summit
heights (the three surfaces of thesis table 9.1, SR = 0.001, 0.01, 0.1) and Weierstrass–Mandelbrot fractal
surfaces whose contact islands follow the Yan–Komvopoulos size distribution (tables 9.2, fig. 9.5), with
Hertz or Maugis–Dugdale asperities, elastic or elastoplastic, dry or with the thin film of chapter 8: contact
pressure, real area and friction per unit nominal area against separation (thesis figures 9.5–9.26). The same
studies as ``conjunct rough --thesis-figures``; the comparison with the thesis: :doc:`/cases` ("Rough
surfaces"); the models: :doc:`/guide/rough-surfaces`.

``CONJUNCT_FAST=1``: the fractal surfaces sampled on 128 × 128 points (the test suite); unset: 512 × 512.
"""

import os
import warnings

import numpy as np

from conjunct import Asperity, FractalSurface, GaussianSurface
from conjunct.cases.rough_contact import thesis_studies
from conjunct.plotting.rough_surface import thesis_figures

FAST = os.environ.get("CONJUNCT_FAST", "") not in ("", "0")
RESOLUTION = 128 if FAST else 512

# %%
# Two surfaces and one material
# -----------------------------
# SI units: the Gaussian surface of table 9.1 at SR = 0.01 (σ of the summit heights, summit radius, summits
# per m²) and the fractal surface of table 9.2 (D, G in m, sample length and cut-off in m); the material of
# table 6.1 (the asperity radius is replaced by each summit's or island's).

material = Asperity(50e-9, 69.4e9, work_of_adhesion=0.1, hardness=5.1e9, shear_strength=0.8e9)
gaussian = GaussianSurface(4.61e-9, 5.01e-8, 1.18e15)
fractal = FractalSurface(2.44, 9.46e-12, length=1e-6, cutoff=4e-9, seed=1)
print(f"fractal surface: rms height {fractal.rms_height * 1e9:.2f} nm (eq. 9.5)")

separation = np.linspace(0.0, 12e-9, 7)  # m: from the mean summit height (GW), from the mean plane (fractal)
with warnings.catch_warnings():
    warnings.simplefilter("ignore", UserWarning)  # Tabor mu > 1 on the largest islands, stated in docs/cases.md
    gw = gaussian.contact(separation, material, model="md", elastoplastic=True)
    wm = fractal.contact(separation, material, model="md", elastoplastic=True, resolution=RESOLUTION)
for name, ds in (("Gaussian, SR = 0.01", gw), ("fractal, table 9.2", wm)):
    print(f"{name}: pressure {np.round(ds.pressure.values / 1e6, 3)} MPa")
    print(f"{' ' * len(name)}  real area fraction {np.round(ds.area_fraction.values, 4)}")

# %%
# The thesis figures
# ------------------
# ``thesis_studies`` returns one Dataset per group of figures (over ``curve`` and ``separation``);
# ``thesis_figures`` draws figures 9.5–9.26.

with warnings.catch_warnings():
    warnings.simplefilter("ignore", UserWarning)
    studies = thesis_studies(resolution=RESOLUTION)
for name, ds in studies.items():
    print(name, [str(c) for c in ds.curve.values] if "curve" in ds.dims else dict(ds.sizes))
figs = thesis_figures(studies)
