"""The output set of a run, for every case kind: data, summary, case and figures, each written atomically.

This sits above io (data files) and plotting (figures), which do not import
each other (DESIGN.md). ``conjunct run`` and the per-model commands write
through `write_outputs`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import xarray as xr

__all__ = ["write_outputs"]


def write_outputs(ds: xr.Dataset, case, outdir: Path, *, plots: bool = True,
                  profile_angles: Sequence[float] | None = None) -> list[Path]:
    """Write a result and return the files written.

    Into ``outdir`` (created if needed): the kind's netCDF file (``cycle.nc``,
    ``asperity.nc``, ``films.nc``; `conjunct.cases.kinds.KINDS`), its curves as
    ``<kind>.csv`` (kinds with a table: the chosen asperity curve, the film
    curves over the gap), ``summary.csv``, ``case.toml`` (the case fully
    resolved in SI: ``conjunct run case.toml`` runs it again) and, with
    ``plots``, the kind's PNG figures (`conjunct.plotting.figures`).

    Parameters
    ----------
    ds : xarray.Dataset
        The result of `conjunct.run_case` (or of the kind's runner).
    case : Case, AsperityCase or FilmsCase
        The case that was run.
    outdir : Path or str
        Output directory.
    plots : bool
        Write the kind's figures as PNG.
    profile_angles : sequence of float, optional
        Crank angles (deg) of a cycle's profile plots.

    Returns
    -------
    list of Path
        The files written.

    Raises
    ------
    InputError
        if ``outdir`` cannot be written (checked before anything is written).
    """
    from conjunct.cases.kinds import kind_of
    from conjunct.io.case_file import case_to_toml
    from conjunct.io.results import check_output_dir, summary_rows_display, write_dataset_csv, write_netcdf, \
        write_summary_csv
    from conjunct.atomic import write_text

    kind = kind_of(case)
    outdir = check_output_dir(outdir)
    summary_rows_display(ds)  # computed (and so checked) before anything is written
    toml_text = case_to_toml(case)
    table = kind.table(ds)
    outdir.mkdir(parents=True, exist_ok=True)
    written = [write_netcdf(outdir / kind.result_file, ds)]
    if table is not None:
        written.append(write_dataset_csv(outdir / f"{kind.name}.csv", table))
    written += [write_summary_csv(outdir / "summary.csv", ds), write_text(outdir / "case.toml", toml_text)]
    if plots:
        from conjunct.plotting import figures, save_figures

        options = {"profile_angles": profile_angles} if kind.name == "cycle" else {}
        written += save_figures(figures(ds, **options), outdir)
    return written
