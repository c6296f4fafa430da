"""Benchmark: periodic ring-pack gas flow over one engine cycle (issue 3 target < 0.2 s).

For the Honda CRF450 ring pack (thesis table 3.1) driven by the built-in
``wiebe-crf450-7500rpm`` trace at 0.25° output resolution (2881 angles),
measures the wall time of ``ring_pack_flow`` — the whole periodic solution,
cycles iterated from p2 = p3 = p_cc until periodic to 1e-6 — best of 5 warm
runs, the time per integrated cycle, and the first (cold) call that may load
the numba cache. Also times 10^6 evaluations of ``orifice_mass_flow``.

Writes benchmarks/results/gasflow.json; exits 1 if the target is missed.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from _timing import best_of_with_result, write_results

TARGET_S = 0.2


def main() -> int:
    from conjunct.physics.combustion import builtin_trace
    from conjunct.cases.gas_flow import ring_pack_flow
    from conjunct.params.ring_pack import ring_pack
    from conjunct.physics.gasflow import orifice_mass_flow

    angle, pressure = builtin_trace("wiebe-crf450-7500rpm")
    pack = ring_pack("crf450-table-3.1")
    t0 = time.perf_counter()
    ring_pack_flow(angle, pressure, 7500.0, pack)
    cold = time.perf_counter() - t0
    warm, ds = best_of_with_result(lambda: ring_pack_flow(angle, pressure, 7500.0, pack), 5)
    cycles = int(ds.attrs["cycles_to_periodicity"])
    rng = np.random.default_rng(0)
    p_up, p_down = rng.uniform(5e4, 6e6, 10**6), rng.uniform(5e4, 6e6, 10**6)
    orifice_s, _ = best_of_with_result(lambda: orifice_mass_flow(p_up, p_down, 393.15, 2.5e-8), 3)
    results = {
        "case": "crf450-table-3.1, wiebe-crf450-7500rpm, 0.25 deg output, max step 0.05 deg, tolerance 1e-6",
        "output_angles": int(angle.size),
        "target_s": TARGET_S,
        "periodic_solution_warm_s": warm,
        "periodic_solution_cold_s": cold,
        "cycles_to_periodicity": cycles,
        "per_integrated_cycle_s": warm / cycles,
        "orifice_mass_flow_1e6_s": orifice_s,
        "blow_by_rate_L_per_min": float(ds.blow_by_rate),
    }
    write_results("gasflow", results)
    print(f"   ring-pack periodic solution {warm * 1e3:.1f} ms warm ({cold * 1e3:.0f} ms cold), "
          f"{cycles} cycles, {warm / cycles * 1e3:.2f} ms per cycle; 10^6 orifice flows "
          f"{orifice_s * 1e3:.0f} ms; target {TARGET_S:.1f} s")
    return 0 if warm < TARGET_S else 1


if __name__ == "__main__":
    sys.exit(main())
