"""Benchmark: the ultra-thin-film point contact (issue 10).

Targets (this machine, 2 shared cores, best of repeated warm runs):

* one converged solve at 120 x 80 with deflection and solvation (the chapter 7 OMCTS contact,
  R = 1.5 mm, U = 0.1 mm/s, E* = 36 GPa, Chan–Horn + van der Waals) at 8 nm and at 5 nm from a cold
  start: < 0.2 s;
* the 90-gap approach 10 → 1 nm (step 0.1 nm) of the built-in case thesis-ch7-omcts: < 10 s;
* the deflection of a 512 x 512 pressure field (warm kernel): < 50 ms;
* the thesis's relaxed Gauss–Seidel scheme (appendix A.5, `_gauss_seidel.py`) on the same 8 nm
  problem, stopped by its rule eq. 7.17 at the largest ε_θ = 10⁻ᵏ at which its load is within
  0.5 % of its own fully converged load; ratio of its time to the Newton solve's: ≥ 50.

Writes benchmarks/results/point_contact.json; exits 1 if a target is missed.
"""

from __future__ import annotations

import sys
import time

import numpy as np

from _timing import best_of, best_of_with_result, write_results

TARGETS = {"solve_s": 0.2, "approach_s": 10.0, "deflection_512_s": 0.05, "gauss_seidel_ratio": 50.0}
GRID = (120, 80)
EXTENT = (-16.4e-6, 11e-6, 11e-6)


def main() -> int:
    from _gauss_seidel import gauss_seidel_point_contact

    from conjunct import half_space_deflection, lubricant, solve_point_contact
    from conjunct.cases.kinds import run_case
    from conjunct.io.case_file import load_case

    lub = lubricant("omcts")
    kw = dict(modulus=36e9, solvation="omcts", hamaker=1.4e-20, grid=GRID, extent=EXTENT)
    solve_point_contact(1.5e-3, 8e-9, 1e-4, lub, **kw)  # warm-up: numba cache load
    result = {"grid": list(GRID), "targets": TARGETS}
    solve = {}
    for h0 in (8e-9, 5e-9):
        t, s = best_of_with_result(lambda: solve_point_contact(1.5e-3, h0, 1e-4, lub, **kw), 5)
        assert s.converged
        solve[f"{h0 * 1e9:g}nm"] = {"s": t, "iterations": s.iterations, "load_N": s.load}
    result["solve"] = solve
    result["solve_s"] = max(v["s"] for v in solve.values())

    case = load_case("thesis-ch7-omcts", ["study.keep_fields=false"])
    t0 = time.perf_counter()
    ds = run_case(case)
    result["approach_s"] = time.perf_counter() - t0
    result["approach_gaps"] = int(ds.sizes["separation"])
    result["approach_unconverged"] = int((~ds["converged"].values).sum())
    result["approach_first_unconverged_nm"] = (float(ds["separation"].values[~ds["converged"].values][0]) * 1e9
                                               if result["approach_unconverged"] else None)

    p = np.random.default_rng(0).random((512, 512)) * 1e8
    half_space_deflection(p, 1e-7, 1e-7, 1e11)
    result["deflection_512_s"] = best_of(lambda: half_space_deflection(p, 1e-7, 1e-7, 1e11), 5)

    # the thesis's scheme: the load at the first sweep where eq. 7.17 <= eps, from one traced run
    args = (1.5e-3, 8e-9, 1e-4, lub, 36e9, 172e6, 1e-9, 1.4e-20, GRID, EXTENT)
    gauss_seidel_point_contact(*args, eps_theta=1.0, max_sweeps=2)  # compile
    history = []
    load_ref, sweeps_ref = gauss_seidel_point_contact(*args, eps_theta=0.0, max_sweeps=12000, history=history)
    newton = solve["8nm"]["load_N"]
    chosen = None
    for k in range(4, 17):
        eps = 10.0 ** -k
        stop = next((h for h in history if h[1] <= eps), None)
        if stop is not None and abs(stop[2] - load_ref) <= 5e-3 * load_ref:
            chosen = eps
            break
    gs = {"fully_converged_load_N": load_ref, "newton_load_N": newton, "sweeps_to_full": sweeps_ref,
          "relative_difference_to_newton": abs(load_ref - newton) / newton}
    if chosen is not None:
        t_gs, (load_gs, sweeps) = best_of_with_result(lambda: gauss_seidel_point_contact(*args, eps_theta=chosen), 1)
        gs.update(eps_theta=chosen, sweeps=sweeps, load_N=load_gs, s=t_gs, ratio=t_gs / solve["8nm"]["s"])
        result["gauss_seidel_ratio"] = t_gs / solve["8nm"]["s"]
    else:
        result["gauss_seidel_ratio"] = None
    result["gauss_seidel"] = gs

    # the time targets, and (apart from them) whether every gap of the approach converged: the ch. 7
    # case's steps below 1.4 nm do not (eq. 7.12 has no hard-core repulsion; docs/cases.md)
    times_ok = (result["solve_s"] < TARGETS["solve_s"] and result["approach_s"] < TARGETS["approach_s"]
                and result["deflection_512_s"] < TARGETS["deflection_512_s"]
                and (result["gauss_seidel_ratio"] or 0) >= TARGETS["gauss_seidel_ratio"])
    ok = times_ok and result["approach_unconverged"] == 0
    result["time_targets_met"] = bool(times_ok)
    result["all_targets_met"] = bool(ok)
    write_results("point_contact", result)
    print(f"point contact: solve {result['solve_s'] * 1e3:.0f} ms (120x80), approach {result['approach_s']:.1f} s "
          f"({result['approach_unconverged']} of {result['approach_gaps']} gaps unconverged), deflection 512^2 "
          f"{result['deflection_512_s'] * 1e3:.1f} ms, Gauss-Seidel {gs.get('s', float('nan')):.1f} s at eps "
          f"{chosen} -> {result['gauss_seidel_ratio'] or float('nan'):.0f}x; time targets {'met' if times_ok else 'MISSED'}"
          + ("" if ok else f"; {result['approach_unconverged']} gaps of the approach unconverged"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
