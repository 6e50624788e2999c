# Seed scene of the snapshot-reader fuzzer (tools/fuzz.sh): a 1D Sod tube of 24 particles, one step;
# its snapshot has the Riemann extra attributes and a shifted frame (domain min -0.6 m).
scene: tiny_sod
dimension: 1
units: {length: m, mass: kg, time: s}
domain: {min: [-0.6], max: [0.6]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.4}
initial_conditions:
  lattices:
    - {material: gas, min: [-0.6], max: [0.0], spacing: 0.05, density: 1.0, pressure: 1.0}
    - {material: gas, min: [0.0], max: [0.6], spacing: 0.1, density: 0.125, pressure: 0.1}
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.15}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0}
  energy_equation: {}
time: {mode: fixed, dt: 0.001, end: 0.001}
output: {directory: output/tiny_sod}
analysis:
  riemann: {left: [1.0, 0.0, 1.0], right: [0.125, 0.0, 0.1], x0: 0.0, gamma: 1.4, window: [-0.35, 0.35]}
