"""Benchmark: single-asperity contact at 10⁶ approaches (issue 4 target < 1 s).

For the thesis table 6.1 asperity, measures the time to evaluate load, contact
radius and friction at 10⁶ random approaches with ``Asperity.contact`` for
Maugis–Dugdale (elastic and adhesive elastoplastic), JKR, Hertz and
Jackson–Green: best of 3 warm runs, and the first (cold) call that also solves
the normalised curve. Also times solving one Maugis–Dugdale curve and the
pull-off.

Writes benchmarks/results/asperity.json; exits 1 if a target is missed.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from _timing import best_of, write_results

TARGET_S = 1.0
N = 1_000_000


def main() -> int:
    from conjunct import Asperity
    from conjunct.data.asperity import parameter_set
    from conjunct.physics.asperity import maugis

    params = {k: v for k, v in parameter_set("thesis-table-6.1").items() if k not in ("name", "source")}
    rng = np.random.default_rng(4)
    cases = {"md": ("md", False), "md_elastoplastic": ("md", True), "jkr": ("jkr", False),
             "hertz": ("hertz", False), "jackson_green": ("hertz", True)}
    results = {"approaches": N, "target_s": TARGET_S, "warm_s": {}, "cold_s": {}}
    for name, (model, ep) in cases.items():
        asp = Asperity(**params)  # a fresh object: nothing cached for its curve
        approach = rng.uniform(-0.5e-9, 1.0e-9, N)
        t0 = time.perf_counter()
        asp.contact(approach, model, elastoplastic=ep)
        results["cold_s"][name] = time.perf_counter() - t0
        results["warm_s"][name] = best_of(lambda: asp.contact(approach, model, elastoplastic=ep), 3)
    maugis.md_curve.cache_clear()
    results["md_curve_solve_s"] = best_of(lambda: (maugis.md_curve.cache_clear(), maugis.md_curve(0.2314)), 3)
    results["md_pull_off_s"] = best_of(lambda: (maugis.md_curve.cache_clear(), maugis.md_pull_off(0.2314)), 3)

    write_results("asperity", results)
    worst = max(max(results["warm_s"].values()), max(results["cold_s"].values()))
    print("   10^6 approaches, warm (cold) s: " + ", ".join(
        f"{k} {results['warm_s'][k]:.3f} ({results['cold_s'][k]:.3f})" for k in cases)
        + f"; one MD curve {results['md_curve_solve_s'] * 1e3:.1f} ms; target {TARGET_S:.1f} s")
    return 0 if worst < TARGET_S else 1


if __name__ == "__main__":
    sys.exit(main())
