"""What the runs measured, against theory: :func:`~sphwave.analysis.summary.summarize`
(``sphwave.summarize``), its text table, and Table 1 of the paper
(:func:`~sphwave.analysis.table1.table1`, ``sphwave.table1``); and the analysis of wave records
(:mod:`~sphwave.analysis.waves`: reflection, individual waves, bound and free harmonics,
spectra)."""
