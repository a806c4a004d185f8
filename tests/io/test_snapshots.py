"""Particle snapshots: options, files written during the run, read back by meshio (ours) and by
VTK itself (an independent reader)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import sphwave
from sphwave.io.snapshots import index_path, read_index, snapshot_dir

TINY = dict(flat_length=1.0, dp=0.03, duration=0.3, output_interval=0.05, gauges=[0.5])


def vtk_read(path):
    """Point arrays of a .vtu file read by VTK's own XML reader (not meshio)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(str(path))
    reader.Update()
    grid = reader.GetOutput()
    pd = grid.GetPointData()
    out = {pd.GetArrayName(i): vtk_to_numpy(pd.GetArray(i)) for i in range(pd.GetNumberOfArrays())}
    out["points"] = vtk_to_numpy(grid.GetPoints().GetData())
    out["n_cells"] = grid.GetNumberOfCells()
    return out


def test_option_defaults_off_and_is_checked():
    assert sphwave.Case().snapshot_interval is None
    assert sphwave.Case(snapshot_interval=0.5).snapshot_interval == 0.5
    assert sphwave.DamBreak(snapshot_interval=0.05).snapshot_interval == 0.05
    with pytest.raises(ValueError, match="multiple of output_interval"):
        sphwave.Case(snapshot_interval=0.12)
    with pytest.raises(ValueError, match="multiple of output_interval"):
        sphwave.Case(snapshot_interval=0.01)
    with pytest.raises(ValueError, match="> 0"):
        sphwave.DamBreak(snapshot_interval=-1.0)
    with pytest.raises(ValueError, match="at most duration"):
        sphwave.Case(duration=1.0, snapshot_interval=2.0)


def test_needs_an_output_file(fake_core):
    with pytest.raises(ValueError, match="output"):
        sphwave.simulate(snapshot_interval=0.1, **TINY)


def test_paths_beside_the_output(tmp_path):
    assert snapshot_dir(tmp_path / "run.nc") == tmp_path / "run_snapshots"
    assert index_path(tmp_path / "run.nc") == tmp_path / "run_snapshots" / "run.pvd"


def test_fake_run_writes_a_series_vtk_reads(fake_core, tmp_path):
    out = tmp_path / "run.nc"
    ds = sphwave.simulate(output=out, snapshot_interval=0.1, **TINY)
    assert ds.attrs["snapshot_index"] == "run_snapshots/run.pvd"
    index = index_path(out)
    root = ET.parse(index).getroot()
    assert root.get("type") == "Collection"
    steps = [float(d.get("timestep")) for d in root.iter("DataSet")]
    np.testing.assert_allclose(steps, [0.0, 0.1, 0.2, 0.3], atol=1e-12)
    files = sorted(snapshot_dir(out).glob("*.vtu"))
    assert [f.name for f in files] == [f"run_{i:05d}.vtu" for i in range(4)]
    head = files[0].read_bytes()[:400].decode("ascii", "replace")
    assert 'compressor="vtkZLibDataCompressor"' in head and "ascii" not in head

    snaps = sphwave.read_snapshots(out)
    assert snaps.sizes["time"] == 4
    n = ds.attrs["n_particles"]
    assert snaps.sizes["particle"] == n
    assert int((snaps.kind == 0).sum()) == ds.attrs["n_fluid"]
    assert snaps.attrs["dp"] == pytest.approx(0.03, rel=1e-5)
    for i, f in enumerate(files):
        v = vtk_read(f)
        assert v["n_cells"] == n  # one vertex per particle: ParaView shows them as they are
        np.testing.assert_array_equal(v["points"][:, 0], snaps.x[i].values)
        np.testing.assert_array_equal(v["points"][:, 1], 0.0)
        np.testing.assert_array_equal(v["points"][:, 2], snaps.z[i].values)
        np.testing.assert_array_equal(v["density"], snaps.density[i].values)
        np.testing.assert_array_equal(v["pressure"], snaps.pressure[i].values)
        np.testing.assert_array_equal(v["velocity"][:, 0], snaps.u[i].values)
        np.testing.assert_array_equal(v["kind"], snaps.kind.values)
    # still water in the fake: every snapshot is the initial state
    np.testing.assert_array_equal(snaps.x[0], snaps.x[-1])
    assert set(np.unique(snaps.kind.values)) == {0, 1, 2}


def test_rerun_replaces_the_old_series_and_selection(fake_core, tmp_path):
    out = tmp_path / "run.nc"
    sphwave.simulate(output=out, snapshot_interval=0.05, **TINY)
    assert len(read_index(out)) == 7
    sphwave.simulate(output=out, snapshot_interval=0.15, overwrite=True, **TINY)
    assert len(list(snapshot_dir(out).glob("*.vtu"))) == 3
    snaps = sphwave.read_snapshots(snapshot_dir(out), times=[-1])
    assert snaps.time.values.tolist() == pytest.approx([0.3])


def test_interrupted_run_leaves_a_readable_series(fake_core, tmp_path):
    fake_core.Engine.interrupt_after = 0.2
    out = tmp_path / "run.nc"
    with pytest.raises(KeyboardInterrupt):
        sphwave.simulate(output=out, snapshot_interval=0.1, **TINY)
    assert sphwave.read_snapshots(out).time.values.tolist() == pytest.approx([0.0, 0.1, 0.2])


def test_engine_run_snapshot_matches_the_engine(core, tmp_path):
    out = tmp_path / "dam.nc"
    case = sphwave.DamBreak(
        width=0.3, height=0.6, tank_length=1.0, tank_height=0.8, dp=0.03, duration=0.04
    )
    ds = sphwave.simulate(case, output=out, snapshot_interval=0.02, progress=False)
    snaps = sphwave.read_snapshots(index_path(out))
    assert snaps.time.values == pytest.approx([0.0, 0.02, 0.04])
    fluid = snaps.kind.values == 0
    assert int(fluid.sum()) == ds.attrs["n_fluid"]
    # the column has started to fall: fluid moves down, density stays near rho0
    assert float(snaps.w[-1].values[fluid].mean()) < -0.05
    assert np.all(np.abs(snaps.density[-1].values - 1000.0) < 50.0)
    assert np.isfinite(snaps.pressure.values).all()
    assert float(snaps.pressure[0].values[fluid].max()) > 1000.0  # hydrostatic at the bottom


def test_restart_continues_the_series_bit_identically(core, tmp_path):
    case = sphwave.Case(
        flat_length=1.0,
        dp=0.03,
        gauges=[0.5],
        output_interval=0.02,
        checkpoint_interval=0.06,
        snapshot_interval=0.04,
        duration=0.24,
        threads=1,
    )
    sphwave.simulate(case, output=tmp_path / "straight.nc", progress=False)
    first = tmp_path / "first.nc"
    sphwave.simulate(case, output=first, duration=0.12, progress=False)
    before = {p.name: p.stat().st_mtime_ns for p in snapshot_dir(first).glob("*.vtu")}
    assert len(before) == 4
    sphwave.simulate(case, output=first, restart=tmp_path / "first.ckpt", progress=False)
    files = sorted(snapshot_dir(first).glob("*.vtu"))
    assert len(files) == 7
    for p in files[:4]:
        assert p.stat().st_mtime_ns == before[p.name]  # kept, not rewritten
    a = sphwave.read_snapshots(tmp_path / "straight.nc")
    b = sphwave.read_snapshots(first)
    assert b.time.values == pytest.approx(a.time.values)
    for name in ("x", "z", "u", "w", "pressure", "density", "lost"):
        np.testing.assert_array_equal(a[name].values, b[name].values, err_msg=name)
