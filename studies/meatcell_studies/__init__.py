"""Parameter sweeps and Monte Carlo studies of the meat-cutting cell's closed loop on Dask (docs/studies.md)."""
