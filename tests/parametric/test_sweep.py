"""sphwave.sweep: local vs Dask cluster (bit for bit), resume after Ctrl-C, failures, corrupt
and half-written files, the grid and the command line. Cases are tiny (~0.5 s each)."""

from __future__ import annotations

import math
import os

import netCDF4
import numpy as np
import pytest

import sphwave
import sphwave.run.simulate
from sphwave.cli import main
from sphwave.cli.sweep import frange, parse_axis
from sphwave.options import case_hash
from sphwave.parametric.task import HASH_EXCLUDED, file_name
from sphwave.physics.beach import synolakis_runup_linear

TINY = dict(
    flat_length=1.0, depth=0.1, dp=0.01, duration=0.1, output_interval=0.02, gauges=[0.3, 0.6]
)
H = [0.2, 0.3, 0.4]
NAMES = [f"H_over_d={h}.nc" for h in H]
RESULTS = ("eta", "runup", "paddle_x", "paddle_u", "n_lost")


@pytest.fixture
def base():
    return sphwave.Case(**TINY)


@pytest.fixture
def calls(monkeypatch):
    """Counts the runs (``sphwave.run.simulate.simulate`` calls) of local sweeps; set ``calls.hook``
    to a function of (case, n) run before each."""

    class Calls:
        n = 0
        hook = None

    real = sphwave.run.simulate.simulate

    def counting(case, /, **kwargs):
        Calls.n += 1
        if Calls.hook is not None:
            Calls.hook(case, Calls.n, kwargs["output"])
        return real(case, **kwargs)

    monkeypatch.setattr(sphwave.run.simulate, "simulate", counting)
    return Calls


def mtimes(directory, names):
    return [os.stat(directory / n).st_mtime_ns for n in names]


def test_dask_cluster_gives_the_local_results_bit_for_bit(core, base, tmp_path):
    import distributed  # a dependency of sphwave (dask[distributed]): never skipped

    local = sphwave.sweep(base, output_dir=tmp_path / "local", H_over_d=H, progress=False)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        remote = sphwave.sweep(
            base, output_dir=tmp_path / "dask", client=client, H_over_d=H, progress=False
        )
        again = sphwave.sweep(
            base,
            output_dir=tmp_path / "dask",
            scheduler=cluster.scheduler_address,
            H_over_d=H,
            progress=False,
        )
    assert list(again["reused"].values) == [1, 1, 1]
    assert list(remote["status"].values) == ["complete"] * 3
    assert remote["eta"].dims == ("H_over_d", "gauge", "time")
    for name in RESULTS:
        np.testing.assert_array_equal(remote[name].values, local[name].values)
        assert remote[name].values.tobytes() == local[name].values.tobytes()
    for n in NAMES:  # each worker ran the core on its 1 thread; the hash ignores threads
        with (
            netCDF4.Dataset(tmp_path / "dask" / n) as a,
            netCDF4.Dataset(tmp_path / "local" / n) as b,
        ):
            assert a.threads == 1 and b.threads == "none" and a.case_hash == b.case_hash
    back = sphwave.open_dataset(tmp_path / "dask" / "sweep.nc")
    np.testing.assert_array_equal(back["eta"].values, local["eta"].values)


def test_interrupted_sweep_resumes_where_it_stopped(core, base, tmp_path, calls):
    def ctrl_c_in_second_case(case, n, output):
        if n == 2:
            output.write_bytes(b"\x89HDF\r\n half-written")  # what a kill mid-run leaves
            raise KeyboardInterrupt

    calls.hook = ctrl_c_in_second_case
    with pytest.raises(KeyboardInterrupt):
        sphwave.sweep(base, output_dir=tmp_path, H_over_d=H, progress=False)
    assert calls.n == 2 and (tmp_path / NAMES[0]).is_file()
    assert (tmp_path / NAMES[1]).is_file() and not (tmp_path / "sweep.nc").exists()
    first = mtimes(tmp_path, NAMES[:1])

    calls.hook, calls.n = None, 0
    ds = sphwave.sweep(base, output_dir=tmp_path, H_over_d=H, progress=False)
    assert calls.n == 2  # the first case was not run again
    assert mtimes(tmp_path, NAMES[:1]) == first
    assert list(ds["reused"].values) == [1, 0, 0]
    assert list(ds["status"].values) == ["complete"] * 3 and ds.attrs["failures"] == []
    assert not list(tmp_path.glob("*.part"))
    assert np.all(np.isfinite(ds["paddle_x"].values))


