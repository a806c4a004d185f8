"""The targets of issue 13 section 5 (``text_targets``): each status flips when its number
crosses the threshold, on stand-in measurements (no core, no files, < 1 s).

The stand-ins carry only what the targets read: a tank run's segment celerities over c3, H(4)/H,
decay and run-up over Synolakis' law at the toe; a propagation run's crest lost and celerity
over c3 x c_wc/sqrt(g d). Every default stand-in meets its target with room to spare; each test
moves one number across its threshold.
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from _sphwave import PAPER_RATIOS
from text_targets import (
    PROPAGATION_TARGET_RATIOS,
    TARGETS,
    propagation_target_lines,
    target_lines,
    targets,
)


def tank(law, ratio, res=30.0, prefix="hd", seg=1.004, h4=1.01, decay=0.01, runup=1.02):
    return SimpleNamespace(
        name=f"{prefix}_{law}_Hd{ratio:.3f}_dpd{res:g}",
        ratio=ratio,
        c_segment_ratios=[seg, 1.0, 1.0],
        h4=h4,
        decay=decay,
        runup=runup,
        runup_theory_toe=1.0,
        runup_linear_toe=1.0,
        attrs={"wall_time": 100.0 if prefix == "hd" else 50.0, "simulated_time": 10.0},
    )


def prop(ratio, res=30.0, prefix="prop", lost=0.005, c=1.002):
    return SimpleNamespace(
        name=f"{prefix}_Hd{ratio:.3f}_dpd{res:g}",
        ratio=ratio,
        h_lost=lost,
        c_ratio=c,
        c_ratio_halves=(c, c),
    )


def stand_ins(changed=None, ratios=PAPER_RATIOS):
    """Rows of a complete default study at d/dp 30 (and 15 for the propagation's fall with dp),
    the paper's H/d = 0.3 Goring run for the cost; ``changed``: name -> {field: value}."""
    laws = ("goring", "rayleigh", "exact")
    rows = {r.name: r for law in laws for v in ratios for r in [tank(law, v)]}
    rows["hdp_goring_Hd0.300_dpd30"] = tank("goring", 0.3, prefix="hdp")
    props = {r.name: r for v in PROPAGATION_TARGET_RATIOS for r in [prop(v)]}
    props |= {
        r.name: r for v in PROPAGATION_TARGET_RATIOS for r in [prop(v, 15.0, lost=0.02, c=1.01)]
    }
    dss = {
        "breaking_Hd0.794_dpd30": SimpleNamespace(
            attrs={"broke": 1, "break_x": 4.2, "break_t": 3.1}
        ),
        "breaking_exact_Hd0.794_dpd30": SimpleNamespace(
            attrs={"broke": 1, "break_x": 4.3, "break_t": 3.2}
        ),
    }
    for name, fields in (changed or {}).items():
        target = rows.get(name) or props.get(name) or dss[name]
        for k, v in fields.items():
            if target is dss.get(name):
                target.attrs[k] = v
            else:
                setattr(target, k, v)
    return rows, props, dss


def status(what: str, **changed) -> str:
    rows, props, dss = stand_ins(changed.get("changed"))
    hits = [
        t.status()
        for t in targets(rows, props, dss, 30.0, resolutions=(15.0, 30.0))
        if t.what.startswith(what)
    ]
    assert len(hits) == 1, what
    return hits[0]


CASES = [
    # (target, run name, field, value just inside, value just outside)
    ("propagation, H/d 0.1-0.6: crest", "prop_Hd0.400_dpd30", "h_lost", 0.0099, 0.0101),
    ("propagation: celerity", "prop_Hd0.600_dpd30", "c_ratio", 1.0049, 1.0051),
    ("propagation: celerity", "prop_Hd0.100_dpd30", "c_ratio", 0.9951, 0.9949),
    (
        "tank, both laws",
        "hd_rayleigh_Hd0.700_dpd30",
        "c_segment_ratios",
        [1.0, 0.991, 1.0],
        [1.0, 0.989, 1.0],
    ),
    ("crest at x = 4 m within 3 % of H (rayleigh", "hd_rayleigh_Hd0.200_dpd30", "h4", 0.971, 0.969),
    ("crest decay 2 -> 8 m < 2 % (Rayleigh", "hd_rayleigh_Hd0.500_dpd30", "decay", 0.0199, 0.0201),
    (
        "crest decay 2 -> 8 m < 2 % (Rayleigh",
        "hd_rayleigh_Hd0.100_dpd30",
        "decay",
        -0.0199,
        -0.0201,
    ),
    ("run-up within 5 % of Synolakis' law", "hd_goring_Hd0.400_dpd30", "runup", 1.049, 1.051),
    ("breaking, H/d", "breaking_Hd0.794_dpd30", "break_x", 4.49, 4.51),
]


def test_the_exact_laws_breaking_is_beside_the_target_and_does_not_decide_it():
    what = "breaking with the exact paddle law"
    assert status(what) == "within (beside the target)"
    far = {"breaking_exact_Hd0.794_dpd30": {"break_x": 4.51}}
    assert status(what, changed=far) == "outside (beside the target)"
    assert status("breaking, H/d = 0.794", changed=far) == "**met**"
    rows, props, dss = stand_ins()
    del dss["breaking_exact_Hd0.794_dpd30"]
    found = targets(rows, props, dss, 30.0, resolutions=(15.0, 30.0))
    row = next(t for t in found if t.what.startswith(what))
    assert row.measured == "not run" and row.status() == "not measured"


@pytest.mark.parametrize(("what", "name", "field", "inside", "outside"), CASES)
def test_each_target_flips_at_its_threshold(what, name, field, inside, outside):
    assert status(what, changed={name: {field: inside}}) == "**met**"
    assert status(what, changed={name: {field: outside}}) == "**missed**"


def test_every_target_of_the_complete_stand_in_study_is_met_and_cost_is_reported():
    rows, props, dss = stand_ins()
    found = targets(rows, props, dss, 30.0, resolutions=(15.0, 30.0))
    # 10 of the issue, 6 beside them (the settled wave's celerity; the exact law's celerity,
    # crest, decay and breaking; the linear run-up) and Goring's crest at 4 m
    assert len(found) == 16
    assert sum(t.beside for t in found) == 7
    assert all(t.status() == "within (beside the target)" for t in found if t.beside)
    assert {t.what: t.status() for t in found if not t.reported} == {
        t.what: "**met**" for t in found if not t.reported
    }
    cost = next(t for t in found if t.what.startswith("cost"))
    assert (
        cost.status() == "reported" and "default 10 s/s, paper 5 s/s (ratio 2.00)" in cost.measured
    )


def test_targets_outside_their_range_do_not_count():
    # decay is a target for Rayleigh H/d <= 0.5 only; run-up for H/d 0.1-0.4; H(4) for Rayleigh
    decay = "crest decay 2 -> 8 m < 2 % (Rayleigh"
    assert status(decay, changed={"hd_rayleigh_Hd0.600_dpd30": {"decay": 0.2}}) == "**met**"
    runup = "run-up within 5 % of Synolakis' law"
    assert status(runup, changed={"hd_goring_Hd0.500_dpd30": {"runup": 2.0}}) == "**met**"
    goring = "crest at x = 4 m within 3 % of H (goring"
    outside = "outside (beside the target)"
    assert status(goring, changed={"hd_goring_Hd0.300_dpd30": {"h4": 0.5}}) == outside
    # the exact law's runs and the linear solution do not decide the targets
    assert status(runup, changed={"hd_exact_Hd0.300_dpd30": {"runup": 2.0}}) == "**met**"
    assert (
        status("tank, both laws", changed={"hd_exact_Hd0.300_dpd30": {"c_segment_ratios": [1.1]}})
        == "**met**"
    )
    assert (
        status(
            "crest at x = 4 m within 3 % of H (rayleigh",
            changed={"hd_exact_Hd0.300_dpd30": {"h4": 0.5}},
        )
        == "**met**"
    )


BESIDE = [
    ("tank, the exact law", "c_segment_ratios", [1.0, 0.991, 1.0], [1.0, 0.989, 1.0], "exact"),
    ("crest at x = 4 m within 3 % of H (exact", "h4", 0.971, 0.969, "exact"),
    ("crest decay 2 -> 8 m < 2 % (Exact", "decay", 0.0199, 0.0201, "exact"),
    ("run-up within 5 % of Synolakis' linear", "runup", 1.049, 1.051, "exact"),
    ("run-up within 5 % of Synolakis' linear", "runup", 1.049, 1.051, "rayleigh"),
]


@pytest.mark.parametrize(("what", "field", "inside", "outside", "law"), BESIDE)
def test_the_lines_beside_the_targets_flip_at_the_same_thresholds(
    what, field, inside, outside, law
):
    name = f"hd_{law}_Hd0.300_dpd30"
    assert status(what, changed={name: {field: inside}}) == "within (beside the target)"
    assert status(what, changed={name: {field: outside}}) == "outside (beside the target)"


def test_the_settled_celerity_is_beside_the_target_and_does_not_decide_it():
    """The celerity over the second half of the path flips at the celerity's 0.5 %; the
    target itself reads the whole path's."""
    what, target = "propagation: the same over the second half", "propagation: celerity"
    run = "prop_Hd0.100_dpd30"
    assert status(what) == "within (beside the target)"
    late = {run: {"c_ratio_halves": (1.0, 1.0051)}}
    assert status(what, changed=late) == "outside (beside the target)"
    assert status(target, changed=late) == "**met**"
    whole = {run: {"c_ratio": 1.0063, "c_ratio_halves": (1.008, 1.0049)}}
    assert status(what, changed=whole) == "within (beside the target)"
    assert status(target, changed=whole) == "**missed**"


def test_errors_that_grow_with_resolution_miss_the_convergence_target():
    what = "propagation: loss and celerity errors fall"
    assert status(what) == "**met**"
    assert status(what, changed={"prop_Hd0.300_dpd30": {"h_lost": 0.021}}) == "**missed**"
    assert status(what, changed={"prop_Hd0.300_dpd30": {"c_ratio": 0.985}}) == "**missed**"


def test_missing_runs_are_not_measured_but_a_measured_miss_is_a_miss():
    rows, props, dss = stand_ins()
    del (
        rows["hd_rayleigh_Hd0.300_dpd30"],
        props["prop_Hd0.200_dpd30"],
        dss["breaking_Hd0.794_dpd30"],
    )
    del rows["hdp_goring_Hd0.300_dpd30"]
    by = {t.what.split(":")[0]: t for t in targets(rows, props, dss, 30.0, resolutions=(15.0,))}
    assert by["propagation, H/d 0.1-0.6"].status() == "not measured"
    assert "5 of 6 measured" in by["propagation, H/d 0.1-0.6"].measured
    assert by["crest decay 2 -> 8 m < 2 % (Rayleigh, H/d <= 0.5)"].status() == "not measured"
    assert by["propagation"].status() == "not measured"  # the fall with dp: one d/dp only
    assert by["breaking, H/d = 0.794"].measured == "not run"
    assert (
        by["cost"].status() == "not measured" and "hdp_goring_Hd0.300_dpd30" in by["cost"].measured
    )
    props["prop_Hd0.300_dpd30"].h_lost = 0.05
    by = {t.what.split(":")[0]: t for t in targets(rows, props, dss, 30.0, resolutions=(15.0,))}
    assert by["propagation, H/d 0.1-0.6"].status() == "**missed**"


def test_the_paper_scheme_targets_read_its_own_runs():
    rows, props, dss = stand_ins()
    lines = target_lines(rows, props, dss, 30.0, paper=True)
    assert any(
        "| propp_, d/dp = 30 | no measured runs (0 of 6) | not measured |" in s for s in lines
    )
    assert any(
        s.startswith("| breaking") and "breaking_paper_Hd0.794_dpd30 | not run |" in s
        for s in lines
    )
    assert not any(s.startswith("| cost") for s in lines)
    assert TARGETS["prop_loss"] == 0.01  # the numbers, one home


def test_the_propagation_targets_alone_read_the_runs_at_their_resolution():
    """A d/dp 15 study with propagation runs at 30: their loss and celerity rows at 30 only."""
    _, props, _ = stand_ins()
    lines = propagation_target_lines(props, 30.0, (15.0, 30.0))
    assert len(lines) == 5 and all("prop_, d/dp = 30" in s for s in lines[2:])
    assert all(s.endswith("| **met** |") for s in lines[2:4])
    assert lines[4].endswith("| within (beside the target) |")
    props["prop_Hd0.500_dpd30"].h_lost = 0.0101
    lines = propagation_target_lines(props, 30.0, (15.0, 30.0))
    assert lines[2].endswith("| **missed** |") and "H/d = 0.5" in lines[2]
    assert propagation_target_lines(props, 60.0, (15.0, 30.0)) == []


def test_the_worst_loss_and_celerity_say_which_way_they_miss():
    """A crest that grows along the path misses the loss target as much as one that shrinks,
    and the line says "gained"; a slow wave's celerity says "slow"."""
    _, props, _ = stand_ins()
    props["prop_Hd0.100_dpd30"].h_lost = -0.0141
    props["prop_Hd0.300_dpd30"].c_ratio = 0.993
    lines = propagation_target_lines(props, 30.0, (15.0, 30.0))
    assert "worst 1.41 % gained (H/d = 0.1;" in lines[2] and lines[2].endswith("| **missed** |")
    assert "worst 0.70 % slow (H/d = 0.3;" in lines[3] and lines[3].endswith("| **missed** |")
    props["prop_Hd0.100_dpd30"].h_lost = 0.0141
    lines = propagation_target_lines(props, 30.0, (15.0, 30.0))
    assert "worst 1.41 % lost (H/d = 0.1;" in lines[2]
