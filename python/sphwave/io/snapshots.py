"""Particle snapshots: every particle's state at chosen times of a run, for ParaView and Python.

A run writing ``run.nc`` with ``snapshot_interval`` set writes, beside it, the folder
``run_snapshots/`` holding one VTK UnstructuredGrid file per snapshot (``run_00000.vtu``, ...;
binary, zlib-compressed, written by meshio; one vertex cell per particle) and the time index
``run.pvd`` that ParaView opens as a time series. The index is rewritten after each snapshot, so
an interrupted run leaves a readable series.

VTK points are 3D: a particle at (x, z) in the tank is the point (x, 0, z), the convention of
DualSPHysics' 2D output (view it in ParaView along -Y). Fields, float32 unless noted:
``velocity`` (u, 0, w) (m/s), ``pressure`` (Pa), ``density`` (kg/m^3), ``kind`` (uint8: 0 fluid,
1 fixed boundary, 2 paddle) and ``lost`` (uint8: 1 once the particle has left the domain or,
fluid, been removed for a density out of band). The particle order is the engine's, the same in
every snapshot; the time (s) of each file is in the index.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import meshio  # type: ignore[import-untyped]
import numpy as np
import xarray as xr
from scipy.spatial import cKDTree  # type: ignore[import-untyped]

from ..options import check_output_multiple

SUFFIX = "_snapshots"
"""The snapshot folder of ``run.nc`` is ``run_snapshots``."""

FIELDS = ("velocity", "pressure", "density", "kind", "lost")
"""Point-data arrays of every snapshot file."""

VARIABLES = {
    "x": ("m", "particle x"),
    "z": ("m", "particle z (up; bed at 0)"),
    "u": ("m s-1", "velocity along x"),
    "w": ("m s-1", "vertical velocity"),
    "pressure": ("Pa", "pressure"),
    "density": ("kg m-3", "density"),
    "lost": ("1", "particle has left the run: the domain, or a fluid density out of band"),
}
"""Units and long name of each (time, particle) variable of :func:`read_snapshots`."""

_TOL = 1e-6


def check_snapshot_interval(
    value: float | None, output_interval: float, duration: float
) -> float | None:
    """``snapshot_interval`` (s) checked: None (off), or a whole multiple of ``output_interval``
    (so that snapshots are taken at output times and do not change the run), at most
    ``duration``; ValueError otherwise."""
    why = "snapshots are taken at output times"
    checked = check_output_multiple("snapshot_interval", value, output_interval, why, _TOL)
    if checked is not None and checked > duration * (1 + _TOL):
        raise ValueError(
            f"snapshot_interval must be at most duration={duration:g} s, got {value!r}"
        )
    return checked


def snapshot_dir(output: str | os.PathLike[str]) -> Path:
    """Folder of the snapshots of a run writing ``output``: ``run.nc`` -> ``run_snapshots``."""
    out = Path(output)
    return out.with_name(out.stem + SUFFIX)


def index_path(output: str | os.PathLike[str]) -> Path:
    """The ``.pvd`` time index of the snapshots of a run writing ``output``."""
    out = Path(output)
    return snapshot_dir(out) / f"{out.stem}.pvd"


class SnapshotWriter:
    """Writes a snapshot at every ``interval`` (s) of simulated time, from t = 0.

    Call :meth:`sample` at each output time; it writes when the engine's time has reached the
    next snapshot time (within 1e-6 of the interval). Nothing is touched before the first call,
    which starts the series: anew at t = 0, or, for a run restarted from a checkpoint at a later
    time, after the snapshots already written before that time.
    """

    def __init__(self, output: str | os.PathLike[str], interval: float) -> None:
        self.directory = snapshot_dir(output)
        self.stem = Path(output).stem
        self.index = index_path(output)
        self.interval = float(interval)
        self.entries: list[tuple[float, str]] = []
        self._next: float | None = None

    def sample(self, engine: Any) -> Path | None:
        """Write a snapshot if one is due at the engine's time; the file's path, or None."""
        t = float(engine.time)
        tol = _TOL * self.interval
        if self._next is None:
            self._begin(t)
        assert self._next is not None
        if t < self._next - tol:
            return None
        path = self.write(engine)
        while self._next <= t + tol:
            self._next += self.interval
        return path

    def _begin(self, t: float) -> None:
        """Before the first snapshot, at time ``t`` (s): keep the series' snapshots before
        ``t`` (those of the run a restart continues; none for a run from t = 0), delete the
        rest, and schedule the next at the first multiple of the interval at or after ``t``."""
        tol = _TOL * self.interval
        self.directory.mkdir(parents=True, exist_ok=True)
        if self.index.exists():
            kept = [(s, f.name) for s, f in read_index(self.index) if s < t - tol]
            self.entries = [e for i, e in enumerate(kept) if e[1] == self._name(i)]
        keep = {name for _, name in self.entries}
        for old in self.directory.glob(f"{self.stem}_[0-9][0-9][0-9][0-9][0-9]*.vtu"):
            if old.name not in keep:
                old.unlink()  # a previous run's, or snapshots after the restart time
        write_pvd(self.index, self.entries)
        self._next = math.ceil((t - tol) / self.interval) * self.interval

    def _name(self, i: int) -> str:
        return f"{self.stem}_{i:05d}.vtu"

    def write(self, engine: Any) -> Path:
        """Write the engine's particles now and update the index; the file's path."""
        t = float(engine.time)
        pos = np.asarray(engine.positions(), dtype=np.float64)
        vel = np.asarray(engine.velocities(), dtype=np.float64)
        n = pos.shape[0]
        zeros = np.zeros(n)
        points = np.column_stack([pos[:, 0], zeros, pos[:, 1]]).astype(np.float32)
        point_data = {
            "velocity": np.column_stack([vel[:, 0], zeros, vel[:, 1]]).astype(np.float32),
            "pressure": np.asarray(engine.pressures(), dtype=np.float32),
            "density": np.asarray(engine.densities(), dtype=np.float32),
            "kind": np.asarray(engine.kinds(), dtype=np.uint8),
            "lost": np.asarray(engine.lost(), dtype=np.uint8),
        }
        mesh = meshio.Mesh(
            points,
            [("vertex", np.arange(n, dtype=np.int64).reshape(-1, 1))],
            point_data=point_data,
        )
        name = self._name(len(self.entries))
        path = self.directory / name
        meshio.write(path, mesh, file_format="vtu", binary=True, compression="zlib")
        self.entries.append((t, name))
        write_pvd(self.index, self.entries)
        return path


def write_pvd(path: Path, entries: list[tuple[float, str]]) -> None:
    """The ParaView time index: one DataSet (timestep in s, file relative to the index) per
    snapshot; written to a temporary file then renamed, so it is always complete."""
    root = ET.Element("VTKFile", type="Collection", version="0.1", byte_order="LittleEndian")
    coll = ET.SubElement(root, "Collection")
    for t, name in entries:
        ET.SubElement(coll, "DataSet", timestep=repr(t), group="", part="0", file=name)
    ET.indent(root)
    tmp = path.with_suffix(".pvd.tmp")
    ET.ElementTree(root).write(tmp, encoding="utf-8", xml_declaration=True)
    os.replace(tmp, path)


def find_index(path: str | os.PathLike[str]) -> Path:
    """The ``.pvd`` index from itself, its folder, or the run's NetCDF file beside the folder."""
    p = Path(path)
    if p.suffix == ".pvd":
        return p
    if p.is_dir():
        found = sorted(p.glob("*.pvd"))
        if len(found) != 1:
            raise FileNotFoundError(f"expected one .pvd index in {p}, found {len(found)}")
        return found[0]
    return index_path(p)


