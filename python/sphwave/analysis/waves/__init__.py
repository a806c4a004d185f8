"""Analysis of wave records (docs/formulation.md, "Measurements"): free-surface elevations
eta(t) (m) sampled at a constant step, from gauges of a run or any other source.

- :mod:`~sphwave.analysis.waves.reflection`: incident and reflected waves from three gauges
  (Mansard & Funke 1980);
- :mod:`~sphwave.analysis.waves.crossing`: individual waves by zero down-crossing, and the
  amplitude and phase of one frequency (height and phase along the flume);
- :mod:`~sphwave.analysis.waves.harmonics`: the first harmonic of a regular wave along the
  flume (incident and reflected) and its second harmonic split into the bound (Stokes) and
  free parts, by least squares over many gauges;
- :mod:`~sphwave.analysis.waves.spectrum`: the spectrum of an irregular record (Welch), its
  moments, Hm0 and Tp.
"""
