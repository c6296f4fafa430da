"""Benchmark: the starved cycle and the liner temperature (issue 13 targets).

Measures, on this machine, best of 3 warm runs of the default case (720°, 200
nodes, 0.25°) and of variants:
* the starved cycle to its periodic state (``oil.supply`` 0.5, 1.5 and 5 µm):
  solver time over the flooded cycle's — target ≤ 6 — and the cycles it took;
* the liner temperature (150 °C at TDC, 100 °C at BDC): solver time over the
  isothermal cycle's — target < 1.1;
* the built-in case thesis-ch2-2000rpm-starved (both).

Writes benchmarks/results/starvation.json and the figures liner_film.png and
starved_vs_flooded.png (`conjunct.plotting.cycle`) into benchmarks/results/.
"""

from __future__ import annotations

from _timing import write_results


def _best(case):
    from conjunct.cases.engine_cycle import run_cycle

    runs = [run_cycle(case) for _ in range(3)]
    return min(r.attrs["solver_time_s"] for r in runs), runs[-1]


def main() -> int:
    from conjunct.cases.engine_cycle import run_cycle
    from conjunct.io.case_file import load_case
    from conjunct.plotting import save_figures
    from conjunct.plotting.cycle import plot_liner_film, plot_starvation_comparison

    run_cycle(load_case("thesis-ch2-2000rpm", ['oil.supply="1 um"', 'engine.liner_temperature=["150 degC", "100 degC"]']))
    flooded_time, flooded = _best(load_case("thesis-ch2-2000rpm"))
    figures = {"flooded_solver_time_s": flooded_time, "starved": {}}
    ok = True
    for supply in ("0.5 um", "1.5 um", "5 um"):
        t, ds = _best(load_case("thesis-ch2-2000rpm", [f'oil.supply="{supply}"']))
        figures["starved"][supply] = {
            "solver_time_s": t, "ratio_to_flooded": t / flooded_time, "ratio_target": 6.0,
            "cycles_to_periodicity": ds.attrs["oil_cycles_to_periodicity"],
            "periodicity_residual": ds.attrs["oil_periodicity_residual"],
            "oil_balance_error": ds.attrs["oil_balance_error"],
            "h_min_um": float(ds.h_min.min()) * 1e6, "h_min_flooded_um": float(flooded.h_min.min()) * 1e6,
            "peak_friction_N": float(abs(ds.friction).max()),
            "peak_friction_flooded_N": float(abs(flooded.friction).max())}
        ok &= t / flooded_time <= 6.0
        if supply == "1.5 um":
            starved = ds
    t_hot, _ = _best(load_case("thesis-ch2-2000rpm", ['engine.liner_temperature=["150 degC", "100 degC"]']))
    figures |= {"thermal_solver_time_s": t_hot, "thermal_ratio": t_hot / flooded_time, "thermal_target": 1.1}
    ok &= t_hot / flooded_time < 1.1
    t_both, both = _best(load_case("thesis-ch2-2000rpm-starved"))
    figures["builtin_starved_case"] = {"solver_time_s": t_both, "ratio_to_flooded": t_both / flooded_time,
                                       "cycles_to_periodicity": both.attrs["oil_cycles_to_periodicity"]}
    out = write_results("starvation", figures).parent
    save_figures({"liner_film.png": plot_liner_film(starved),
                  "starved_vs_flooded.png": plot_starvation_comparison(starved, flooded)}, out)
    for supply, f in figures["starved"].items():
        print(f"   supply {supply}: {f['ratio_to_flooded']:.2f} x flooded (target 6), "
              f"{f['cycles_to_periodicity']} cycles")
    print(f"   liner temperature: {figures['thermal_ratio']:.3f} x isothermal (target 1.1)")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
