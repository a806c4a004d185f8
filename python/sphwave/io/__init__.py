"""The files a run reads and writes.

- :mod:`~sphwave.io.netcdf`: the run's CF-1.8 time series, written as the run goes;
- :mod:`~sphwave.io.checkpoint`: checkpoint files, written atomically and verified;
- :mod:`~sphwave.io.snapshots`: particle snapshots (VTK files and a ParaView index);
- :mod:`~sphwave.io.paths`: checks of the files a run will write, before it starts.
"""
