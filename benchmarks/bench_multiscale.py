"""Benchmark: the multi-scale friction model in the ring–liner cycle (issue 12 targets).

* the multi-scale asperity table of ``thesis-ch9-multiscale`` (table 9.3 surface at 512², elastoplastic
  Maugis–Dugdale islands, the §8.4 binary fluid, 512 nodes) built from scratch — a new surface and a new
  island material each time, so that no single-asperity curve is cached: target < 2 s (best of 5), and the
  first build in the process (which also solves the fluid's OZ–PY equations once);
* the cycle solver time (720°, 200 nodes, 0.25°) of the same case with the multi-scale table and with
  Greenwood–Tripp (``friction.model=greenwood-tripp``), timed alternately in the same run, best of 3 each:
  target multiscale ≤ 1.5 × Greenwood–Tripp.

The first build in the process is reported too; under ``make bench`` it follows ``bench_cycle``, which
clears the numba cache, so it includes compiling the single-asperity kernels (about 8 s).

Writes benchmarks/results/multiscale.json; exits 1 if a target is missed.
"""

from __future__ import annotations

import dataclasses
import os
import sys
import time

from _timing import write_results

TARGETS = {"table_build_s": 2.0, "cycle_time_ratio": 1.5}


def main() -> int:
    from conjunct.cases.engine_cycle import run_cycle, solvation_law
    from conjunct.io.case_file import load_case
    from conjunct.params.friction import FRACTAL_GAMMA, FRACTAL_RESOLUTION, FRACTAL_RIDGES, FRACTAL_SEED, TABLE_POINTS
    from conjunct.physics.mixed.multiscale import MultiscaleSurface
    from conjunct.physics.surfaces import FractalSurface

    case = load_case("thesis-ch9-multiscale")
    f = case.friction

    def build(k: int):
        surface = FractalSurface(f.fractal_dimension, f.fractal_roughness, length=f.length, cutoff=f.cutoff,
                                 gamma=FRACTAL_GAMMA, ridges=FRACTAL_RIDGES, seed=FRACTAL_SEED)
        material = dataclasses.replace(f.asperity(case.surface.modulus), poisson=f.poisson - 1e-9 * k)
        t0 = time.perf_counter()
        MultiscaleSurface(surface, material, model=f.asperity_model, elastoplastic=f.elastoplastic,
                          solvation=solvation_law(f.solvation), solvation_cutoff=f.solvation_cutoff,
                          resolution=FRACTAL_RESOLUTION, points=TABLE_POINTS).table()
        return time.perf_counter() - t0

    t0 = time.perf_counter()
    solvation_law(f.solvation)
    first = build(0) + (time.perf_counter() - t0)  # the first build, fluid included
    warm = min(build(k) for k in range(1, 6))

    gt = load_case("thesis-ch9-multiscale", ["friction.model=greenwood-tripp"])
    run_cycle(gt), run_cycle(case)  # compile / load the kernels, build the tables
    times = {"greenwood-tripp": [], "multiscale": []}
    steps = {}
    for _ in range(3):
        for label, c in (("greenwood-tripp", gt), ("multiscale", case)):
            ds = run_cycle(c)
            times[label].append(ds.attrs["solver_time_s"])
            steps[label] = (float(ds.newton_iterations.mean()), int(ds.converged.sum()), int(ds.converged.size))
    best = {k: min(v) for k, v in times.items()}
    ratio = best["multiscale"] / best["greenwood-tripp"]
    figures = {
        "case": case.name,
        "table_build_s": warm,
        "table_build_first_in_process_s": first,
        "table_build_target_s": TARGETS["table_build_s"],
        "table_nodes": TABLE_POINTS,
        "surface_resolution": FRACTAL_RESOLUTION,
        "cycle_solver_s": best,
        "cycle_solver_all_runs_s": times,
        "cycle_time_ratio": ratio,
        "cycle_time_ratio_target": TARGETS["cycle_time_ratio"],
        "newton_iterations_mean": {k: v[0] for k, v in steps.items()},
        "converged_steps": {k: f"{v[1]}/{v[2]}" for k, v in steps.items()},
        "cpu_count": os.cpu_count(),
    }
    write_results("multiscale", figures)
    print(f"   table {warm:.3f} s (target 2 s; the first in this process, with the fluid's OZ-PY solve and any "
          f"numba compilation left by a cleared cache, {first:.3f} s); cycle solver multiscale "
          f"{best['multiscale']:.3f} s vs Greenwood-Tripp {best['greenwood-tripp']:.3f} s: ratio {ratio:.2f} "
          f"(target 1.5); Newton {steps['multiscale'][0]:.2f} vs {steps['greenwood-tripp'][0]:.2f} per step")
    ok = warm < TARGETS["table_build_s"] and ratio <= TARGETS["cycle_time_ratio"]
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
