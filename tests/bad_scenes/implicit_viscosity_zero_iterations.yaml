# expect: physics.laminar_viscosity.max_iterations
scene: bad_scene
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, 0.0], max: [1.0, 1.0], periodic: [true, true]}
materials:
  - {name: fluid, rest_density: 1.0, viscosity: 1.0, eos: {type: tait, sound_speed: 1.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0], max: [1.0, 1.0], spacing: 0.1, density: 1.0}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 0.13}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris, implicit: true, max_iterations: 0}
time: {mode: fixed, dt: 0.01, end: 0.1}
output: {directory: output/bad_scene}
