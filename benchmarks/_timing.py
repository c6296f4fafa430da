"""Timing and result helpers shared by the benchmark scripts (not a benchmark: run_all runs ``bench_*.py``)."""

from __future__ import annotations

import json
import pathlib
import time
from collections.abc import Callable


def best_of_with_result(fn: Callable[[], object], repeat: int) -> tuple[float, object]:
    """Shortest wall time of ``repeat`` calls of ``fn`` (s), and the last call's result."""
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return min(times), out


def best_of(fn: Callable[[], object], repeat: int) -> float:
    """Shortest wall time of ``repeat`` calls of ``fn`` (s)."""
    return best_of_with_result(fn, repeat)[0]


RESULTS = pathlib.Path(__file__).parent / "results"


def write_results(name: str, figures: dict) -> pathlib.Path:
    """Write a benchmark's figures to ``benchmarks/results/<name>.json`` atomically; return the path."""
    RESULTS.mkdir(exist_ok=True)
    out = RESULTS / f"{name}.json"
    tmp = out.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(figures, indent=2) + "\n")
    tmp.replace(out)
    return out
