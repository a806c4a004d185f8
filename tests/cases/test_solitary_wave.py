"""The propagation-only case (sphwave.SolitaryWave): its initial field against Grimshaw's
third-order closed forms (Fenton 1972), its input checks, and short runs: the crest's height
and speed, the energy, determinism."""

from __future__ import annotations

import math

import numpy as np
import pytest

import sphwave
from sphwave import _core
from sphwave.cases.casefile import case_from_mapping, parse_assignment
from sphwave.cases.particles import FLUID, tait_density
from sphwave.cases.presets import named_case, resolve_case
from sphwave.cases.solitary.case import solitary_particles, theory_celerity
from sphwave.cases.solitary.probe import solitary_scenario
from sphwave.measure.crest import celerity_fit
from sphwave.measure.propagation import propagation
from sphwave.physics.constants import GRAVITY, RHO0
from sphwave.physics.solitary import (
    celerity_grimshaw,
    excess_volume_grimshaw,
    k_grimshaw,
    long_wave_speed_compressible,
    pressure_grimshaw,
    surface_grimshaw,
    velocity_grimshaw,
)
from sphwave.physics.solitary_exact import (
    celerity_exact,
    pressure_exact,
    surface_exact,
    velocity_exact,
)

D = 0.3


def _columns(case: sphwave.SolitaryWave) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Column x, top fluid particle z + dp/2 and eta(x) of the case's initial particles."""
    p = solitary_particles(case)
    fluid = p.kind == FLUID
    cols, inv = np.unique(np.floor(p.x[fluid] / case.dp).astype(int), return_inverse=True)
    top = np.full(cols.size, -np.inf)
    np.maximum.at(top, inv, p.z[fluid])
    x = (cols + 0.5) * case.dp
    return x, top + 0.5 * case.dp, surface_grimshaw(x, case.wave_height, D, case.x0)


@pytest.mark.parametrize("ratio", [0.1, 0.3, 0.5])
def test_initial_surface_and_excess_volume(ratio: float) -> None:
    """Each column's water (cell centres below d + eta) reaches d + eta to within dp/2; the
    fluid's volume N dp^2 less d L is the wave's excess volume V = (d/alpha)(2 eps - eps^2/2 +
    2 eps^3/25) less the lattice's deficit, in [-0.4 dp / alpha, 0], and the deficit halves
    when dp does. The deficit: a column's height is d + eta rounded to the lattice, and along
    the exponential tails (eta = 4 H exp(-2 alpha |x|), dx = d eta / (2 alpha eta)) the columns
    with eta < dp/2 lose all of it, dp / (2 alpha) over both tails, those between dp/2 and
    3 dp/2 gain dp (ln 3 - 1) / alpha, the next bands 0.03 dp / alpha: net 0.365 dp / alpha
    (measured 0.27, 0.29, 0.35 dp / alpha for H/d = 0.1, 0.3, 0.5 at d/dp = 10). A first-order
    k makes the wave 14 % narrower at H/d = 0.3, twice the bound."""
    errors = []
    for n in (10, 20):
        case = sphwave.SolitaryWave(H_over_d=ratio, dp=D / n, travel=2.0, theory="grimshaw")
        _, top, eta = _columns(case)
        assert np.abs(top - (D + eta)).max() <= 0.5 * case.dp + 1e-12
        excess = solitary_particles(case).n_fluid * case.dp**2 - D * case.tank_length
        alpha = k_grimshaw(case.wave_height, D)
        errors.append((excess - excess_volume_grimshaw(case.wave_height, D)) * alpha / case.dp)
    assert all(-0.4 <= e <= 0.0 for e in errors), errors
    assert errors[1] / errors[0] == pytest.approx(1.0, abs=0.25)  # the deficit is O(dp)


