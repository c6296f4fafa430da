"""
Beyond chapter 2: the ring fed by the oil on the liner, and a hotter liner near TDC
===================================================================================

The thesis floods the ring's inlet at every step and keeps the whole cycle at 120 °C. The built-in case
``thesis-ch2-2000rpm-starved`` feeds the ring from a 1.5 µm film that the lower rings leave on the liner on
each down stroke, carries the oil the ring leaves behind, repeats cycles until the liner film is periodic,
and gives the liner 150 °C at the ring's TDC position and 100 °C at its BDC position. Against the flooded,
isothermal default case: the inlet is starved on most of every stroke (fill ratio well below one), and the
minimum film near the firing TDC is thinner (:doc:`/guide/starvation`, :doc:`/cases`, "Starved
lubrication and a liner temperature").

``CONJUNCT_FAST=1``: 50 nodes, 1° steps (the test suite); unset: the case's 200 nodes, 0.25°.
"""

import os

from conjunct import load_case, run_cycle
from conjunct.plotting.cycle import plot_liner_film, plot_starvation_comparison

FAST = os.environ.get("CONJUNCT_FAST", "") not in ("", "0")
SOLVER = ["solver.nodes=50", "solver.crank_step=1 deg"] if FAST else []

starved = run_cycle(load_case("thesis-ch2-2000rpm-starved", SOLVER))
flooded = run_cycle(load_case("thesis-ch2-2000rpm", SOLVER))

# %%
# The oil film on the liner over the cycle (the ring's face drawn over it) and the inlet fill ratio

liner = plot_liner_film(starved)

# %%
# Minimum film and friction, starved and hot near TDC against flooded and isothermal

comparison = plot_starvation_comparison(starved, flooded)

# %%
# The periodic state and the oil balance of the cycle

print(f"cycles to a periodic liner film: {starved.attrs['oil_cycles_to_periodicity']}")
for ds, what in ((flooded, "flooded"), (starved, "starved")):
    tdc = ds.sel(crank_angle=slice(340, 380))
    print(f"{what}: min film near firing TDC {float(tdc.h_min.min()) * 1e6:.3f} um, "
          f"peak |f| there {float(abs(tdc.friction).max()):.2f} N")
print("oil scraped per stroke (m^2 per m of circumference):", starved["oil_scraped"].values)
