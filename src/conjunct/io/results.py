"""Results on disk: atomic writes of netCDF, CSV and text, and a run's output set.

Every file is written to a temporary file in the destination directory and
renamed into place (`os.replace`), so a reader never sees a half-written file
and an interrupted run leaves the previous result intact.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import os
import tempfile
import threading
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import xarray as xr

from conjunct.errors import InputError

__all__ = ["atomic_path", "write_text", "write_csv", "write_netcdf", "write_run_outputs",
           "check_output_dir", "summary_rows_display"]


@contextlib.contextmanager
def atomic_path(path: Path) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; on success rename it to ``path``."""
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        yield Path(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; give the usual permissions
        os.replace(tmp, path)
    finally:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)


def _write_with(path: Path, write: Callable[[Path], None]) -> Path:
    with atomic_path(path) as tmp:
        write(tmp)
    return Path(path)


def write_text(path: Path, text: str) -> Path:
    """Write ``text`` to ``path`` atomically."""
    return _write_with(path, lambda tmp: tmp.write_text(text))


def write_csv(path: Path, header: list[str], rows: list[list]) -> Path:
    """Write a CSV table (header row, then ``rows``) atomically."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return write_text(path, buf.getvalue())


def _netcdf_attr(value):
    """netCDF attributes hold numbers, strings and arrays: map the rest."""
    if isinstance(value, (bool, np.bool_)):
        return int(value)
    if value is None:
        return ""
    if isinstance(value, dict):
        return json.dumps(value, default=str)
    if isinstance(value, (list, tuple)) and not all(isinstance(v, (int, float, str)) for v in value):
        return json.dumps(value, default=str)
    return value


def _to_netcdf(ds: xr.Dataset, path: Path) -> None:
    """``ds.to_netcdf(path, engine="h5netcdf")`` for in-memory data, with a lock of this process.

    xarray's `to_netcdf` takes its write lock from the active dask scheduler: in
    a dask worker, or any process with a distributed Client, that is a
    `distributed.Lock`, one round trip to the scheduler for each HDF5 operation
    (hundreds per result file, ~300 messages/s through the scheduler while two
    workers write). The store is opened here with the process-wide HDF5 lock
    instead; numpy data are written as they are stored (unlimited dimensions
    from ``ds.encoding``, as `to_netcdf` does). Dask-backed data go through
    `to_netcdf` (whose writer computes them). xarray's checks of names and
    attributes are not repeated: conjunct's results have string names and
    netCDF-ready attributes (`_netcdf_attr`).
    """
    if any(v.chunks is not None for v in ds.variables.values()):
        ds.to_netcdf(path, engine="h5netcdf")
        return
    from xarray.backends import H5NetCDFStore

    try:
        from xarray.backends.locks import HDF5_LOCK as lock
    except ImportError:  # h5py serialises its own calls; the lock only orders xarray's
        lock = threading.Lock()
    store = H5NetCDFStore.open(str(path), mode="w", lock=lock)
    try:
        ds.dump_to_store(store, unlimited_dims=ds.encoding.get("unlimited_dims"))
    finally:
        store.close()


def write_netcdf(path: Path, ds: xr.Dataset) -> Path:
    """Write a Dataset as netCDF-4 (h5netcdf) atomically."""
    out = ds.copy(deep=False)
    out.attrs = {k: _netcdf_attr(v) for k, v in ds.attrs.items()}
    for name in out.variables:
        out[name].attrs = {k: _netcdf_attr(v) for k, v in ds[name].attrs.items()}
    return _write_with(path, lambda tmp: _to_netcdf(out, tmp))


def check_output_dir(outdir: Path) -> Path:
    """Check, without creating anything, that ``outdir`` can be created or written.

    Raises
    ------
    InputError
        if ``outdir`` (or the nearest existing parent) is a file or not writable.
    """
    outdir = Path(outdir)
    probe = outdir
    while not probe.exists():
        if probe.parent == probe:
            break
        probe = probe.parent
    if probe.exists() and not probe.is_dir():
        raise InputError("--out", str(outdir), "a directory", f"{probe} is a file")
    if probe.exists() and not os.access(probe, os.W_OK | os.X_OK):
        raise InputError("--out", str(outdir), "a writable directory", f"cannot write in {probe}")
    return outdir


def summary_rows_display(ds: xr.Dataset) -> list[tuple[str, str, float, str, float, str]]:
    """`cycle_summary` rows with the value converted to its display unit.

    Returns (key, label, SI value, SI unit, display value, display unit).
    """
    from conjunct.cases.summary import cycle_summary
    from conjunct.io.units import convert

    return [(key, label, value, unit, convert(value, unit, shown), shown)
            for key, label, value, unit, shown in cycle_summary(ds)]


def write_run_outputs(ds: xr.Dataset, case, outdir: Path, *, plots: bool = True,
                      profile_angles=None) -> list[Path]:
    """Write a cycle run: ``cycle.nc``, ``summary.csv``, ``case.toml`` and PNG plots.

    Parameters
    ----------
    ds : xarray.Dataset
        The result of `conjunct.cases.engine_cycle.run_cycle`.
    case : conjunct.params.Case
        The case that was run (written fully resolved, SI).
    outdir : Path
        Output directory, created if needed.
    plots : bool
        Also write the plots of `conjunct.plotting.cycle.save_cycle_plots`.
    profile_angles : sequence of float, optional
        Crank angles (deg) of the profile plots.

    Returns
    -------
    list of Path
        The files written.
    """
    from conjunct.io.case_file import case_to_toml

    outdir = check_output_dir(outdir)
    rows = summary_rows_display(ds)  # computed before anything is written
    toml_text = case_to_toml(case)
    outdir.mkdir(parents=True, exist_ok=True)
    written = [
        write_netcdf(outdir / "cycle.nc", ds),
        write_csv(outdir / "summary.csv", ["key", "label", "value", "unit", "display_value", "display_unit"],
                  [[k, label.strip(), repr(v), u, f"{d:.6g}", du] for k, label, v, u, d, du in rows]),
        write_text(outdir / "case.toml", toml_text),
    ]
    if plots:
        from conjunct.plotting.cycle import save_cycle_plots

        written += save_cycle_plots(ds, outdir, profile_angles=profile_angles)
    return written
