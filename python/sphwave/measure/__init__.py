"""Measurements of a run (docs/formulation.md, "Measurements" and "Breaking detection").

- :mod:`~sphwave.measure.gauges`: the free-surface elevation at the wave gauges;
- :mod:`~sphwave.measure.body`: the main body of water (spray excluded);
- :mod:`~sphwave.measure.runup`: the run-up on the beach;
- :mod:`~sphwave.measure.breaking`: the overturning jet of a breaking wave;
- :mod:`~sphwave.measure.conservation`: mass, volume and lost particles over a run;
- :mod:`~sphwave.measure.crest`: the incident crest at a gauge, its sech^2 fit and the
  celerity, from a run's records (used by :func:`sphwave.summarize`, the plots and the
  validation study).
"""
