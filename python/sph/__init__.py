# sph: the Python side of the SPH solver: one snapshot reader, the exact solutions and kernels the figures need, and the figure/study scripts (python3 -m sph.<module>).
"""Post-processing of the SPH solver's output (install: pip install -e python, or PYTHONPATH=python).

Library modules (one purpose each):
    sph.snapshot          read_snapshot / read_boundary / snapshot_paths: the HDF5 snapshots
    sph.run_summary       read_errors: a run's errors.yaml
    sph.riemann           ExactRiemann (Toro 2009), riemann_problem_from_header, l1_errors
    sph.kernels           wendland_c2: the solver's Wendland C2 kernel (checked against the solver)
    sph.cavity_reference  finite-difference reference solution of the lid-driven cavity

Scripts (python3 -m sph.NAME --help):
    plot_sod, sod_table, sod_resolution_study     shock tube
    plot_cavity, cavity_reference                 lid-driven cavity
    blob_sweep, blob_analysis, plot_blob          sinking blob
"""
