# Trade grid of the sinking blob's Stokes flow (the seed's blob, cases/blob_sinking.yaml and
# cases/blob_stokes.yaml, one viscosity mu = 1 Pa s everywhere: Re ~ 3e-6, so the flow is Stokes flow
# and v mu is the same as at the seed's 5e3 Pa s): resolution (20 x 20, 40 x 40, 80 x 80 fluid
# particles; spacing, walls, h and the blob's particle mass scaled together as in
# cases/blob_stokes_20.yaml and cases/large/blob_stokes_80.yaml) x integrator and its step:
#   explicit: kick-drift-kick, explicit Morris viscosity (its step is the viscous limit 0.125 h^2/nu,
#             16 x below the acoustic one), from rest to t = 4e-4 s = 10 pressure-relaxation times
#             mu / (rho c^2) (c = 5 m/s; the blob moves 1e-8 m, 4e-4 spacings, meanwhile);
#   implicit: the same with backward-Euler viscosity (README, 'Physics terms'), acoustic step at
#             Courant 0.3 or 0.6;
#   stokes:   the Stokes-regime integrator (time.integrator: stokes), one step (two solves) to 4e-4 s,
#             Schur-CG tolerance 1e-2 or 1e-3.
# Error: L2 difference of the velocity field at t = 4e-4 s against the finite-element Stokes
# reference (sph.stokes_reference, Taylor-Hood, converged to 0.05 %) on the N x N grid of the
# particles' own positions, sqrt(sum |v - v_FE|^2 / sum |v_FE|^2) (sph.compare_stokes). The references
# are made once, outside the cost:
#   for n in 20 40 80; do python3 -m sph.stokes_reference --out output/blob_reference/ref_$n.npz --grid $n; done
# Run: python3 -m sph.trade benchmarks/trade/blob.yaml --sph build/sph
title: sinking blob, Stokes flow (mu 1 Pa s) at t = 4e-4 s
note: "CPU seconds, 1 rank, 2-core VM shared with other jobs, 2026-12-22"
scene: ../../cases/blob_sinking.yaml
ranks: 1
cost: cpu
timeout_s: 1200
set: {materials.0.viscosity: 1.0, materials.1.viscosity: 1.0, materials.2.viscosity: 1.0, time.end: 4.0e-4,
      output.every_time: 1.0, time.progress_every: 10000000}
error: {command: "python3 -m sph.compare_stokes {snapshot} --reference output/blob_reference/ref_{resolution}.npz --viscosity 1 --errors-yaml {run}/stokes_errors.yaml",
        file: stokes_errors.yaml, key: l2, label: "L2 velocity difference against the FE Stokes flow"}
axes:
  - name: resolution
    values:
      - label: "20"
        set: {domain.min: [-1.5e-4, -1.5e-4], domain.max: [1.15e-3, 1.15e-3],
              initial_conditions.lattices.0.spacing: 5.0e-5,
              initial_conditions.lattices.1.min: [-1.5e-4, 1.0e-3], initial_conditions.lattices.1.max: [1.15e-3, 1.15e-3],
              initial_conditions.lattices.1.spacing: 5.0e-5,
              initial_conditions.lattices.2.min: [-1.5e-4, -1.5e-4], initial_conditions.lattices.2.max: [1.15e-3, 0.0],
              initial_conditions.lattices.2.spacing: 5.0e-5,
              initial_conditions.lattices.3.min: [-1.5e-4, 0.0], initial_conditions.lattices.3.max: [0.0, 1.0e-3],
              initial_conditions.lattices.3.spacing: 5.0e-5,
              initial_conditions.lattices.4.min: [1.0e-3, 0.0], initial_conditions.lattices.4.max: [1.15e-3, 1.0e-3],
              initial_conditions.lattices.4.spacing: 5.0e-5,
              initial_conditions.regions.0.mass: 3.75e-6, smoothing_length.value: 6.0e-5}
      - {label: "40", set: {}}
      - label: "80"
        set: {domain.min: [-3.75e-5, -3.75e-5], domain.max: [1.0375e-3, 1.0375e-3],
              initial_conditions.lattices.0.spacing: 1.25e-5,
              initial_conditions.lattices.1.min: [-3.75e-5, 1.0e-3], initial_conditions.lattices.1.max: [1.0375e-3, 1.0375e-3],
              initial_conditions.lattices.1.spacing: 1.25e-5,
              initial_conditions.lattices.2.min: [-3.75e-5, -3.75e-5], initial_conditions.lattices.2.max: [1.0375e-3, 0.0],
              initial_conditions.lattices.2.spacing: 1.25e-5,
              initial_conditions.lattices.3.min: [-3.75e-5, 0.0], initial_conditions.lattices.3.max: [0.0, 1.0e-3],
              initial_conditions.lattices.3.spacing: 1.25e-5,
              initial_conditions.lattices.4.min: [1.0e-3, 0.0], initial_conditions.lattices.4.max: [1.0375e-3, 1.0e-3],
              initial_conditions.lattices.4.spacing: 1.25e-5,
              initial_conditions.regions.0.mass: 2.34375e-7, smoothing_length.value: 1.5e-5}
  - name: integrator
    values:
      - {label: explicit, set: {}}
      - {label: "implicit C0.3", set: {physics.laminar_viscosity.implicit: true, physics.laminar_viscosity.boundary_velocity: prescribed}}
      - {label: "implicit C0.6", set: {physics.laminar_viscosity.implicit: true, physics.laminar_viscosity.boundary_velocity: prescribed, time.courant: 0.6}}
      - {label: "stokes tol1e-2", scene: ../../cases/blob_stokes.yaml, set: {time.stokes.tolerance: 1.0e-2}}
      - {label: "stokes tol1e-3", scene: ../../cases/blob_stokes.yaml, set: {}}