@pytest.mark.parametrize("ratio", [0.1, 0.6])
def test_the_columns_placement_holds_the_waves_volume_in_every_column(ratio: float) -> None:
    """placement="columns": the column at x holds n = round((d + eta)/dp) fluid particles
    spaced s = (d + eta)/n from s/2 up, of mass rho0 dp s, so that its particles' volume
    sum m / rho0 is (d + eta) dp exactly (the lattice's misses 0.27-0.35 dp / alpha, above);
    velocities the theory's at the particles, densities the Tait density of its pressure."""
    case = sphwave.SolitaryWave(H_over_d=ratio, dp=D / 15, travel=2.0, placement="columns")
    p = solitary_particles(case)
    fluid = p.kind == FLUID
    x, z, m = p.x[fluid], p.z[fluid], p.mass[fluid]
    cols, inv, count = np.unique(
        np.floor(x / case.dp).astype(int), return_inverse=True, return_counts=True
    )
    level = D + surface_exact((cols + 0.5) * case.dp, case.wave_height, D, case.x0)
    assert np.array_equal(count, np.maximum(np.rint(level / case.dp), 1))
    spacing = level / count
    k = np.rint(z / spacing[inv] - 0.5)
    assert np.allclose(z, (k + 0.5) * spacing[inv], rtol=0, atol=1e-12)
    assert np.allclose(m, RHO0 * case.dp * spacing[inv], rtol=1e-15, atol=0)
    volume = np.bincount(inv, weights=m / RHO0)
    assert np.allclose(volume, level * case.dp, rtol=1e-13, atol=0)
    assert np.all(p.mass[~fluid] == RHO0 * case.dp**2)
    u, w = velocity_exact(x, z, case.wave_height, D, case.x0)
    assert np.array_equal(p.vx[fluid], u) and np.array_equal(p.vz[fluid], w)
    pressure = np.maximum(pressure_exact(x, z, case.wave_height, D, RHO0, case.x0), 0.0)
    assert np.array_equal(p.rho[fluid], tait_density(pressure, case.c0))
    lattice = solitary_particles(case.replace(placement="lattice"))
    assert lattice.masses.size == 0  # the lattice keeps rho0 dp^2 (and its bits)
    with pytest.raises(ValueError, match="placement must be one of"):
        sphwave.SolitaryWave(placement="staggered")


def test_initial_velocity_pressure_and_density() -> None:
    """Fluid particles carry the series' u, w (boundaries are at rest); every particle the Tait
    density of the series' pressure; far from the crest (> 12 / alpha) that is the still
    water's hydrostatic density of Particles.set_hydrostatic, to 1e-12."""
    case = sphwave.SolitaryWave(H_over_d=0.4, theory="grimshaw")
    p = solitary_particles(case)
    h, fluid = case.wave_height, p.kind == FLUID
    u, w = velocity_grimshaw(p.x, p.z, h, D, case.x0)
    assert np.array_equal(p.vx[fluid], u[fluid]) and np.array_equal(p.vz[fluid], w[fluid])
    assert not p.vx[~fluid].any() and not p.vz[~fluid].any()
    crest = np.argmin(np.abs(p.x - case.x0) + np.abs(p.z - 0.5 * case.dp) + 9 * ~fluid)
    # bed velocity at the crest, eps - 3/4 eps^2 + 21/40 eps^3, within dp/2 of it: 0.5 % lower
    bed = 0.4 - 0.75 * 0.4**2 + 21 / 40 * 0.4**3
    assert p.vx[crest] / math.sqrt(GRAVITY * D) == pytest.approx(bed, rel=0.005)
    below = p.z <= D + surface_grimshaw(p.x, h, D, case.x0)
    pressure = np.maximum(pressure_grimshaw(p.x, p.z, h, D, RHO0, case.x0), 0.0)
    assert np.array_equal(p.rho[below], tait_density(pressure, case.c0)[below])
    far = np.abs(p.x - case.x0) > 12.0 / k_grimshaw(h, D)
    still = np.copy(p.rho)
    p.set_hydrostatic(D, case.c0)
    assert np.allclose(still[far], p.rho[far], rtol=1e-12, atol=0)


def test_exact_initial_state() -> None:
    """theory="exact" at H/d = 0.6: each column's water reaches d + eta of the exact wave to
    within dp/2; fluid particles carry its u, w (boundaries at rest), every particle below the
    surface the Tait density of its pressure, zero pressure above; the default duration and
    the recorded celerity are the exact wave's speed (0.33 % below Grimshaw's here)."""
    case = sphwave.SolitaryWave(H_over_d=0.6, theory="exact", travel=2.0)
    h = case.wave_height
    p = solitary_particles(case)
    fluid = p.kind == FLUID
    cols, inv = np.unique(np.floor(p.x[fluid] / case.dp).astype(int), return_inverse=True)
    top = np.full(cols.size, -np.inf)
    np.maximum.at(top, inv, p.z[fluid])
    eta = surface_exact((cols + 0.5) * case.dp, h, D, case.x0)
    assert np.abs(top + 0.5 * case.dp - (D + eta)).max() <= 0.5 * case.dp + 1e-12
    u, w = velocity_exact(p.x[fluid], p.z[fluid], h, D, case.x0)
    assert np.array_equal(p.vx[fluid], u) and np.array_equal(p.vz[fluid], w)
    assert not p.vx[~fluid].any() and not p.vz[~fluid].any()
    below = p.z <= D + surface_exact(p.x, h, D, case.x0)
    pressure = np.maximum(pressure_exact(p.x[below], p.z[below], h, D, RHO0, case.x0), 0.0)
    assert np.array_equal(p.rho[below], tait_density(pressure, case.c0))
    assert np.array_equal(p.rho[~below], tait_density(np.zeros((~below).sum()), case.c0))
    assert case.celerity == celerity_exact(h, D) < 0.997 * celerity_grimshaw(h, D)
    attrs = solitary_scenario(case).attrs
    assert attrs["theory"] == "exact" and attrs["celerity"] == case.celerity


