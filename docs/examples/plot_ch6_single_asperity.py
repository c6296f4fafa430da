"""
Chapter 6: a single asperity, from Hertz to adhesive elastoplastic contact
==========================================================================

One spherical asperity of thesis table 6.1 (R = 50 nm, Δγ = 0.1 J/m², z0 = 0.235 nm, τ_a = 0.8 GPa,
H = 5.1 GPa; E* = 69.4 GPa chosen for the Tabor parameter μ ≈ 0.2 the thesis quotes) against a flat: the
Hertz, JKR, DMT and Maugis–Dugdale equilibrium curves, the elastoplastic Jackson–Green and adhesive
Maugis–Dugdale models, friction with ploughing, the contact pressure and the adhesion map (thesis figures
6.10–6.20). The built-in case ``thesis-ch6-asperity`` is the same as ``conjunct asperity``; the comparison
with the thesis: :doc:`/cases` ("Single asperity"); the models: :doc:`/guide/single-asperity`.

Every curve takes well under a second; the example has no coarse mode.
"""

import numpy as np

from conjunct import Asperity, load_case, run_case
from conjunct.plotting import figures

# %%
# The asperity, its Tabor parameter and its pull-off loads
# --------------------------------------------------------
# SI units throughout: m, Pa, J/m², N.

asperity = Asperity(50e-9, 69.4e9, work_of_adhesion=0.1, equilibrium_spacing=0.235e-9, hardness=5.1e9,
                    shear_strength=0.8e9)
print(f"Tabor mu = {asperity.tabor:.3f}, Maugis lambda = {asperity.maugis_lambda:.3f}, "
      f"critical interference {asperity.critical_interference * 1e9:.3f} nm")
for model in ("jkr", "md", "dmt"):
    print(f"pull-off under load control, {model}: {asperity.pull_off(model, 'load') * 1e9:.1f} nN")

# %%
# A curve of one model is a Dataset along the equilibrium path (stable and unstable branches); `contact` gives
# the state at given approaches δ (m, positive into contact) along the path followed under displacement control.

md = asperity.curve("md")
state = asperity.contact(np.array([0.1e-9, 0.5e-9, 1e-9]), model="md")
print("MD at delta = 0.1, 0.5, 1 nm: load", np.round(state.load * 1e9, 1), "nN, contact radius",
      np.round(state.contact_radius * 1e9, 2), "nm")

# %%
# The thesis figures
# ------------------
# The case runs every model the parameters allow; ``conjunct.plotting.figures`` draws the figures that
# ``conjunct run thesis-ch6-asperity`` writes (dotted: unstable under displacement control).

ds = run_case(load_case("thesis-ch6-asperity"))
figs = figures(ds)
print(list(figs))
