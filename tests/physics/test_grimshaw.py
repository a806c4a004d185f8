"""Grimshaw's third-order solitary wave (Fenton 1972) of sphwave.physics.solitary, against the
conditions it must satisfy: the free surface's pressure, the mass flux, continuity, the volume."""

from __future__ import annotations

import numpy as np
import pytest

from sphwave.physics.solitary import (
    celerity_grimshaw,
    excess_volume_grimshaw,
    k_grimshaw,
    pressure_grimshaw,
    surface_grimshaw,
    velocity_grimshaw,
)

D, RHO, G = 0.3, 1000.0, 9.81


def _x(ratio: float, n: int = 4001) -> np.ndarray:
    return np.linspace(-8, 8, n) / k_grimshaw(ratio * D, D)


@pytest.mark.parametrize("ratio", [0.1, 0.3, 0.5])
def test_crest_is_H_and_volume_is_the_closed_form(ratio: float) -> None:
    h = ratio * D
    assert surface_grimshaw(0.0, h, D) == pytest.approx(h, rel=1e-12)
    x = _x(ratio, 20001)
    vol = np.trapezoid(surface_grimshaw(x, h, D), x)
    assert vol == pytest.approx(excess_volume_grimshaw(h, D), rel=1e-6)


@pytest.mark.parametrize("ratio", [0.1, 0.3, 0.5])
def test_surface_pressure_vanishes_to_third_order(ratio: float) -> None:
    """Bernoulli's law on z = d + eta holds to eps^3: the residual is O(eps^4), measured
    1.4-2.1 eps^4 rho g d for H/d = 0.5-0.1; bound 2.5 eps^4. A wrong coefficient of eta, u or
    c leaves an O(eps^2) or O(eps^3) residual (the width alpha enters only through w^2, at
    eps^4: the volume and continuity tests check it)."""
    h, x = ratio * D, _x(ratio)
    p = pressure_grimshaw(x, D + surface_grimshaw(x, h, D), h, D, RHO)
    assert np.abs(p).max() / (RHO * G * D) < 2.5 * ratio**4


@pytest.mark.parametrize("ratio", [0.1, 0.3, 0.5])
def test_mass_flux_is_c_eta(ratio: float) -> None:
    """A wave of permanent form over still water carries int_0^(d+eta) u dz = c eta, to the
    series' order: |residual| <= 2 eps^4 sqrt(g d) d (measured below 0.9 eps^4)."""
    h, x = ratio * D, _x(ratio, 801)
    eta = surface_grimshaw(x, h, D)
    s = np.linspace(0.0, 1.0, 401)
    z = (D + eta)[:, None] * s[None, :]
    u, _ = velocity_grimshaw(x[:, None], z, h, D)
    flux = np.trapezoid(u, s, axis=1) * (D + eta)
    c = celerity_grimshaw(h, D)
    assert np.abs(flux - c * eta).max() < 2.0 * ratio**4 * np.sqrt(G * D) * D


def test_velocity_is_divergence_free_to_the_series_order() -> None:
    """du/dx + dw/dz, by centred differences of step 1e-5 / alpha (rounding error ~1e-10 of
    du/dx), vanishes: the series are those of a potential flow, u = f - z^2 f''/2 + z^4
    f''''/24, w = -z f' + z^3 f'''/6 - z^5 f^(5)/120 (measured 2.4e-10 of max |du/dx| at
    H/d = 0.15 and 0.3). A wrong coefficient of u or w leaves O(eps^(5/2)) or more."""
    ratios = []
    for ratio in (0.15, 0.3):
        h = ratio * D
        step = 1e-5 / k_grimshaw(h, D)
        xx, zz = np.meshgrid(_x(ratio, 401)[100:-100], np.linspace(0.0, D, 31), indexing="ij")
        ux = velocity_grimshaw(xx + step, zz, h, D)[0] - velocity_grimshaw(xx - step, zz, h, D)[0]
        wz = velocity_grimshaw(xx, zz + step, h, D)[1] - velocity_grimshaw(xx, zz - step, h, D)[1]
        ratios.append(np.abs(ux + wz).max() / np.abs(ux).max())
    assert max(ratios) < 1e-8


def test_velocity_under_the_crest() -> None:
    """At the crest (S = 1, T = 0): w = 0 and u / sqrt(g d) = eps - 3/4 eps^2 (1 - 3 Z^2)
    + eps^3 (21/40 - 9/4 Z^2 ... ) evaluated from the series by hand at Z = 0 and 1."""
    eps = 0.3
    h = eps * D
    u, w = velocity_grimshaw(0.0, np.array([0.0, D]), h, D)
    c = np.sqrt(G * D)
    bed = eps - 0.75 * eps**2 + (-19 / 40 - 1 / 5 + 6 / 5) * eps**3
    top = bed + eps**2 * 0.75 + eps**3 * (1.5 + 3.75 - 7.5 + 0.375 - 45 / 16 + 45 / 16)
    assert u / c == pytest.approx([bed, top], rel=1e-12)
    assert np.abs(w).max() == 0.0
