"""Running a case: :func:`~sphwave.run.simulate.simulate` (``sphwave.simulate``), its checkpoints
and restarts, its health checks and its progress bar."""