def test_the_smallest_h_over_d_has_one_home_in_the_physics() -> None:
    """The case's lower bound of H/d is the exact theory's (one definition, imported), for
    either theory, and the case refuses what the theory would."""
    from sphwave.cases.solitary import case
    from sphwave.physics import solitary_exact

    assert case.MIN_H_OVER_D is solitary_exact.MIN_H_OVER_D
    below = solitary_exact.MIN_H_OVER_D * 0.999
    for theory in ("exact", "grimshaw"):
        with pytest.raises(ValueError, match=rf"H_over_d must be in \[{below / 0.999:g}, "):
            sphwave.SolitaryWave(H_over_d=below, theory=theory)
    with pytest.raises(ValueError, match=r"H_over_d must be in \[0.001, 0.8\]"):
        solitary_exact.exact_wave(below)


def test_theory_is_checked_and_reachable_from_files_and_the_cli() -> None:
    """An unknown theory is refused naming the parameter and its values; H/d above 0.6 needs
    the exact theory, which takes it up to 0.78; a case file and ``--set`` choose it."""
    with pytest.raises(ValueError, match=r"theory must be one of \('exact', 'grimshaw'\)"):
        sphwave.SolitaryWave(theory="stokes")
    with pytest.raises(ValueError, match=r"H_over_d must be in \[0.001, 0.6\]"):
        sphwave.SolitaryWave(H_over_d=0.7, theory="grimshaw")
    with pytest.raises(ValueError, match=r"H_over_d must be in \[0.001, 0.78\]"):
        sphwave.SolitaryWave(H_over_d=0.79, theory="exact")
    assert sphwave.SolitaryWave(H_over_d=0.7, theory="exact").H_over_d == 0.7
    mapping = {"type": "solitary", "theory": "exact", "H_over_d": 0.65}
    assert case_from_mapping(mapping).theory == "exact"
    overrides = dict([parse_assignment('theory="exact"')])
    assert resolve_case(named_case("solitary:0.3"), overrides).theory == "exact"


def _initial_energies(n: int) -> tuple[float, float, float, float]:
    """The probe's E_k and E_p at t = 0 (the engine built, not stepped) and the series' on
    unbounded water, H/d = 0.3, d/dp = ``n``."""
    case = sphwave.SolitaryWave(H_over_d=0.3, dp=D / n, travel=2.0, theory="grimshaw")
    sc = solitary_scenario(case)
    record = sc.probe.sample(_core.Engine(**sc.particles.engine_arrays(), **sc.engine_kwargs), 0.0)
    h, length = case.wave_height, case.tank_length
    x = np.linspace(0.0, length, 8001)
    eta = surface_grimshaw(x, h, D, case.x0)
    s = np.linspace(0.0, 1.0, 201)
    z = (D + eta)[:, None] * s[None, :]
    u, w = velocity_grimshaw(x[:, None], z, h, D, case.x0)
    ek_exact = 0.5 * RHO0 * np.trapezoid(np.trapezoid(u * u + w * w, s, axis=1) * (D + eta), x)
    ep_exact = 0.5 * RHO0 * GRAVITY * np.trapezoid(eta**2, x)
    return record["energy_kinetic"], record["energy_potential"], ek_exact, ep_exact


