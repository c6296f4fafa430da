"""Benchmark: OZ–PY solvation pressure curves against the FMT-DFT solver feos (issue 5).

Targets: single-component p_s(h), 300 gaps 0.5σ–8σ, < 0.5 s; binary < 2 s; and at least
20× faster than feos (White-Bear FMT) computing the same single-component curve, both
measured in this run.  Times are wall-clock for a new HardSphereFluid (tables built
from scratch), best of 3, after one warm-up call that loads the cached numba kernels.
Writes benchmarks/results/films.json; exits 1 if a target is missed.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from _timing import best_of, write_results

from conjunct import HardSphereFluid
from conjunct.physics.films.fmt_reference import feos_available, feos_solvation_pressure

SIGMA = 1e-9
GAPS = np.linspace(0.5 * SIGMA, 8 * SIGMA, 300)
TARGETS = {"single_s": 0.5, "binary_s": 2.0, "speedup_vs_feos": 20.0}


def main() -> int:
    t0 = time.perf_counter()
    HardSphereFluid([SIGMA], [0.4]).between_walls(GAPS)  # warm-up: numba cache load / compile
    first_call = time.perf_counter() - t0
    single = best_of(lambda: HardSphereFluid([SIGMA], [0.4]).between_walls(GAPS), 3)
    binary = best_of(lambda: HardSphereFluid([0.5 * SIGMA, SIGMA], [0.2, 0.2],
                                             wall_adsorption=[10.0, 0.1]).between_walls(GAPS), 3)
    result = {"gaps": GAPS.size, "range_sigma": [0.5, 8.0], "first_call_s": first_call,
              "single_s": single, "binary_s": binary}
    ok = single < TARGETS["single_s"] and binary < TARGETS["binary_s"]
    if feos_available():
        t0 = time.perf_counter()
        fmt = feos_solvation_pressure(SIGMA, 0.4, GAPS)
        result["feos_single_s"] = time.perf_counter() - t0
        result["speedup_vs_feos"] = result["feos_single_s"] / single
        py = HardSphereFluid([SIGMA], [0.4]).between_walls(GAPS).solvation_pressure.values
        far = GAPS > 1.5 * SIGMA
        result["rms_difference_beyond_1.5sigma_MPa"] = float(np.sqrt(np.mean((py[far] - fmt[far]) ** 2)) / 1e6)
        ok = ok and result["speedup_vs_feos"] >= TARGETS["speedup_vs_feos"]
    else:
        result["feos_single_s"] = None
        result["note"] = "feos not installed: speed-up not measured"
        ok = False
    result["targets"] = TARGETS
    result["all_targets_met"] = bool(ok)
    write_results("films", result)
    speed = result.get("speedup_vs_feos")
    print(f"films: single {single * 1e3:.1f} ms, binary {binary * 1e3:.1f} ms (300 gaps); feos "
          f"{result['feos_single_s'] or float('nan'):.2f} s -> {speed or float('nan'):.0f}x; "
          f"targets {'met' if ok else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
