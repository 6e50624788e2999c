# Seed scene of the snapshot-reader fuzzer (tools/fuzz.sh): two materials in 3D (a 3 x 3 x 3 lattice
# with a denser region), continuity density, variable smoothing length and gravity, one step.
scene: tiny_blob
dimension: 3
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 1.0e-2, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: blob, rest_density: 1500.0, viscosity: 1.0e-2, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0], spacing: 0.34, density: 1000.0}
  regions:
    - {material: blob, shape: circle, center: [0.5, 0.5, 0.5], radius: 0.2, density: 1500.0}
kernel: wendland_c2
smoothing_length: {mode: variable, eta: 1.3}
physics:
  continuity_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris}
  buoyancy: {g: [0.0, 0.0, -9.81], ambient_density: 1000.0, materials: [blob]}
time: {mode: fixed, dt: 1.0e-5, end: 1.0e-5}
output: {directory: output/tiny_blob}
