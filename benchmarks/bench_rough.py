"""Benchmark: rough surfaces (issue 11 targets).

* a statistical (GW) curve of 200 separations with elastoplastic Maugis–Dugdale summits (thesis table 9.1,
  SR = 0.01; material of table 6.1): target < 50 ms;
* a 1024 × 1024 Weierstrass–Mandelbrot surface (table 9.2, L = 1 µm, L_s = 4 nm): target < 1 s;
* a fractal contact curve of 100 separations at 512 × 512 with elastoplastic Maugis–Dugdale islands, from a
  fresh surface (generation, islands, the single-asperity tables over radius, eq. 9.10 and the direct sums):
  target < 2 s;
* beside it, the boundary-element solution (ContactMechanics, free boundaries) of the same 512 × 512 surface,
  elastic and non-adhesive, for a few loads (it is not a target: the BEM is the exact reference the models
  approximate).

Best of several warm runs, and the first (cold) call. Writes benchmarks/results/rough.json; exits 1 if a
target is missed.
"""

from __future__ import annotations

import sys
import time
import warnings

import numpy as np

from _timing import best_of, write_results

TARGETS = {"statistical_200_s": 0.05, "fractal_1024_s": 1.0, "fractal_contact_100_at_512_s": 2.0}


def main() -> int:
    import dataclasses

    from conjunct import Asperity
    from conjunct.data.asperity import parameter_set
    from conjunct.physics.surfaces import FractalSurface, GaussianSurface

    params = {k: v for k, v in parameter_set("thesis-table-6.1").items() if k not in ("name", "source")}
    asp = Asperity(**params)
    results = {"targets_s": TARGETS, "warm_s": {}, "cold_s": {}}

    # statistical curve: 200 separations, elastoplastic MD
    gw = GaussianSurface(4.61e-9, 5.01e-8, 1.18e15)
    d = np.linspace(0.0, 20e-9, 200)
    fresh = dataclasses.replace(asp, poisson=0.3000001)  # a new Asperity: its curve is not cached yet
    t0 = time.perf_counter()
    gw.contact(d, fresh, model="md", elastoplastic=True)
    results["cold_s"]["statistical_200_s"] = time.perf_counter() - t0
    results["warm_s"]["statistical_200_s"] = best_of(lambda: gw.contact(d, asp, model="md", elastoplastic=True), 5)

    # 1024 x 1024 fractal surface
    def generate(seed=[0]):
        seed[0] += 1
        return FractalSurface(2.44, 9.46e-12, length=1e-6, cutoff=4e-9, seed=seed[0]).heights(1024)

    t0 = time.perf_counter()
    generate()
    results["cold_s"]["fractal_1024_s"] = time.perf_counter() - t0
    results["warm_s"]["fractal_1024_s"] = best_of(generate, 3)

    # fractal contact curve: 100 separations at 512 x 512, a fresh surface each time
    s = np.linspace(0.0, 12e-9, 100)

    def fractal_curve(seed=[100]):
        seed[0] += 1
        f = FractalSurface(2.44, 9.46e-12, length=1e-6, cutoff=4e-9, seed=seed[0])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)  # mu >= 1 for the largest islands
            return f.contact(s, asp, model="md", elastoplastic=True, resolution=512)

    t0 = time.perf_counter()
    fractal_curve()
    results["cold_s"]["fractal_contact_100_at_512_s"] = time.perf_counter() - t0
    results["warm_s"]["fractal_contact_100_at_512_s"] = best_of(fractal_curve, 3)

    # the BEM of the same 512 x 512 surface (elastic, non-adhesive), a few separations
    try:
        from ContactMechanics import make_system
        from SurfaceTopography import Topography
    except ModuleNotFoundError:
        results["bem"] = "ContactMechanics not installed"
    else:
        f = FractalSurface(2.44, 9.46e-12, length=1e-6, cutoff=4e-9, seed=101)
        z = f.heights(512) - f.heights(512).mean()
        system = make_system(Topography(z, (1e-6, 1e-6), periodic=False), young=asp.modulus)
        loads = []
        for sep in (2e-9, 5e-9, 8e-9):
            t0 = time.perf_counter()
            res = system.minimize_proxy(offset=-sep)
            loads.append({"separation_m": sep, "time_s": time.perf_counter() - t0, "iterations": int(res.nit),
                          "pressure_Pa": float(system.compute_normal_force()) / 1e-12,
                          "area_fraction": float(system.compute_contact_area()) / 1e-12})
        mean = float(np.mean([x["time_s"] for x in loads]))
        results["bem"] = {"grid": 512, "per_separation_s": loads, "mean_per_separation_s": mean,
                          "estimated_100_separations_s": 100 * mean}

    write_results("rough", results)
    missed = [k for k, target in TARGETS.items() if results["warm_s"][k] >= target]
    bem = results["bem"]
    bem_text = (f"; BEM 512^2 {bem['mean_per_separation_s']:.2f} s per separation "
                f"(~{bem['estimated_100_separations_s']:.0f} s for 100)" if isinstance(bem, dict) else f"; {bem}")
    print("   warm (cold) s: " + ", ".join(f"{k} {results['warm_s'][k]:.3f} ({results['cold_s'][k]:.3f}) "
                                          f"[target {TARGETS[k]:g}]" for k in TARGETS) + bem_text)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
