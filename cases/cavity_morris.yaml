# Shear-driven cavity, 2D (seed figure S.5; Liu & Liu 2003, section 4.3; docs/scenes.md section 2):
# 40 x 40 fluid particles, 320 virtual particles on the walls, lid at 1e-3 m/s, Re = 1.
# Morris et al. (1997) laminar viscosity; Lennard-Jones walls with the book's r0 = dx/2.
# Status: runs (3 s in 86 s on 1 rank) but is not yet validated: against the stream-function
# reference (sph.cavity_reference) the centre-line u/U deviates by up to 0.10 U and the flow
# keeps changing ~20 % per 0.1 s (see README, 'Shear-driven cavity').
scene: cavity_morris
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
materials:
  - name: water
    rest_density: 1000.0      # kg/m^2 (2D)
    viscosity: 1.0e-3         # Pa s
    eos: {type: morris, sound_speed: 0.01}   # p = c^2 rho, c in m/s
initial_conditions:
  builder: lattices
  lattices:
    # fluid at cell centres, dx = 2.5e-5 m, m = rho dx^2
    - {material: water, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
  boundaries:
    # virtual particles at dx/2 on the walls: 81 top (moving lid), 81 bottom, 79 left, 79 right
    - {material: water, from: [0.0, 1.0e-3], to: [1.0e-3, 1.0e-3], count: 81, velocity: [1.0e-3, 0.0], mass: 6.25e-7}
    - {material: water, from: [0.0, 0.0], to: [1.0e-3, 0.0], count: 81, mass: 6.25e-7}
    - {material: water, from: [0.0, 1.25e-5], to: [0.0, 9.875e-4], count: 79, mass: 6.25e-7}
    - {material: water, from: [1.0e-3, 1.25e-5], to: [1.0e-3, 9.875e-4], count: 79, mass: 6.25e-7}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 2.5e-5}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris}
  xsph: {epsilon: 0.3}
  boundary_force: {D: 0.01, r0: 1.25e-5, n1: 12, n2: 4}
time:
  mode: fixed
  dt: 5.0e-5
  end: 3.0
  progress_every: 2000
  # statistically steady: window means over 0.5 s change by less than 2.5 % (not reached by 3 s)
  steady_state: {tolerance: 0.025, every_steps: 10000, cells: 8, sample_every: 100}
output: {directory: output/cavity_morris, every_time: 0.5}
decomposition: {type: slab, axis: 0}