def test_failing_case_is_reported_and_the_others_run(core, base, tmp_path, calls):
    def blow_up_in_the_middle(case, n, output):
        if case.H_over_d == 0.3:
            raise core.SimulationError("density out of band at t = 0.05 s")

    calls.hook = blow_up_in_the_middle
    ds = sphwave.sweep(base, output_dir=tmp_path, H_over_d=[0.2, 0.3, -1.0, 0.4], progress=False)
    assert list(ds["status"].values) == ["complete", "failed", "failed", "complete"]
    assert "SimulationError: density out of band" in ds["error"].values[1]
    assert "H_over_d must be a finite number > 0" in ds["error"].values[2]
    assert ds["error"].values[0] == "" and ds.attrs["n_failed"] == 2
    failures = ds.attrs["failures"]
    assert len(failures) == 2 and failures[0].startswith("H_over_d=0.3: SimulationError")
    assert np.all(np.isnan(ds["eta"].values[1:3])) and np.all(np.isfinite(ds["eta"].values[3]))
    assert calls.n == 3  # the invalid case never ran
    back = sphwave.open_dataset(tmp_path / "sweep.nc")
    assert list(back.attrs["failures"]) == failures
    assert list(back["status"].values) == list(ds["status"].values)
    summary = sphwave.open_dataset(tmp_path / "summary.nc")
    assert summary["runup_max"].dims == ("H_over_d",) and np.isnan(summary["runup_max"][1])
    # a rerun retries only the failed cases
    calls.hook, calls.n = None, 0
    ds = sphwave.sweep(base, output_dir=tmp_path, H_over_d=[0.2, 0.3, -1.0, 0.4], progress=False)
    assert calls.n == 1 and list(ds["reused"].values) == [1, 0, 0, 1]
    assert list(ds["status"].values) == ["complete", "complete", "failed", "complete"]


def test_a_dask_worker_runs_one_case_at_a_time_on_all_its_threads(
    fake_core, base, tmp_path, monkeypatch
):
    """A worker of two threads (in-process, so that the patch reaches it) runs its cases one
    after the other, each with the core on both threads: two cases writing NetCDF at once in
    one process crashed HDF5 ("NetCDF: HDF error", or a segmentation fault)."""
    import threading
    import time

    import distributed

    real = sphwave.run.simulate.simulate
    lock, active, seen = threading.Lock(), [0], []

    def simulate(case, /, **kwargs):
        with lock:
            active[0] += 1
            seen.append((active[0], case.threads))
        try:
            time.sleep(0.3)  # long enough for the other thread's task to start, if it may
            return real(case, **kwargs)
        finally:
            with lock:
                active[0] -= 1

    monkeypatch.setattr(sphwave.run.simulate, "simulate", simulate)
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        ds = sphwave.sweep(base, output_dir=tmp_path, client=client, H_over_d=H, progress=False)
    assert list(ds["status"].values) == ["complete"] * 3
    assert seen == [(1, 2)] * 3  # never two at once; the core on the worker's two threads


def test_failures_on_a_dask_cluster_are_reported_and_the_others_run(
    core, base, tmp_path, monkeypatch
):
    """The failure path on Dask (an in-process LocalCluster, so that the patches reach its
    worker threads): a run that raises SimulationError on the worker, a task that dies on it
    (the future raises), and invalid parameters (never submitted) each become a "failed"
    case with its error; the others complete; a rerun retries only the failed ones. Catches
    run_dask letting one task's exception end the sweep (it would raise here)."""
    import distributed

    import sphwave.parametric.sweep

    real_simulate = sphwave.run.simulate.simulate
    real_task = sphwave.parametric.sweep.run_case_on_worker

    def simulate(case, /, **kwargs):
        if math.isclose(case.H_over_d, 0.3):
            raise core.SimulationError("density out of band at t = 0.05 s")
        return real_simulate(case, **kwargs)

    def task(case, name, output_dir):
        if math.isclose(case.H_over_d, 0.4):
            raise RuntimeError("worker lost mid-task")
        return real_task(case, name, output_dir)

    monkeypatch.setattr(sphwave.run.simulate, "simulate", simulate)
    monkeypatch.setattr(sphwave.parametric.sweep, "run_case_on_worker", task)
    axis = [0.2, 0.3, -1.0, 0.4]
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        ds = sphwave.sweep(base, output_dir=tmp_path, client=client, H_over_d=axis)
        assert list(ds["status"].values) == ["complete", "failed", "failed", "failed"]
        errors = list(ds["error"].values)
        assert errors[0] == ""
        assert errors[1].startswith("SimulationError: density out of band")
        assert "H_over_d must be a finite number > 0" in errors[2]
        assert errors[3] == "RuntimeError: worker lost mid-task"
        assert ds.attrs["n_failed"] == 3 and len(ds.attrs["failures"]) == 3
        assert np.all(np.isnan(ds["eta"].values[1:])) and np.all(np.isfinite(ds["eta"][0]))
        back = sphwave.open_dataset(tmp_path / "sweep.nc")
        assert list(back["status"].values) == list(ds["status"].values)
        monkeypatch.undo()
        again = sphwave.sweep(base, output_dir=tmp_path, client=client, H_over_d=axis)
    assert list(again["reused"].values) == [1, 0, 0, 0]
    assert list(again["status"].values) == ["complete", "complete", "failed", "complete"]


