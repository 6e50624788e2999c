# Shear-driven cavity, 2D, Re = 1, at twice the resolution of cases/cavity_adami_morris.yaml (same
# physics and wall treatment; see that file for the reasons behind each choice): 80 x 80 fluid
# particles, dx = 1.25e-5 m, m = rho dx^2, h = 1.3 dx, three rows of wall particles per wall.
# Changes forced by the resolution: dt = 2e-5 s (the viscous limit 0.125 h^2 rho / mu is 3.3e-5 s at
# rho0 and drops where the downstream corner expands the fluid to rho ~ 720); Lennard-Jones D = 1e-4
# m^2/s^2 (D = 1e-5 let a particle into the lid at the downstream corner at t = 0.34 s: the corner
# pressure ~ mu U / r grows as dx shrinks); the steady-state check every 5000 steps (0.1 s).
# Measured (2 ranks, 476 s wall): steady at 1.5 s (window-mean change 0.008); over 0.75-1.5 s the
# centre lines are within 0.020 U (u) / 0.012 U (v) of the reference interpolated like SPH (time-mean
# 0.003 U), particles next to the lines within 0.032 U, vortex centre within 0.038 L (time-mean 0.015 L).
scene: cavity_adami_morris_80
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-3.75e-5, -3.75e-5], max: [1.0375e-3, 1.0375e-3]}
materials:
  - name: water
    rest_density: 1010.47     # kg/m^2: summation density of the initial lattice (h = 1.3 dx), p(t = 0) = 0
    viscosity: 1.0e-3         # Pa s
    eos: {type: tait, sound_speed: 0.02, gamma: 1.0}   # p = c^2 (rho - rho0)
initial_conditions:
  builder: lattices
  lattices:
    # fluid at cell centres, dx = 1.25e-5 m, m = rho dx^2
    - {material: water, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 1.25e-5, density: 1000.0}
    # walls: three rows at the fluid spacing; the lid rows (moving) span the corners
    - {material: water, boundary: true, min: [-3.75e-5, 1.0e-3], max: [1.0375e-3, 1.0375e-3], spacing: 1.25e-5,
       density: 1000.0, velocity: [1.0e-3, 0.0]}
    - {material: water, boundary: true, min: [-3.75e-5, -3.75e-5], max: [1.0375e-3, 0.0], spacing: 1.25e-5, density: 1000.0}
    - {material: water, boundary: true, min: [-3.75e-5, 0.0], max: [0.0, 1.0e-3], spacing: 1.25e-5, density: 1000.0}
    - {material: water, boundary: true, min: [1.0e-3, 0.0], max: [1.0375e-3, 1.0e-3], spacing: 1.25e-5, density: 1000.0}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 1.625e-5}   # 1.3 dx
physics:
  summation_density: {}                                  # fluid; the walls take the extrapolated state
  equation_of_state: {boundary_pressure: extrapolated}   # Adami et al. 2012, eqs. 27-28
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris, boundary_velocity: extrapolated}   # Adami et al. 2012, eqs. 22-23
  xsph: {epsilon: 0.3, shifting: 10.0}
  boundary_force: {D: 1.0e-4, r0: 1.25e-5, n1: 12, n2: 4}
time:
  mode: fixed
  dt: 2.0e-5
  end: 3.0
  progress_every: 5000
  # statistically steady: the mean of the 8 x 8 cell-averaged velocity over 0.5 s windows (sampled
  # every 250 steps) changes by less than 2.5 % from one window to the next
  steady_state: {tolerance: 0.025, every_steps: 25000, cells: 8, sample_every: 250}
output: {directory: output/cavity_adami_morris_80, every_time: 0.1}
decomposition: {type: slab, axis: 0}
