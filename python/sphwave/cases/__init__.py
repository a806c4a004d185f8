"""The cases a run can be made of, each a validated, immutable description of one experiment.

- :mod:`~sphwave.cases.tank`: the wave tank (:class:`~sphwave.Case`): its parameters, its
  particles and its probe of gauges, run-up, paddle and breaking;
- :mod:`~sphwave.cases.dambreak`: the dam break (:class:`~sphwave.DamBreak`);
- :mod:`~sphwave.cases.solitary`: the propagation-only case, a solitary wave placed in a flat
  tank (:class:`~sphwave.SolitaryWave`);
- :mod:`~sphwave.cases.particles`: lattices, wall layers and the hydrostatic initial state;
- :mod:`~sphwave.cases.scenario`: what a run needs from a case (particles, engine settings,
  probe);
- :mod:`~sphwave.cases.casefile`: case files (TOML) and ``key=value`` overrides;
- :mod:`~sphwave.cases.presets`: the named cases of the command line, and a case from a case,
  a file or nothing;
- :mod:`~sphwave.cases.limits`: the largest run the machine can hold.
"""
