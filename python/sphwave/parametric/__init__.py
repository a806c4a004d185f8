"""Parametric studies: :func:`~sphwave.parametric.sweep.sweep` (``sphwave.sweep``) runs every
combination of the axes over a base case, here or on a Dask cluster, and resumes.

- :mod:`~sphwave.parametric.sweep`: the study, run locally or as Dask tasks;
- :mod:`~sphwave.parametric.grid`: the cases, the Cartesian product of the axes;
- :mod:`~sphwave.parametric.task`: one case: its file, its hash, whether it is done, its run;
- :mod:`~sphwave.parametric.combine`: the cases' files as one Dataset over the axes.
"""
