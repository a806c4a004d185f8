"""The study's plan (issue 13 sections 4-5): which runs, with which scheme, under which names
(no core run: the cases are only built)."""

from __future__ import annotations

from _sphwave import PAPER_RATIOS
from plan import PAPER, PROPAGATION_RATIOS, SCHEME_PROBES, plan


def by_name(resolution=30.0, convergence=(15.0, 30.0)):
    runs = plan(resolution, list(convergence))
    names = [r.name for r in runs]
    assert len(names) == len(set(names)), "run names must be unique"
    return {r.name: r for r in runs}


def test_the_main_study_runs_the_default_scheme_and_the_second_the_papers():
    runs = by_name()
    default = runs["hd_goring_Hd0.300_dpd30"].case.scheme
    assert default != "paper"  # whatever the default is, the main study takes it
    for law in ("goring", "rayleigh"):
        for ratio in PAPER_RATIOS:
            assert runs[f"hd_{law}_Hd{ratio:.3f}_dpd30"].case.scheme == default
            assert runs[f"hdp_{law}_Hd{ratio:.3f}_dpd15"].case.scheme == "paper"
    assert runs["hdp_goring_Hd0.300_dpd30"].case.scheme == "paper"
    assert "hdp_rayleigh_Hd0.300_dpd30" not in runs and "hdp_goring_Hd0.500_dpd30" not in runs
    assert not any(n.startswith("hdw_") for n in runs)  # the old kernel study is gone
    for tag, scheme in (("", default), ("_paper", "paper")):
        for ratio in (0.794, 2.0):
            case = runs[f"breaking{tag}_Hd{ratio:.3f}_dpd30"].case
            assert case.scheme == scheme and case.snapshot_interval is not None
    assert PAPER == {"scheme": "paper"}


def test_convergence_and_propagation_resolutions():
    runs = by_name()
    assert "hd_goring_Hd0.300_dpd15" in runs and "hd_goring_Hd0.300_dpd60" not in runs
    for res in (15, 30):
        for ratio in PROPAGATION_RATIOS:
            case = runs[f"prop_Hd{ratio:.3f}_dpd{res}"].case
            assert type(case).__name__ == "SolitaryWave" and case.scheme != "paper"
            assert abs(case.depth / case.dp - res) < 1e-9 and case.H_over_d == ratio
    for ratio in PROPAGATION_RATIOS:
        assert runs[f"propp_Hd{ratio:.3f}_dpd15"].case.scheme == "paper"
    assert not any(n.startswith("propp_") and n.endswith("dpd30") for n in runs)
    fine = by_name(convergence=(15.0, 30.0, 60.0))
    assert "hd_goring_Hd0.300_dpd60" in fine and "prop_Hd0.300_dpd60" in fine
    assert "prop_Hd0.100_dpd60" in fine and "prop_Hd0.600_dpd60" in fine
    assert "prop_Hd0.200_dpd60" not in fine


def test_propagation_gauges_cover_20_depths_from_ahead_of_the_crest():
    case = by_name()["prop_Hd0.300_dpd15"].case
    g = list(case.gauges)
    assert len(g) == 11 and g[0] > case.x0
    assert abs((g[-1] - g[0]) / case.depth - 20.0) < 1e-9


def test_scheme_probes_change_one_setting_of_the_default_each():
    runs = by_name()
    base = runs["hd_goring_Hd0.300_dpd15"].case
    fields = (
        "kernel",
        "coef_h",
        "viscosity",
        "alpha",
        "shepard_every",
        "delta",
        "boundary",
        "shifting",
        "integrator",
        "cfl",
    )
    for label, options in SCHEME_PROBES.items():
        probe = runs[f"scheme_{label}_dpd15"].case
        changed = {f for f in fields if getattr(probe, f) != getattr(base, f)}
        assert changed and changed <= set(options), (label, changed)
        assert probe.scheme == base.scheme
    assert set(SCHEME_PROBES) == {
        "cubic_h1.3",
        "artificial_alpha0.01",
        "shepard30_delta0",
        "mdbc_slip",
        "shifting2",
        "symplectic_cfl0.2",
    }


def test_the_paper_scheme_probes_and_breaking_come_first():
    runs = plan(15.0, [10.0, 15.0])
    assert runs[0].name == "breaking_Hd0.794_dpd15"
    for name in ("damping_alpha0.01_dpd10", "damping_alpha0.005_dpd10", "sound_c20_dpd10"):
        assert next(r for r in runs if r.name == name).case.scheme == "paper"


def test_duration_cuts_the_propagation_runs_short():
    short = {r.name: r for r in plan(30.0, [15.0, 30.0], duration=1.0)}
    assert short["prop_Hd0.300_dpd15"].case.duration == 1.0
    assert by_name()["prop_Hd0.300_dpd15"].case.duration > 3.0  # its 20 d of travel
