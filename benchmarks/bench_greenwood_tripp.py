"""Benchmark: Greenwood–Tripp evaluators, the asperity table and the built-in pressure traces.

Targets: a built-in trace computed in < 50 ms (first call, uncached); the numba
table lookup of F_n and the asperity-table lookup of W_a/A and dW_a/dh (what the
Elrod kernel calls per node) each < 100 ns per call inside a kernel. Writes
benchmarks/results/bench_greenwood_tripp.json.
"""

from __future__ import annotations

import sys
import time

import numba
import numpy as np

from _timing import best_of, write_results

from conjunct.physics import combustion
from conjunct.physics.mixed import (
    greenwood_tripp,
    greenwood_tripp_asperity_table,
    greenwood_tripp_interp,
    greenwood_tripp_table,
)
from conjunct.physics.mixed.asperity_table import asperity_pressure

TRACE_TARGET_S = 0.050
LOOKUP_TARGET_NS = 100.0


@numba.njit(cache=True)
def _sum_lookups(lam, lam0, dlam, logs):
    total = 0.0
    for x in lam:
        total += greenwood_tripp_interp(x, lam0, dlam, logs)
    return total


@numba.njit(cache=True)
def _sum_table_lookups(h, table):
    total = 0.0
    for x in h:
        w, dw = asperity_pressure(x, table)
        total += w + dw
    return total


def main() -> int:
    lam = np.random.default_rng(0).uniform(-1.0, 6.0, 200_000)
    exact_s = best_of(lambda: greenwood_tripp(2.5, lam), 5)
    table = greenwood_tripp_table(2.5)
    _sum_lookups(lam[:10], *table)  # compile / load cache
    lookup_s = best_of(lambda: _sum_lookups(lam, *table), 5)
    sigma = 0.37e-6
    asperity = greenwood_tripp_asperity_table(sigma, 0.055, 1e-3, 112e9, 2e6, 0.08).kernel_arrays
    _sum_table_lookups(lam[:10] * sigma, asperity)
    asperity_s = best_of(lambda: _sum_table_lookups(lam * sigma, asperity), 5)
    traces = {}
    for name in combustion.builtin_trace_names():
        combustion._computed_trace.cache_clear()
        t0 = time.perf_counter()
        combustion.builtin_trace(name)
        traces[name] = time.perf_counter() - t0
    results = {
        "exact_F52_ns_per_value": exact_s / lam.size * 1e9,
        "table_lookup_ns_per_call": lookup_s / lam.size * 1e9,
        "asperity_table_lookup_ns_per_call": asperity_s / lam.size * 1e9,
        "builtin_trace_first_call_s": traces,
        "targets": {"builtin_trace_s": TRACE_TARGET_S, "table_lookup_ns": LOOKUP_TARGET_NS},
    }
    write_results("bench_greenwood_tripp", results)
    worst = max(traces.values())
    print(f"   exact F_5/2 {results['exact_F52_ns_per_value']:.0f} ns/value, "
          f"table lookup {results['table_lookup_ns_per_call']:.1f} ns/call, "
          f"asperity table (W, dW/dh) {results['asperity_table_lookup_ns_per_call']:.1f} ns/call, "
          f"slowest built-in trace {worst * 1e3:.1f} ms (targets {TRACE_TARGET_S * 1e3:.0f} ms, "
          f"{LOOKUP_TARGET_NS:.0f} ns)")
    ok = worst < TRACE_TARGET_S and max(results["table_lookup_ns_per_call"],
                                        results["asperity_table_lookup_ns_per_call"]) < LOOKUP_TARGET_NS
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
