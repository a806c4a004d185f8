"""The physics the tank is compared with and built from, one home per formula.

- :mod:`~sphwave.physics.constants`: gravity, the reference density and the Tait exponent;
- :mod:`~sphwave.physics.solitary`: the solitary wave (Boussinesq, Rayleigh, Grimshaw);
- :mod:`~sphwave.physics.solitary_exact`: the fully nonlinear solitary wave (Babenko's
  equation, Clamond & Dutykh 2013);
- :mod:`~sphwave.physics.paddle`: the piston laws of the wave maker (Goring, Rayleigh type,
  exact);
- :mod:`~sphwave.physics.paddle_exact`: the exact law's samples, Goring's method applied to the
  fully nonlinear solitary wave;
- :mod:`~sphwave.physics.beach`: run-up and breaking on a plane beach (Synolakis, Grilli,
  McCowan);
- :mod:`~sphwave.physics.dispersion`: the linear dispersion relation, solved exactly;
- :mod:`~sphwave.physics.wavemaker`: the piston's transfer function (Biesel) and second-order
  stroke (Madsen) for periodic waves;
- :mod:`~sphwave.physics.spectra`: the Pierson-Moskowitz and JONSWAP spectra, Hm0.

Every function states its equation and reference; docs/formulation.md, "Theory for
comparison" and "Wave makers", gathers them. Functions take floats or numpy arrays unless
they say otherwise.
"""
