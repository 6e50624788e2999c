# Sinking dense blob, 2D (seed figures S.6, S.7; docs/scenes.md section 3): the cavity box (L = 1e-3 m)
# with all walls at rest, c = 5 m/s, a circular blob of rest density 1500 kg/m^2 (2D) in fluid of
# 1000 kg/m^2, equal viscosity, negative buoyancy -g (rho_blob - rho_fluid) per unit volume.
scene: blob_sinking
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-7.5e-5, -7.5e-5], max: [1.075e-3, 1.075e-3]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 1.0e-2, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: blob, rest_density: 1500.0, viscosity: 1.0e-2, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: wall, rest_density: 1000.0, viscosity: 1.0e-2, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
    # walls: three rows of fixed particles at the fluid's spacing (Morris et al. 1997)
    - {material: wall, boundary: true, min: [-7.5e-5, 1.0e-3], max: [1.075e-3, 1.075e-3], spacing: 2.5e-5, density: 1000.0}
    - {material: wall, boundary: true, min: [-7.5e-5, -7.5e-5], max: [1.075e-3, 0.0], spacing: 2.5e-5, density: 1000.0}
    - {material: wall, boundary: true, min: [-7.5e-5, 0.0], max: [0.0, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
    - {material: wall, boundary: true, min: [1.0e-3, 0.0], max: [1.075e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
  regions:
    # the blob: its particles carry 1.5 times the mass, so they start at the blob's rest density
    - {material: blob, shape: circle, center: [5.0e-4, 7.0e-4], radius: 1.5e-4, density: 1500.0, mass: 9.375e-7}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 3.0e-5}
physics:
  continuity_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris}
  xsph: {epsilon: 0.3}
  buoyancy: {g: [0.0, -9.81], ambient_density: 1000.0, materials: [blob]}
time: {mode: adaptive, end: 0.05, courant: 0.3, progress_every: 1000}
output: {directory: output/blob_sinking, every_time: 0.01}
