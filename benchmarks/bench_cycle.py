"""Benchmark: the default ring–liner cycle (issue 2 targets).

Measures, on this machine:
* solver time of the default case (720°, 200 nodes, 0.25°, deflection and load
  balance on), best of 3 warm runs — target < 1 s;
* Newton iterations per crank step (mean, max);
* wall time of the whole ``conjunct run`` (start-up, solve, netCDF, plots) in
  a fresh process, warm numba cache — target < 10 s — and after clearing the
  numba cache (cold: includes compilation).

Writes benchmarks/results/cycle.json.
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import tempfile
import time

from _timing import write_results

HERE = pathlib.Path(__file__).parent
SRC = HERE.parent / "src" / "conjunct"


def _clear_numba_cache() -> int:
    removed = 0
    for pattern in ("*.nbi", "*.nbc"):
        for f in SRC.rglob(pattern):
            f.unlink()
            removed += 1
    return removed


def _conjunct_run(out: pathlib.Path) -> float:
    exe = pathlib.Path(sys.executable).with_name("conjunct")
    t0 = time.perf_counter()
    subprocess.run([str(exe), "run", "--out", str(out)], check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def main() -> int:
    from conjunct.cases.engine_cycle import run_cycle
    from conjunct.io.case_file import load_case

    case = load_case("thesis-ch2-2000rpm")
    run_cycle(case)  # compile / load the kernels
    solver, iters_mean, iters_max = [], 0.0, 0
    for _ in range(3):
        ds = run_cycle(case)
        solver.append(ds.attrs["solver_time_s"])
        iters_mean = float(ds.newton_iterations.mean())
        iters_max = int(ds.newton_iterations.max())
    with tempfile.TemporaryDirectory() as tmp:
        warm = min(_conjunct_run(pathlib.Path(tmp) / f"w{i}") for i in range(2))
        removed = _clear_numba_cache()
        cold = _conjunct_run(pathlib.Path(tmp) / "cold")
    figures = {
        "case": case.name,
        "nodes": case.solver.nodes,
        "crank_steps": int(ds.sizes["crank_angle"]),
        "warmup_steps": int(round(ds.attrs["warmup_deg"] / ds.attrs["crank_step_deg"])),
        "solver_time_s": min(solver),
        "solver_target_s": 1.0,
        "newton_iterations_mean": iters_mean,
        "newton_iterations_max": iters_max,
        "conjunct_run_warm_s": warm,
        "conjunct_run_cold_s": cold,
        "conjunct_run_target_s": 10.0,
        "numba_cache_files_cleared": removed,
        "cpu_count": os.cpu_count(),
    }
    write_results("cycle", figures)
    print(f"   solver {figures['solver_time_s']:.3f} s (target 1 s), Newton {iters_mean:.2f}/step "
          f"(max {iters_max}); conjunct run {warm:.2f} s warm, {cold:.2f} s cold (target 10 s)")
    ok = figures["solver_time_s"] < 1.0 and warm < 10.0
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
