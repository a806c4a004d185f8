"""The propagation-only case: a solitary wave in a flat tank, no paddle
(:class:`~sphwave.SolitaryWave`): the case and its particles, then its probe."""
