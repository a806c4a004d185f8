"""The wave tank: a solitary wave made by a piston, run over a flat bed onto a plane beach.

- :mod:`~sphwave.cases.tank.case`: :class:`~sphwave.Case`, its parameters, checks and derived
  quantities;
- :mod:`~sphwave.cases.tank.geometry`: its particles (bed, beach, back wall, paddle, water);
- :mod:`~sphwave.cases.tank.probe`: what a run of it measures, and its scenario.
"""
