"""Particle snapshots: options, files written during the run, read back by meshio (ours) and by
VTK itself (an independent reader)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import goring_closed_form as goring
import numpy as np
import pytest

import sphwave
from sphwave.io.snapshots import index_path, read_index, snapshot_dir

TINY = dict(
    flat_length=1.0, dp=0.03, duration=0.3, output_interval=0.05, gauges=[0.5], paddle="goring"
)
"""Goring's piston, whose law the real run's check solves again in pure Python."""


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


@pytest.mark.parametrize("engine", ["fake", "real"])
def test_run_writes_a_series_vtk_reads(engine, request, tmp_path):
    """The series of a still-water fake run and of a real run, read back by VTK's own reader
    and by read_snapshots: the same numbers; in the real run the paddle's particles sit at
    their rest position + Goring's X_p (the pure-Python closed form), as float32."""
    request.getfixturevalue("fake_core" if engine == "fake" else "core")
    out = tmp_path / "run.nc"
    ds = sphwave.simulate(output=out, snapshot_interval=0.1, progress=False, **TINY)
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
    assert set(np.unique(snaps.kind.values)) == {0, 1, 2}
    if engine == "fake":  # still water: every snapshot is the initial state
        np.testing.assert_array_equal(snaps.x[0], snaps.x[-1])
        return
    paddle = snaps.kind.values == 2
    case = sphwave.Case(**TINY)
    for i, t in enumerate(snaps.time.values):
        xp = goring.motion(t, case.wave_height, case.depth)[0]
        moved = snaps.x[i].values[paddle].astype(float) - snaps.x[0].values[paddle]
        np.testing.assert_allclose(moved, xp, atol=1e-6)  # float32 of x ~ 1e-8 m
    assert goring.motion(0.3, case.wave_height, case.depth)[0] > 1e-3  # it moved (m)
    fluid = snaps.kind.values == 0
    assert np.abs(snaps.u[-1].values[fluid]).max() > 0.01  # the water moves (m/s)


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


def test_real_run_interrupted_by_sigint_leaves_a_readable_series(core, tmp_path, sigint_raises):
    """A real SIGINT mid-run: the index lists exactly the files written, every one reads,
    at the snapshot times 0, 0.1, ... up to the last sample, which the NetCDF file holds
    too."""
    import os
    import signal
    import threading

    out = tmp_path / "run.nc"
    done = threading.Event()

    def interrupt_after_three_snapshots():
        while not done.wait(0.02):
            try:
                if len(read_index(out)) >= 3:
                    break
            except (FileNotFoundError, ET.ParseError):
                pass
        else:
            return
        os.kill(os.getpid(), signal.SIGINT)

    watcher = threading.Thread(target=interrupt_after_three_snapshots)
    watcher.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            sphwave.simulate(
                output=out, snapshot_interval=0.1, progress=False, **{**TINY, "duration": 60.0}
            )
    finally:
        done.set()
        watcher.join()
    back = sphwave.open_dataset(out)
    assert back.attrs["status"] == "interrupted"
    listed = [f.name for _, f in read_index(out)]
    assert listed == sorted(p.name for p in snapshot_dir(out).glob("*.vtu"))
    snaps = sphwave.read_snapshots(out)
    n = snaps.sizes["time"]
    assert n >= 3
    np.testing.assert_allclose(snaps.time.values, np.arange(n) * 0.1, atol=1e-9)
    last = float(back["time"].values[-1])
    assert snaps.time.values[-1] <= last + 1e-9 < snaps.time.values[-1] + 0.1
    for f in snapshot_dir(out).glob("*.vtu"):
        assert vtk_read(f)["n_cells"] == snaps.sizes["particle"]


def test_engine_run_snapshot_matches_the_engine(core, tmp_path):
    """A dam break's snapshots against an engine stepped here to the same output times (the
    run's trajectory depends on them: each advance lands on one): every array equal to the
    engine's, as float32; and the column has started to fall. Catches a snapshot written
    before the engine reached its time, or fields swapped (e.g. density for pressure)."""
    from sphwave.cases.dambreak import dambreak_scenario
    from sphwave.run.health import dt_floor

    out = tmp_path / "dam.nc"
    case = sphwave.DamBreak(
        width=0.3, height=0.6, tank_length=1.0, tank_height=0.8, dp=0.03, duration=0.04
    )
    ds = sphwave.simulate(case, output=out, snapshot_interval=0.02, progress=False)
    snaps = sphwave.read_snapshots(index_path(out))
    assert snaps.time.values == pytest.approx([0.0, 0.02, 0.04])
    sc = dambreak_scenario(case)
    kwargs = {"dt_floor": dt_floor(sc.engine_kwargs), **sc.engine_kwargs}
    engine = core.Engine(**sc.particles.engine_arrays(), **kwargs)
    f32 = np.float32
    for t in (0.0, 0.01, 0.02, 0.03, 0.04):
        if t > 0:
            engine.advance(t)
        if round(t / 0.02, 9) % 1:
            continue
        snap = snaps.sel(time=t, method="nearest")
        pos, vel = engine.positions(), engine.velocities()
        np.testing.assert_array_equal(snap.x.values, pos[:, 0].astype(f32))
        np.testing.assert_array_equal(snap.z.values, pos[:, 1].astype(f32))
        np.testing.assert_array_equal(snap.u.values, vel[:, 0].astype(f32))
        np.testing.assert_array_equal(snap.w.values, vel[:, 1].astype(f32))
        np.testing.assert_array_equal(snap.density.values, engine.densities().astype(f32))
        np.testing.assert_array_equal(snap.pressure.values, engine.pressures().astype(f32))
        np.testing.assert_array_equal(snap.kind.values, engine.kinds())
    assert engine.steps == ds.attrs["steps"]
    fluid = snaps.kind.values == 0
    assert int(fluid.sum()) == ds.attrs["n_fluid"]
    # the column has started to fall: in 0.04 s, free fall reaches g t = 0.39 m/s; the
    # column's mean downward speed is a good part of that
    assert float(snaps.w[-1].values[fluid].mean()) < -0.05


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
