"""Benchmark: an 8-point sweep on a 2-worker Dask LocalCluster vs serially (issue 3, Performance).

Measures, on this machine, the wall time of ``conjunct sweep`` of the default
case (thesis-ch2-2000rpm, default solver settings) over eight engine speeds,
each in a fresh process with start-up included (imports, numba cache loads,
cluster start and shutdown, per-point netCDF files, sweep.nc):

* ``--workers 2`` (LocalCluster, 2 processes, 1 thread each) and
* ``--serial`` (the eight points one after another in one process);

target: dask / serial <= 0.65 (best of ``REPEATS`` each, alternating). For
comparison, the same sweep with longer points (``solver.nodes = 400``, best of
``REPEATS_LONG``): only the fixed costs do not split over the workers, so the
ratio falls as the points get longer. Also reports the per-point solver time
(``solver_time_s``) in both sweeps next to that of single runs in one process
(the first includes loading the numba kernels from the disk cache, the others
are warm): a worker that re-compiled kernels per point would show seconds per
point. And checks that both sweeps give identical variables (bit for bit), and
records the size of the point files (issue 9 target: under 1 MB each by
default, the 1-D results and the summary; ``--keep-fields`` for comparison).

Writes benchmarks/results/sweep.json.
"""

from __future__ import annotations

import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from _timing import write_results

CASE = "thesis-ch2-2000rpm"
SPEEDS = "engine.speed=" + ",".join(f"{n}rpm" for n in range(1500, 2700, 150))  # 8 points
TARGET = 0.65
REPEATS = 5
LONG = ("--set", "solver.nodes=400")  # ~2.5x longer points
REPEATS_LONG = 2


def _sweep(out: pathlib.Path, *args: str) -> tuple[float, float]:
    """Wall time and CPU time (all processes) of ``conjunct sweep`` in a fresh process."""
    cmd = [sys.executable, "-m", "conjunct.cli.sweep", CASE, "--vary", SPEEDS, "--out", str(out), *args]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def _single_runs() -> list[float]:
    """Solver times of single runs of the default case in this process (first one loads the kernels)."""
    from conjunct.cases.engine_cycle import run_cycle
    from conjunct.io.case_file import load_case

    case = load_case(CASE)
    return [run_cycle(case).attrs["solver_time_s"] for _ in range(3)]


def main() -> int:
    import xarray as xr

    from conjunct.sweeps.combine import TIMING_VARIABLES

    times = {"serial": [], "dask": [], "serial_long": [], "dask_long": []}
    cpu = {"serial": [], "dask": []}
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        for i in range(REPEATS):  # alternate, so a change of machine load hits both
            for kind, args in (("serial", ("--serial",)), ("dask", ("--workers", "2"))):
                wall, used = _sweep(tmp / f"{kind}{i}", *args)
                times[kind].append(wall)
                cpu[kind].append(used)
        for i in range(REPEATS_LONG):
            for kind, args in (("serial_long", ("--serial", *LONG)), ("dask_long", ("--workers", "2", *LONG))):
                times[kind].append(_sweep(tmp / f"{kind}{i}", *args)[0])
        serial = xr.load_dataset(tmp / "serial0" / "sweep.nc", engine="h5netcdf")
        dask = xr.load_dataset(tmp / "dask0" / "sweep.nc", engine="h5netcdf")
        point_bytes = [p.stat().st_size for p in (tmp / "serial0" / "points").glob("*.nc")]
        _sweep(tmp / "fields", "--serial", "--keep-fields")
        field_bytes = [p.stat().st_size for p in (tmp / "fields" / "points").glob("*.nc")]
    identical = all(np.array_equal(serial[n].values, dask[n].values, equal_nan=serial[n].dtype.kind == "f")
                    for n in serial.variables if n not in TIMING_VARIABLES)
    single = _single_runs()
    t_serial, t_dask = min(times["serial"]), min(times["dask"])
    ratio = t_dask / t_serial
    point_serial = [round(float(t), 4) for t in serial["solver_time_s"].values]
    point_dask = [round(float(t), 4) for t in dask["solver_time_s"].values]
    result = {
        "case": CASE, "vary": SPEEDS, "points": int(serial.sizes["engine.speed"]), "workers": 2,
        "serial_wall_s": [round(t, 3) for t in times["serial"]],
        "dask_wall_s": [round(t, 3) for t in times["dask"]],
        "serial_best_s": round(t_serial, 3), "dask_best_s": round(t_dask, 3),
        # CPU seconds of all processes of each run: the work the two cores had to share
        "serial_cpu_s": [round(t, 3) for t in cpu["serial"]], "dask_cpu_s": [round(t, 3) for t in cpu["dask"]],
        "ratio": round(ratio, 3), "target_ratio": TARGET, "passed": ratio <= TARGET,
        "median_ratio": round(statistics.median(times["dask"]) / statistics.median(times["serial"]), 3),
        "long_points": {"set": " ".join(LONG[1:]), "serial_wall_s": [round(t, 3) for t in times["serial_long"]],
                        "dask_wall_s": [round(t, 3) for t in times["dask_long"]],
                        "ratio": round(min(times["dask_long"]) / min(times["serial_long"]), 3)},
        "point_solver_time_serial_s": point_serial, "point_solver_time_dask_s": point_dask,
        "median_point_solver_time_serial_s": round(statistics.median(point_serial), 4),
        "median_point_solver_time_dask_s": round(statistics.median(point_dask), 4),
        "single_run_solver_time_s": {"first (kernels loaded from cache)": round(single[0], 4),
                                     "warm": [round(t, 4) for t in single[1:]]},
        "identical_variables": bool(identical),
        "point_file_bytes_max": max(point_bytes), "point_file_target_bytes": 1_000_000,
        "point_file_bytes_keep_fields_max": max(field_bytes),
        # the machine is shared: the 1-min load average around the timed runs (2 cores)
        "load_average_1min": [round(load_before, 2), round(os.getloadavg()[0], 2)],
    }
    write_results("sweep", result)
    print(f"sweep: 8 points, serial {t_serial:.2f} s, 2-worker LocalCluster {t_dask:.2f} s, ratio {ratio:.2f} "
          f"(target <= {TARGET}; median ratio {result['median_ratio']:.2f}); with {LONG[1]}: serial "
          f"{min(times['serial_long']):.2f} s, LocalCluster {min(times['dask_long']):.2f} s, ratio "
          f"{result['long_points']['ratio']:.2f}; per-point solver time median serial "
          f"{result['median_point_solver_time_serial_s']:.3f} s, dask {result['median_point_solver_time_dask_s']:.3f} s, "
          f"single warm run {statistics.median(single[1:]):.3f} s; identical results: {identical}; point files "
          f"<= {max(point_bytes) / 1e6:.2f} MB ({max(field_bytes) / 1e6:.1f} MB with --keep-fields)")
    return 0 if result["passed"] and identical and max(point_bytes) < 1_000_000 else 1


if __name__ == "__main__":
    sys.exit(main())
