# The Stokes blob of cases/blob_stokes.yaml at 80 x 80 fluid particles (spacing 1.25e-05 m, h = 1.4 spacings, walls of
# three rows): the resolution study of its t = 0 velocity against the FE reference (README, 'Stokes regime').
scene: blob_stokes_80
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-3.75e-05, -3.75e-05], max: [0.0010375, 0.0010375]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: blob, rest_density: 1500.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: wall, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 1.25e-05, density: 1000.0}
    # walls: three rows of fixed particles at the fluid's spacing (Morris et al. 1997), at rest
    - {material: wall, boundary: true, min: [-3.75e-05, 1.0e-3], max: [0.0010375, 0.0010375], spacing: 1.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-3.75e-05, -3.75e-05], max: [0.0010375, 0.0], spacing: 1.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-3.75e-05, 0.0], max: [0.0, 1.0e-3], spacing: 1.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [1.0e-3, 0.0], max: [0.0010375, 1.0e-3], spacing: 1.25e-05, density: 1000.0}
  regions:
    # the blob: its particles carry 1.5 times the mass, so they start at the blob's rest density
    - {material: blob, shape: circle, center: [5.0e-4, 7.0e-4], radius: 1.5e-4, density: 1500.0, mass: 2.34375e-07}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 1.75e-05}
physics:
  buoyancy: {g: [0.0, -9.81], ambient_density: 1000.0, materials: [blob]}
time:
  integrator: stokes
  # tolerance 1e-3: the t = 0 velocity then agrees with the 1e-5 solve to 1e-4 (README, 'Stokes regime')
  stokes: {tolerance: 1.0e-3, advection: euler, gradient_correction: true, shifting: 2.0, max_iterations: 5000}
  end: 2.0e5
  progress_every: 10
output: {directory: output/blob_stokes_80, every_time: 1.0e4}