def test_corrupt_half_written_or_stale_files_are_rerun(core, base, tmp_path, calls):
    first = sphwave.sweep(base, output_dir=tmp_path, H_over_d=H, progress=False)
    assert calls.n == 3
    path = tmp_path / NAMES[0]
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])  # truncated
    with netCDF4.Dataset(tmp_path / NAMES[1], "a") as nc:  # a crash mid-run leaves "running"
        nc.status = "running"
    calls.n = 0
    again = sphwave.sweep(base, output_dir=tmp_path, H_over_d=H, progress=False)
    assert calls.n == 2 and list(again["reused"].values) == [0, 0, 1]
    for name in RESULTS:
        np.testing.assert_array_equal(again[name].values, first[name].values)
    # another base case: same file names, other hash: everything runs again
    calls.n = 0
    sphwave.sweep(base.replace(alpha=0.02), output_dir=tmp_path, H_over_d=H, progress=False)
    assert calls.n == 3


def test_two_axes_give_two_dimensions_and_per_case_parameters(core, base, tmp_path):
    ds = sphwave.sweep(
        base, output_dir=tmp_path, H_over_d=[0.2, 0.4], slope=["1:1", "1:2"], progress=False
    )
    assert ds["eta"].dims == ("H_over_d", "slope", "gauge", "time")
    assert list(ds["slope"].values) == ["1:1", "1:2"]
    np.testing.assert_allclose(ds["wave_height"].values, [[0.02, 0.02], [0.04, 0.04]])
    assert ds.attrs["depth"] == 0.1 and ds.attrs["sweep_axes"] == "H_over_d slope"
    assert sorted(p.name for p in tmp_path.glob("*.nc"))[0] == "H_over_d=0.2_slope=1-1.nc"
    summary = sphwave.summarize(ds)
    assert summary["runup_synolakis"].dims == ("H_over_d", "slope")
    syn = summary["runup_synolakis"].sel(H_over_d=0.4)
    np.testing.assert_allclose(syn, 0.1 * 2.831 * np.sqrt([1.0, 2.0]) * 0.4**1.25)
    lin = summary["runup_linear"].sel(H_over_d=0.4)
    np.testing.assert_allclose(lin, [0.1 * synolakis_runup_linear(0.4, t) for t in (1.0, 0.5)])


def test_grid_checks_axes(base, tmp_path):
    with pytest.raises(ValueError, match="did you mean 'H_over_d'"):
        sphwave.sweep(base, output_dir=tmp_path, H_over_D=[0.1])
    with pytest.raises(ValueError, match="must be a sequence"):
        sphwave.sweep(base, output_dir=tmp_path, slope="1:10")
    with pytest.raises(ValueError, match="repeats a value"):
        sphwave.sweep(base, output_dir=tmp_path, dp=[0.01, 0.01])
    with pytest.raises(ValueError, match="share the file name"):
        sphwave.sweep(base, output_dir=tmp_path, slope=["1:2", "1/2"])
    with pytest.raises(ValueError, match="not both"):
        sphwave.sweep(base, output_dir=tmp_path, client=object(), scheduler="tcp://x:1", dp=[1])