def lattice_spacing(points: np.ndarray) -> float:
    """Median nearest-neighbour distance of fixed boundary particles (m): the spacing dp, as
    they stay on their initial lattice; NaN with fewer than two."""
    if points.shape[0] < 2:
        return math.nan
    dist, _ = cKDTree(points).query(points, k=2)
    return float(np.median(dist[:, 1]))


def read_index(path: str | os.PathLike[str]) -> list[tuple[float, Path]]:
    """(time in s, file) of every snapshot listed in a ``.pvd`` index, in time order."""
    index = find_index(path)
    if not index.exists():
        raise FileNotFoundError(f"no snapshot index {index}")
    root = ET.parse(index).getroot()
    out = [
        (float(ds.attrib["timestep"]), index.parent / ds.attrib["file"])
        for ds in root.iter("DataSet")
    ]
    return sorted(out, key=lambda e: e[0])


def read_snapshots(
    path: str | os.PathLike[str], *, times: slice | list[int] | None = None
) -> xr.Dataset:
    """Read a run's snapshots as an :class:`xarray.Dataset` over (time, particle).

    ``path`` is the ``.pvd`` index, the snapshot folder, or the run's NetCDF file (``run.nc``,
    whose snapshots are in ``run_snapshots/``). ``times`` selects snapshots by position (a slice
    or a list of indices). Variables: ``x``, ``z`` (m), ``u``, ``w`` (m/s), ``pressure`` (Pa),
    ``density`` (kg/m^3), ``lost`` (bool) over (time, particle); ``kind`` over particle (0
    fluid, 1 fixed boundary, 2 paddle); attribute ``dp`` (m).
    """
    entries = read_index(path)
    if times is not None:
        entries = entries[times] if isinstance(times, slice) else [entries[i] for i in times]
    if not entries:
        raise ValueError(f"no snapshots listed in {find_index(path)}")
    cols: dict[str, list[np.ndarray]] = {k: [] for k in ("x", "z", "u", "w", "pressure")}
    cols.update(density=[], lost=[])
    kind = None
    dp = math.nan
    for _, file in entries:
        mesh = meshio.read(file)
        pd = mesh.point_data
        cols["x"].append(mesh.points[:, 0])
        cols["z"].append(mesh.points[:, 2])
        cols["u"].append(pd["velocity"][:, 0])
        cols["w"].append(pd["velocity"][:, 2])
        for k in ("pressure", "density"):
            cols[k].append(pd[k])
        cols["lost"].append(pd["lost"].astype(bool))
        if kind is None:
            kind = pd["kind"].astype(np.uint8)
            dp = lattice_spacing(mesh.points[kind == 1][:, [0, 2]])
    data: dict[str, tuple[tuple[str, ...], np.ndarray, dict[str, Any]]] = {}
    for k, v in cols.items():
        units, long_name = VARIABLES[k]
        data[k] = (("time", "particle"), np.stack(v), {"units": units, "long_name": long_name})
    assert kind is not None
    data["kind"] = (
        ("particle",),
        kind,
        {
            "long_name": "particle kind",
            "flag_values": [0, 1, 2],
            "flag_meanings": "fluid fixed paddle",
        },
    )
    time = np.array([t for t, _ in entries])
    return xr.Dataset(
        data,
        coords={"time": ("time", time, {"units": "s", "long_name": "simulated time"})},
        attrs={"dp": dp, "source": str(find_index(path))},
    )
