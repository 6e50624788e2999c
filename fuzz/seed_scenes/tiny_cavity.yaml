# Seed scene of the snapshot-reader fuzzer (tools/fuzz.sh): a 2D lid-driven cavity of 4 x 4 water
# particles inside one row of wall particles (PartType1), one step.
scene: tiny_cavity
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-2.5e-4, -2.5e-4], max: [1.25e-3, 1.25e-3]}
materials:
  - {name: water, rest_density: 1000.0, viscosity: 1.0e-3, eos: {type: tait, sound_speed: 0.02, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: water, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-4, density: 1000.0}
    - {material: water, boundary: true, min: [-2.5e-4, 1.0e-3], max: [1.25e-3, 1.25e-3], spacing: 2.5e-4,
       density: 1000.0, velocity: [1.0e-3, 0.0]}
    - {material: water, boundary: true, min: [-2.5e-4, -2.5e-4], max: [1.25e-3, 0.0], spacing: 2.5e-4, density: 1000.0}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 3.25e-4}
physics:
  summation_density: {}
  equation_of_state: {boundary_pressure: extrapolated}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris, boundary_velocity: extrapolated}
  xsph: {epsilon: 0.3}
time: {mode: fixed, dt: 1.0e-4, end: 1.0e-4}
output: {directory: output/tiny_cavity}
