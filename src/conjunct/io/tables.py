"""Small numeric CSV tables named in case files (pressure traces, ring profiles)."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from conjunct.errors import InputError

__all__ = ["read_columns", "read_pressure_trace", "read_profile", "read_liner_temperature"]


def read_columns(path: Path, columns: tuple[str, ...], parameter: str, *,
                 min_rows: int = 3) -> dict[str, np.ndarray]:
    """Read the named numeric columns of a CSV file with a header row.

    Lines starting with ``#`` are comments; other columns are ignored.

    Raises
    ------
    InputError
        naming ``parameter``, the file and the problem (missing file or
        columns, a cell that is not a finite number, too few rows).
    """
    shown = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8-sig")  # tolerate a byte-order mark (Excel's "CSV UTF-8")
    except OSError as exc:
        raise InputError(parameter, shown, "a readable CSV file", exc.strerror or str(exc)) from None
    except UnicodeDecodeError as exc:
        raise InputError(parameter, shown, "a UTF-8 text CSV file", f"byte {exc.start}: {exc.reason}") from None
    lines = [(i, line) for i, line in enumerate(text.splitlines(), 1)
             if line.strip() and not line.lstrip().startswith("#")]
    want = "a CSV file with header " + ",".join(columns)
    if not lines:
        raise InputError(parameter, shown, want, "the file is empty")
    header = [c.strip() for c in next(csv.reader([lines[0][1]]))]
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError(parameter, shown, want,
                         f"line {lines[0][0]} has columns {','.join(header)}; missing {','.join(missing)}")
    index = [header.index(c) for c in columns]
    data: list[list[float]] = []
    for lineno, line in lines[1:]:
        cells = next(csv.reader([line]))
        if len(cells) > len(header):
            raise InputError(parameter, shown, f"{len(header)} fields per row, as the header",
                             f"line {lineno} has {len(cells)}")
        row = []
        for c, k in zip(columns, index):
            cell = cells[k].strip() if k < len(cells) else ""
            try:
                value = float(cell)
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                raise InputError(parameter, shown, f"a finite number in column {c}",
                                 f"line {lineno}: {cell!r}")
            row.append(value)
        data.append(row)
    if len(data) < min_rows:
        raise InputError(parameter, shown, f"at least {min_rows} data rows", f"found {len(data)}")
    table = np.array(data, dtype=float)
    return {c: table[:, j] for j, c in enumerate(columns)}


def _check_increasing(values: np.ndarray, column: str, parameter: str, shown: str) -> None:
    bad = np.flatnonzero(np.diff(values) <= 0)
    if bad.size:
        i = int(bad[0])
        raise InputError(parameter, shown, f"strictly increasing {column}",
                         f"data row {i + 2}: {values[i + 1]:g} after {values[i]:g}")


def read_pressure_trace(path: Path, parameter: str = "engine.cylinder_pressure"):
    """Cylinder-pressure trace from a CSV with columns ``crank_angle_deg,pressure_Pa``.

    Returns
    -------
    angle_deg, pressure_pa : ndarray
        Crank angles (deg, strictly increasing, covering 0–720) and absolute
        pressures (Pa, > 0).
    """
    shown = str(path)
    cols = read_columns(path, ("crank_angle_deg", "pressure_Pa"), parameter, min_rows=4)
    a, p = cols["crank_angle_deg"], cols["pressure_Pa"]
    _check_increasing(a, "crank_angle_deg", parameter, shown)
    step = a[1] - a[0]
    if a[0] > 0.0 or a[-1] < 720.0 - step * (1 + 1e-9):
        raise InputError(parameter, shown, "crank angles covering 0-720 deg",
                         f"the file covers {a[0]:g}-{a[-1]:g} deg")
    bad = np.flatnonzero(p <= 0)
    if bad.size:
        i = int(bad[0])
        raise InputError(parameter, shown, "absolute pressures > 0 Pa",
                         f"data row {i + 1}: {p[i]:g} Pa at {a[i]:g} deg")
    return a, p


def read_liner_temperature(path: Path, parameter: str = "engine.liner_temperature"):
    """Liner temperature profile from a CSV with columns ``position_m,temperature_K``.

    ``position_m`` is the ring's travel from its TDC position (m, + towards
    the crankcase), strictly increasing; ``temperature_K`` the liner
    temperature there (K, > 0). At least two rows.

    Returns
    -------
    position, temperature : ndarray
    """
    cols = read_columns(path, ("position_m", "temperature_K"), parameter, min_rows=2)
    z, t = cols["position_m"], cols["temperature_K"]
    _check_increasing(z, "position_m", parameter, str(path))
    return z, t


def read_profile(path: Path, parameter: str = "ring.profile"):
    """Ring face profile from a CSV with columns ``x_m,h_m`` (both in m).

    Returns
    -------
    x, h : ndarray
        Axial positions (m, strictly increasing) and profile heights h_s (m).
    """
    cols = read_columns(path, ("x_m", "h_m"), parameter, min_rows=3)
    _check_increasing(cols["x_m"], "x_m", parameter, str(path))
    return cols["x_m"], cols["h_m"]
