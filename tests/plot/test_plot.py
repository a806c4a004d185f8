"""Figures without a display (Agg): files are written and not blank; the still tank's picture
has the fluid, boundary and paddle areas its geometry says."""

from __future__ import annotations

import math
import warnings

import matplotlib
import numpy as np
import pytest
import xarray as xr

matplotlib.use("Agg")

import sphwave  # noqa: E402
from sphwave import plot  # noqa: E402
from sphwave.cli import main  # noqa: E402

TINY = dict(flat_length=1.0, dp=0.03, duration=0.2, output_interval=0.05, gauges=[0.3, 0.8])


@pytest.fixture
def still_run(fake_core, tmp_path):
    """A still tank (fake core) with snapshots: (Dataset, path of run.nc)."""
    out = tmp_path / "run.nc"
    ds = sphwave.simulate(output=out, snapshot_interval=0.1, **TINY)
    return ds, out


def pixels(fig):
    """RGB array (rows, cols, 3) of the figure's first axes, rendered by Agg."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    img = np.asarray(canvas.buffer_rgba())[:, :, :3].astype(int)
    box = fig.axes[0].get_window_extent()
    h = img.shape[0]
    return img[int(h - box.y1) + 2 : int(h - box.y0) - 2, int(box.x0) + 2 : int(box.x1) - 2]


def fraction_of(img, hex_color, tol=40):
    rgb = np.array(matplotlib.colors.to_rgb(hex_color)) * 255
    return float(np.mean(np.abs(img - rgb).max(axis=2) < tol))


def test_solitary_profile_and_crest_time():
    t = np.linspace(0.0, 10.0, 1001)
    eta = plot.solitary_profile(t, 4.0, 0.09, 0.3)
    assert eta.max() == pytest.approx(0.09) and t[np.argmax(eta)] == pytest.approx(4.0)
    reflected = eta + plot.solitary_profile(t, 8.0, 0.12, 0.3)  # a later, higher crest
    assert plot.crest_time(t, reflected, 0.09) == pytest.approx(4.0)
    assert math.isnan(plot.crest_time(t, np.full_like(t, np.nan), 0.09))


def synthetic_run(h=0.09, d=0.3, xs=(1.0, 3.0)):
    t = np.arange(0.0, 6.0, 0.05)
    c = math.sqrt(9.81 * (d + h))
    eta = np.stack([plot.solitary_profile(t, 1.0 + x / c, 0.9 * h, d) for x in xs], axis=1)
    return xr.Dataset(
        {"eta": (("time", "gauge"), eta), "runup": ("time", np.linspace(-0.01, 0.1, t.size))},
        coords={"time": t, "gauge_x": ("gauge", list(xs))},
        attrs={
            "wave_height": h,
            "depth": d,
            "title": "synthetic",
            "H_over_d": h / d,
            "slope": 45.0,
        },
    )


def test_gauges_overlays_theory_at_the_measured_crest(tmp_path):
    ds = synthetic_run()
    fig = plot.gauges(ds)
    assert len(fig.axes) == 2
    for ax in fig.axes:
        sph, theory = ax.lines[0], ax.lines[1]
        t_sph = sph.get_xdata()[np.argmax(sph.get_ydata())]
        t_th = theory.get_xdata()[np.argmax(theory.get_ydata())]
        assert t_th == pytest.approx(t_sph)
        assert max(theory.get_ydata()) == pytest.approx(0.09)  # the target H, not the measured
        assert ax.get_ylabel() == "η (m)"
    assert fig.axes[-1].get_xlabel() == "t (s)"
    f = tmp_path / "g.png"
    fig.savefig(f)
    assert f.stat().st_size > 5000


def test_gauges_refuses_a_dam_break_dataset():
    with pytest.raises(ValueError, match="eta"):
        plot.gauges(xr.Dataset({"x_front": ("time", [0.0])}))


def test_still_tank_picture_has_the_areas_of_its_geometry(still_run):
    """Guard against blank or mis-scaled plots: the fraction of the axes in each kind's colour
    matches that kind's area (particles x dp^2) over the view box's area."""
    _, out = still_run
    snaps = sphwave.read_snapshots(out)
    one = snaps.isel(time=0)
    fig = plot.snapshot(one, "kind")
    x0, x1 = fig.axes[0].get_xlim()
    z0, z1 = fig.axes[0].get_ylim()
    area = (x1 - x0) * (z1 - z0)
    dp = snaps.attrs["dp"]
    img = pixels(fig)
    kind = one.kind.values
    expected = {k: np.count_nonzero(kind == k) * dp**2 / area for k in (0, 1, 2)}
    measured = {k: fraction_of(img, plot.COLORS[k]) for k in (0, 1, 2)}
    # expected: fluid 0.22, boundary 0.16, paddle 0.035 of the picture
    assert expected[0] > 0.15 and expected[1] > 0.1 and expected[2] > 0.02
    for k in (0, 1, 2):
        assert measured[k] == pytest.approx(expected[k], rel=0.15), (k, measured, expected)
    white = fraction_of(img, "#ffffff", tol=10)
    assert white == pytest.approx(1.0 - sum(expected.values()), abs=0.1)


def test_snapshot_colourings_and_zoom(still_run, tmp_path):
    _, out = still_run
    for color in ("speed", "pressure"):
        fig = plot.snapshot(out, color, time=0.1, xlim=(-0.2, 0.6))
        assert fig.axes[0].get_xlim() == pytest.approx((-0.2, 0.6))
        assert fig.axes[0].get_aspect() == 1.0
        assert fig.axes[0].get_title() == "t = 0.10 s"
        img = pixels(fig)
        _, counts = np.unique(img.reshape(-1, 3), axis=0, return_counts=True)
        colours = int(np.count_nonzero(counts > 0.002 * counts.sum()))  # edges blend: not those
        # still water: speed 0 is one flat colour; pressure one colour per lattice row (10)
        assert colours > 10 if color == "pressure" else colours == 4
        assert fig.axes[1].get_ylabel() in ("speed |u| (m/s)", "pressure (Pa)")
        fig.savefig(tmp_path / f"{color}.png")
        assert (tmp_path / f"{color}.png").stat().st_size > 5000
    with pytest.raises(ValueError, match="color"):
        plot.snapshot(out, "vorticity")


@pytest.fixture(scope="module")
def real_run(core, tmp_path_factory):
    """A real tiny run with snapshots: the path of run.nc."""
    out = tmp_path_factory.mktemp("plot") / "run.nc"
    sphwave.simulate(output=out, snapshot_interval=0.1, progress=False, **TINY)
    return out


def test_real_snapshot_picture_and_colourings(real_run):
    """On a real run's last snapshot (the paddle has pushed the water for 0.2 s): the kind
    picture has the areas of the particles, as for still water (the particles keep their
    dp x dp cells to within the compression); speed and pressure each spread over many
    colours (still water would give one colour for speed). Catches a colouring by the
    wrong field (kind or a constant)."""
    snaps = sphwave.read_snapshots(real_run)
    last = snaps.isel(time=-1)
    fluid = last.kind.values == 0
    speed = np.hypot(last.u.values, last.w.values)[fluid]
    assert speed.max() > 0.05 and speed.std() > 0.01  # m/s: the water moves, unevenly
    fig = plot.snapshot(last, "kind")
    x0, x1 = fig.axes[0].get_xlim()
    z0, z1 = fig.axes[0].get_ylim()
    img = pixels(fig)
    dp = snaps.attrs["dp"]
    for k in (0, 1, 2):
        expected = np.count_nonzero(last.kind.values == k) * dp**2 / ((x1 - x0) * (z1 - z0))
        assert fraction_of(img, plot.COLORS[k]) == pytest.approx(expected, rel=0.15), k
    for color in ("speed", "pressure"):
        fig = plot.snapshot(real_run, color)
        assert fig.axes[0].get_title() == "t = 0.20 s"
        img = pixels(fig)
        _, counts = np.unique(img.reshape(-1, 3), axis=0, return_counts=True)
        colours = int(np.count_nonzero(counts > 0.002 * counts.sum()))
        assert colours > 10, (color, colours)


def test_runup_from_a_mapping_a_frame_and_runs(tmp_path):
    table = {"H_over_d": [0.1, 0.3, 0.5], "runup_max": [0.04, 0.15, 0.28]}
    fig = plot.runup(table, depth=0.3, slope=45.0)
    ax = fig.axes[0]
    pts, law = ax.lines[0], ax.lines[1]
    np.testing.assert_allclose(pts.get_ydata(), np.array(table["runup_max"]) / 0.3)
    np.testing.assert_allclose(law.get_ydata(), 2.831 * law.get_xdata() ** 1.25)
    assert "H/d" in ax.get_xlabel() and "R/d" in ax.get_ylabel()
    pd = pytest.importorskip("pandas")
    frame = pd.DataFrame({**table, "depth": 0.3, "slope": [45.0, 45.0, "1:2"]})
    fig = plot.runup(frame)
    assert len(fig.axes[0].lines) == 4  # two slopes: points and law each
    fig = plot.runup([synthetic_run(), synthetic_run(h=0.15)])
    np.testing.assert_allclose(fig.axes[0].lines[0].get_xdata(), [0.3, 0.5])
    fig.savefig(tmp_path / "r.png")
    assert (tmp_path / "r.png").stat().st_size > 5000


def test_runup_reads_a_summary_dataset():
    summary = xr.Dataset({"runup_max": ("H_over_d", [0.05, 0.12])}, coords={"H_over_d": [0.2, 0.4]})
    ax = plot.runup(summary).axes[0]
    np.testing.assert_allclose(ax.lines[0].get_xdata(), [0.2, 0.4])
    with pytest.raises(ValueError, match="runup_max"):
        plot.runup({"H_over_d": [0.1]})


def test_animate_gif_and_mp4_fallback(still_run, tmp_path, monkeypatch):
    from PIL import Image

    import sphwave.plot.animation as animation

    _, out = still_run
    gif = sphwave.animate(out, tmp_path / "tank.gif", "pressure", fps=5, width=5, dpi=50)
    with Image.open(gif) as im:
        assert im.n_frames == 3 and im.size[0] > 100
    monkeypatch.setattr(animation, "ffmpeg_available", lambda: False)
    with pytest.warns(UserWarning, match="ffmpeg"):
        got = sphwave.animate(out, tmp_path / "movie.mp4", width=5, dpi=50, every=2)
    assert got.suffix == ".gif" and got.stat().st_size > 0
    with pytest.raises(ValueError, match="gif"):
        sphwave.animate(out, tmp_path / "movie.avi")


def test_animate_mp4_when_ffmpeg_is_there(still_run, tmp_path):
    import sphwave.plot.animation as animation

    if not animation.ffmpeg_available():
        pytest.skip("no ffmpeg")
    _, out = still_run
    mp4 = sphwave.animate(out, tmp_path / "tank.mp4", width=5, dpi=50)
    assert mp4.suffix == ".mp4" and mp4.stat().st_size > 1000


def test_cli_plot_writes_the_figures(still_run, tmp_path, capsys):
    _, out = still_run
    figs = tmp_path / "figures"
    assert main(["plot", str(out), "-o", str(figs), "--dpi", "50"]) == 0
    names = sorted(p.name for p in figs.iterdir())
    assert names == ["run.gif", "run_gauges.png", "run_snapshot.png"]
    assert all((figs / n).stat().st_size > 1000 for n in names)
    assert "wrote" in capsys.readouterr().out


def test_cli_plot_without_snapshots_and_bad_file(fake_core, tmp_path, capsys):
    out = tmp_path / "plain.nc"
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sphwave.simulate(output=out, **TINY)
    assert main(["plot", str(out), "-o", str(tmp_path / "f")]) == 0
    assert [p.name for p in (tmp_path / "f").iterdir()] == ["plain_gauges.png"]
    assert "no snapshots" in capsys.readouterr().err
    assert main(["plot", str(tmp_path / "missing.nc")]) == 1
