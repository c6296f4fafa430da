"""Atomic result writes and the run output set (conjunct.io.results)."""

import csv
import math
import os

import numpy as np
import pytest
import xarray as xr

from conjunct import InputError
from conjunct.io.results import atomic_path, check_output_dir, write_csv, write_netcdf, write_text


def test_write_text_replaces_atomically_and_leaves_no_temp(tmp_path):
    path = tmp_path / "a.txt"
    write_text(path, "old\n")
    write_text(path, "new\n")
    assert path.read_text() == "new\n"
    assert list(tmp_path.iterdir()) == [path]
    # the permissions of an ordinary new file (0666 less the umask), not mkstemp's 0600
    umask = os.umask(0)
    os.umask(umask)
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask


def test_failed_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old\n")
    with pytest.raises(RuntimeError, match="disk full"):
        with atomic_path(path) as tmp:
            tmp.write_text("half")
            raise RuntimeError("disk full")
    assert path.read_text() == "old\n"
    assert list(tmp_path.iterdir()) == [path]


def test_csv_round_trip(tmp_path):
    path = write_csv(tmp_path / "t.csv", ["key", "value"], [["a", repr(0.1 + 0.2)], ["b", "2"]])
    rows = list(csv.reader(path.open()))
    assert rows == [["key", "value"], ["a", "0.30000000000000004"], ["b", "2"]]
    assert float(rows[1][1]) == 0.1 + 0.2  # repr keeps every bit


def test_netcdf_round_trip_with_bool_and_dict_attrs(tmp_path):
    a = np.arange(0.0, 720.0, 90.0)
    ds = xr.Dataset({"h_min": ("crank_angle", 1e-6 * (1 + np.cos(np.radians(a))), {"units": "m"}),
                     "converged": ("crank_angle", a != 180.0)},
                    coords={"crank_angle": ("crank_angle", a, {"units": "deg"})},
                    attrs={"speed": 2000 * math.pi / 30, "deflection": True, "solver": {"nodes": 40}})
    path = write_netcdf(tmp_path / "cycle.nc", ds)
    with xr.open_dataset(path, engine="h5netcdf") as back:
        np.testing.assert_array_equal(back["h_min"].values, ds["h_min"].values)
        np.testing.assert_array_equal(back["converged"].values, ds["converged"].values)
        assert back["converged"].dtype == bool
        assert back.attrs["speed"] == ds.attrs["speed"]
        assert back.attrs["deflection"] == 1
        assert back.attrs["solver"] == '{"nodes": 40}'
        assert back["h_min"].attrs["units"] == "m"
    assert ds.attrs["deflection"] is True  # the caller's Dataset is not changed
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cycle.nc"]


def test_netcdf_file_equals_xarray_to_netcdf(tmp_path):
    """write_netcdf opens the store itself (a process lock instead of a scheduler lock).

    Reference: xarray's own ``to_netcdf(engine="h5netcdf")`` of the same Dataset —
    2-D, string and boolean variables, a string coordinate, attributes — read back identical.
    """
    a = np.arange(0.0, 720.0, 90.0)
    ds = xr.Dataset({"pressure": (("crank_angle", "x"), np.outer(1 + np.cos(np.radians(a)), np.linspace(0, 1, 5)),
                                  {"units": "Pa"}),
                     "status": ("case", np.array(["ok", "failed"])),
                     "converged": ("crank_angle", a != 180.0)},
                    coords={"crank_angle": ("crank_angle", a, {"units": "deg"}), "case": ["new", "worn"],
                            "x": ("x", np.linspace(-5e-4, 5e-4, 5), {"units": "m"})},
                    attrs={"title": "test", "nodes": 5})
    ours = write_netcdf(tmp_path / "ours.nc", ds)
    ds.to_netcdf(tmp_path / "xarray.nc", engine="h5netcdf")
    with (xr.open_dataset(ours, engine="h5netcdf") as back,
          xr.open_dataset(tmp_path / "xarray.nc", engine="h5netcdf") as ref):
        assert back.identical(ref)
        assert back["status"].dtype == ref["status"].dtype and back["converged"].dtype == bool


def test_netcdf_keeps_unlimited_dimensions(tmp_path):
    """``ds.encoding["unlimited_dims"]`` makes that dimension unlimited, as in xarray's to_netcdf."""
    ds = xr.Dataset({"p": ("t", np.arange(4.0))}, coords={"t": np.arange(4.0)})
    ds.encoding["unlimited_dims"] = {"t"}
    path = write_netcdf(tmp_path / "u.nc", ds)
    with xr.open_dataset(path, engine="h5netcdf") as back:
        assert back.encoding["unlimited_dims"] == {"t"}
    plain = write_netcdf(tmp_path / "fixed.nc", xr.Dataset({"p": ("t", np.arange(4.0))}))
    with xr.open_dataset(plain, engine="h5netcdf") as back:
        assert not back.encoding.get("unlimited_dims")


def test_netcdf_of_dask_backed_data(tmp_path):
    """Chunked (dask) variables are computed and written, equal to the numpy original."""
    pytest.importorskip("dask.array")
    ds = xr.Dataset({"p": (("t", "x"), np.arange(24.0).reshape(6, 4))}, coords={"t": np.arange(6.0)})
    path = write_netcdf(tmp_path / "chunked.nc", ds.chunk({"t": 2}))
    with xr.open_dataset(path, engine="h5netcdf") as back:
        assert back.load().identical(ds)


def test_check_output_dir_creates_nothing(tmp_path):
    target = tmp_path / "results" / "case"
    assert check_output_dir(target) == target
    assert not (tmp_path / "results").exists()
    (tmp_path / "file").write_text("x")
    with pytest.raises(InputError) as err:
        check_output_dir(tmp_path / "file" / "sub")
    assert err.value.parameter == "--out" and "is a file" in str(err.value)