def test_initial_energies_against_the_closed_forms() -> None:
    """E_k = sum m |v|^2 / 2 against (rho0/2) int int |u|^2 dz dx of the series (quadrature),
    E_p = (rho0 g / 2) sum (eta_i - a)^2 dp from the surface read every dp (a = the undisturbed
    level, mean(eta) - V / L) against (rho0 g / 2) int eta^2 dx of the series, the solitary
    wave's potential energy on unbounded water (together 73.6 J/m here, 1.099 times the
    first-order 8 / (3 sqrt 3) rho0 g d^3 eps^(3/2)). Both differ from the continuum by the
    lattice's rounding of each column to whole dp, O(dp): measured E_k -0.9, +0.09 %, E_p
    -5.9, +1.0 %, E -3.3, +0.5 % at d/dp = 15, 30 (+0.4, +5.4, +2.8 % at 10). Without the
    - V / L in a, E_p is 23 % low (the wave's volume spread over this 8 m tank)."""
    coarse, fine = _initial_energies(15), _initial_energies(30)
    for (ek, ep, ek_exact, ep_exact), tol in ((coarse, 1.0), (fine, 0.25)):
        assert ek == pytest.approx(ek_exact, rel=0.02 * tol)
        assert ep == pytest.approx(ep_exact, rel=0.08 * tol)
        assert ek + ep == pytest.approx(ek_exact + ep_exact, rel=0.04 * tol)
    assert 1.05 < fine[2] / fine[3] < 1.1  # a solitary wave carries more kinetic energy


SCHEMES = {
    "paper": dict(kernel="cubic", coef_h=1.3, viscosity="artificial", shepard_every=30),
    "wendland": dict(
        kernel="wendland", coef_h=2.0, viscosity="laminar", delta=0.1, shepard_every=0
    ),
}


@pytest.mark.parametrize("scheme", sorted(SCHEMES))
def test_a_still_tank_has_no_wave_energy(scheme: str) -> None:
    """The case's tank with still water at rest (no wave), 1 s under either scheme: the wave
    energy E_k + E_p stays below 0.5 % of the H/d = 0.3 wave's (73.6 J/m). The particle layer
    settles meanwhile (its top row rises about 0.14 dp in 5 s under the paper's scheme), so
    the particles' sum m g z - g M^2 / (2 rho0 L), the former E_p, grew by 1.37 J/m = 1.9 % in
    this 8 m tank in 1 s (paper) and by 10.5 J/m in the 15.5 m tank of the 20 d propagation study in
    5 s: that settling, not the wave, made E(end)/E(0) above 1 there. Measured here at 1 s:
    E 0.063 J/m (paper; the former E_p 1.37 J/m), 0.133 J/m (Wendland; 0.11 J/m of it at
    t = 0, the surface read near the end walls)."""
    case = sphwave.SolitaryWave(H_over_d=0.3, travel=2.0, threads=1, **SCHEMES[scheme])
    sc = solitary_scenario(case)
    still = solitary_particles(case, wave=False)
    engine = _core.Engine(**still.engine_arrays(), **sc.engine_kwargs)
    energy = []
    for t in (0.0, 0.5, 1.0):
        engine.advance(t)
        record = sc.probe.sample(engine, t)
        energy.append(record["energy_kinetic"] + record["energy_potential"])
    assert max(energy) < 0.005 * 73.6, energy


@pytest.mark.parametrize(
    ("change", "name"),
    [
        ({"H_over_d": 0.0}, "H_over_d"),
        ({"H_over_d": 0.8}, "H_over_d"),
        ({"depth": -0.3}, "depth"),
        ({"dp": 0.05}, "dp"),
        ({"x0": 1.0}, "x0"),
        ({"travel": 1.0}, "travel"),
        ({"duration": 100.0}, "duration"),
        ({"gauges": [50.0]}, "gauges"),
        ({"gauges": []}, "gauges"),
        ({"output_interval": 0.0}, "output_interval"),
        ({"alpha": 2.0}, "alpha"),
        ({"coef_h": 0.1}, "coef_h"),
    ],
)
def test_bad_input_is_refused_naming_the_parameter(change: dict, name: str) -> None:
    with pytest.raises(ValueError, match=name):
        sphwave.SolitaryWave(**change)


def test_preset_cli_name_and_toml() -> None:
    case = named_case("solitary:0.3")
    assert isinstance(case, sphwave.SolitaryWave) and case.H_over_d == 0.3
    assert case_from_mapping({"type": "solitary", "H_over_d": 0.2}).wave_height == pytest.approx(
        0.06
    )
    assert case.gauges[0] == pytest.approx(case.x0 + 2 * D) and len(case.gauges) == 15


def _compressible(case: sphwave.SolitaryWave) -> float:
    return long_wave_speed_compressible(D, case.c0) / math.sqrt(GRAVITY * D)


