# A gas at rest (rho = 1, p = 1, gamma = 1.4) whose free right end (watched with watchdog.domain: always) expands through the right edge
# of the domain, 0.02 m beyond the last particle, within a few hundred steps; the left edge is far
# away. The watchdog must stop the run and name the first particle (by id) outside the domain,
# which lives on rank 1 of a 2-rank slab decomposition (tests/test_watchdog.cpp).
scene: escape_1d
dimension: 1
domain: {min: [-2.0], max: [0.52]}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
initial_conditions:
  lattices:
    - {material: gas, min: [-0.5], max: [0.5], spacing: 0.01, density: 1.0, pressure: 1.0}
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.02}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0}
  energy_equation: {}
time: {mode: adaptive, end: 0.2, courant: 0.3}
decomposition: {type: slab, axis: 0}