def test_file_names_and_hash():
    assert file_name({"H_over_d": 0.3, "dp": 0.02}) == "H_over_d=0.3_dp=0.02.nc"
    assert file_name({"slope": "1:10", "kernel": "wendland"}) == "slope=1-10_kernel=wendland.nc"
    a = sphwave.Case(**TINY)
    h = case_hash(a, HASH_EXCLUDED)
    assert h == case_hash(a.replace(threads=1), HASH_EXCLUDED)
    assert h == case_hash(sphwave.Case(**{**TINY, "slope": "1:1"}), HASH_EXCLUDED)
    assert h != case_hash(a.replace(duration=0.12), HASH_EXCLUDED)


def test_axis_syntax_of_the_command_line():
    assert parse_axis("H_over_d=0.1:0.7:0.1") == (
        "H_over_d",
        [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7],
        None,
    )
    assert parse_axis("dp=0.02,0.015") == ("dp", [0.02, 0.015], None)
    assert parse_axis("slope=1:10,1:20") == ("slope", ["1:10", "1:20"], None)
    assert parse_axis("shepard_every=0:60:30") == ("shepard_every", [0, 30, 60], None)
    assert parse_axis("slope=1:10") == ("slope", None, "1:10")
    assert parse_axis("gauges=[1,2]") == ("gauges", None, [1, 2])
    assert parse_axis("duration=2") == ("duration", None, 2)
    assert frange(0.7, 0.1, -0.3) == [0.7, 0.4, 0.1]
    with pytest.raises(ValueError, match="empty"):
        frange(0.1, 0.7, -0.1)


def test_sweep_command_prints_the_summary_table(core, tmp_path, capsys):
    args = ["sweep", "--set", "H_over_d=0.2,0.4", "--no-progress", "-o", str(tmp_path)]
    for key, value in TINY.items():
        args += ["--set", f"{key}={value}".replace(" ", "")]
    assert main(args) == 0
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert "H/H_target" in lines[0] and "R Synolakis (m)" in lines[0] and "broke" in lines[0]
    assert lines[2].split()[:2] == ["0.2", "complete"] and lines[3].split()[0] == "0.4"
    assert "sweep.nc" in out and (tmp_path / "sweep.nc").is_file()
    assert main(["sweep", "--set", "H_over_d=0.2,-1", *args[3:]]) == 1
    captured = capsys.readouterr()
    assert "case failed: H_over_d=-1" in captured.err and "failed" in captured.out


def test_progress_bar_counts_cases(base, tmp_path, capsys):
    ds = sphwave.sweep(base, output_dir=tmp_path, H_over_d=[-1.0, -2.0], progress=True)
    assert list(ds["status"].values) == ["failed", "failed"]
    err = capsys.readouterr().err
    assert "2/2" in err and "2 failed" in err


def test_unreadable_case_file_is_a_failure(base, tmp_path):
    from sphwave.parametric.combine import combine
    from sphwave.parametric.grid import make_grid
    from sphwave.parametric.task import Outcome

    grid = make_grid(base, {"H_over_d": [0.2]})
    ds = combine(
        grid, {grid[0].name: Outcome(grid[0].name, "complete")}, tmp_path, {"H_over_d": [0.2]}
    )
    assert (
        ds["status"].values[0] == "failed"
        and "same directory for the workers" in ds.attrs["failures"][0]
    )


def test_sweep_selects_gauges_by_position_and_joins_them_by_number(core, base, tmp_path):
    ds = sphwave.sweep(base, output_dir=tmp_path / "same", H_over_d=[0.2, 0.4], progress=False)
    assert ds["gauge_x"].dims == ("gauge",) and "gauge_x" in ds.xindexes
    eta = ds["eta"].sel(gauge_x=0.6)
    assert eta.dims == ("H_over_d", "time") and str(eta["gauge_name"].values) == "gauge_2"
    np.testing.assert_array_equal(eta.values, ds["eta"].isel(gauge=1).values)
    # default gauges every 1 m up to the shoreline: 1 gauge at flat_length 1, 2 at 2; joined by
    # number (gauge_1 with gauge_1), not by position, and then no index (gauge_x is 2-D)
    other = sphwave.Case(**{**TINY, "gauges": None})
    ds = sphwave.sweep(other, output_dir=tmp_path / "moved", flat_length=[1.0, 2.0], progress=False)
    assert ds["gauge_x"].dims == ("flat_length", "gauge") and "gauge_x" not in ds.xindexes
    np.testing.assert_array_equal(ds["gauge_x"].values, [[1.0, np.nan], [1.0, 2.0]])
    assert ds["eta"].sizes["gauge"] == 2
    assert np.isnan(ds["eta"].sel(flat_length=1.0).isel(gauge=1)).all()