@pytest.mark.parametrize("scheme", ["low_damping", "paper"])
def test_crest_keeps_its_height_and_the_theory_speed(scheme: str) -> None:
    """d/dp = 10, H/d = 0.3, either scheme, 5 gauges d apart, the first 1.5 / alpha
    ahead of the crest (its record starts below 0.2 H): the fitted crest is within 10 % of H
    at every gauge (the fit's noise is about dp/4 = 8 % of H) and the least-squares celerity
    over the last four within 5 % of the case theory's speed at their mean fitted amplitude
    times the compressible column's factor c_lin(c0) / sqrt(g d) = 0.9976: the crest times
    scatter by about one output interval (0.01 s, measured residuals 0.001-0.010 s), the
    slope's standard error over 4 gauges 0.9 m apart is then 2 %, and 5 % is 2.5 of them
    (measured, low_damping: 1.014 from the exact wave, 1.008 from Grimshaw's). The first
    gauge's record starts inside the wave, its crest time is the least sure: with it the
    celerity was 1.064 (exact) and 1.045 (Grimshaw), its first pair alone 1.34 and 1.25.
    Without the initial velocity the
    wave splits in two of half height at about sqrt(g d), 13 % slower. The wave energy: the
    paper's scheme dissipates it (measured -1.5 %: e[-1] < e[0]); low_damping keeps it within
    the +-1.6 % that the start's acoustic oscillation of the compressed fluid's elastic energy
    puts on E_k + E_p (measured +0.5 % at the end, +0.5 % at most; see
    test_energy_is_conserved_without_dissipation)."""
    h = 0.3 * D
    alpha = k_grimshaw(h, D)
    base = sphwave.SolitaryWave(H_over_d=0.3, travel=2.0, scheme=scheme)
    gauges = [base.x0 + 1.5 / alpha + i * D for i in range(5)]
    case = base.replace(
        gauges=gauges, output_interval=0.01, duration=round((3 / alpha + 4 * D) / base.celerity, 2)
    )
    ds = sphwave.simulate(case, progress=False)
    p = propagation(ds)
    assert np.all(np.abs(p.height / h - 1.0) < 0.10), p.height / h
    c_ref = theory_celerity(case.theory, float(np.mean(p.height[1:])), D) * _compressible(case)
    assert celerity_fit(p.x[1:], p.t0[1:]) / c_ref == pytest.approx(1.0, abs=0.05)
    e = p.energy
    assert e.max() <= 1.03 * e[0]  # never created beyond 3 %
    if scheme == "paper":
        assert e[-1] < e[0]  # dissipated
    else:
        assert abs(e[-1] / e[0] - 1.0) < 0.016  # kept


def test_energy_is_conserved_without_dissipation() -> None:
    """alpha = 0, no Shepard filter: E_k + E_p stays within 3 % of its start over 0.6 s (3 d
    of travel); what it misses is the elastic energy of the compressed fluid, which the start's
    acoustic adjustment sets oscillating (measured +-1.6 %). With the default alpha = 0.01 the
    same run loses about 3 % (measured at 0.6 s: the paper's scheme's damping)."""
    case = sphwave.SolitaryWave(
        H_over_d=0.3,
        travel=2.0,
        duration=0.6,
        output_interval=0.05,
        scheme="paper",
        alpha=0.0,
        shepard_every=0,
    )
    ds = sphwave.simulate(case, progress=False)
    e = ds["energy_kinetic"].values + ds["energy_potential"].values
    assert np.abs(e / e[0] - 1.0).max() < 0.03


def test_same_inputs_give_bit_identical_output() -> None:
    case = sphwave.SolitaryWave(H_over_d=0.5, travel=2.0, duration=0.1, output_interval=0.02)
    one = sphwave.simulate(case, progress=False, threads=1)
    two = sphwave.simulate(case, progress=False, threads=2)
    for name in ("eta", "energy_kinetic", "energy_potential", "fluid_volume"):
        assert np.array_equal(one[name].values, two[name].values, equal_nan=True), name


def test_gauges_that_are_not_a_sequence_are_refused_naming_them():
    """Found by benches/fuzz.py: a number for gauges raised a TypeError naming nothing."""
    with pytest.raises(ValueError, match=r"gauges must be a sequence of x positions in m, got 0.0"):
        sphwave.SolitaryWave(gauges=0.0)


def test_a_vanishing_wave_is_refused():
    """Found by benches/fuzz.py: H/d = 5e-324 divided by a zero alpha (ZeroDivisionError)."""
    with pytest.raises(ValueError, match=r"H_over_d must be in \[0.001, 0.78\], got 5e-324"):
        sphwave.SolitaryWave(H_over_d=5e-324)
