# cases/large/sphere_stokes_3d.yaml (a dense sphere sinking in a closed cube, Stokes regime, 3D) at 24^3 fluid
# particles (13 824; 27 000 with the walls), the resolution study's coarse point: the sphere's 208
# particles hold 1.064 of the exact sphere's volume (README, 'A sphere sinking in 3D').
scene: sphere_stokes_3d_24
dimension: 3
units: {length: m, mass: kg, time: s}
domain: {min: [-0.000125, -0.000125, -0.000125], max: [0.0011250000000000001, 0.0011250000000000001, 0.0011250000000000001]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: sphere, rest_density: 1500.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: wall, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0, 0.0], max: [0.001, 0.001, 0.001], spacing: 4.1666666666666665e-05, density: 1000.0}
    # walls: three layers of fixed particles at the fluid's spacing (as cases/blob_stokes.yaml), at rest
    - {material: wall, boundary: true, min: [-0.000125, -0.000125, -0.000125], max: [0.0011250000000000001, 0.0011250000000000001, 0.0], spacing: 4.1666666666666665e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-0.000125, -0.000125, 0.001], max: [0.0011250000000000001, 0.0011250000000000001, 0.0011250000000000001], spacing: 4.1666666666666665e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-0.000125, -0.000125, 0.0], max: [0.0, 0.0011250000000000001, 0.001], spacing: 4.1666666666666665e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.001, -0.000125, 0.0], max: [0.0011250000000000001, 0.0011250000000000001, 0.001], spacing: 4.1666666666666665e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.0, -0.000125, 0.0], max: [0.001, 0.0, 0.001], spacing: 4.1666666666666665e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.0, 0.001, 0.0], max: [0.001, 0.0011250000000000001, 0.001], spacing: 4.1666666666666665e-05, density: 1000.0}
  regions:
    # the sphere (shape circle: in 3D the ball |x - center| <= radius): its particles carry 1.5 times the mass
    - {material: sphere, shape: circle, center: [5.0e-4, 5.0e-4, 5.0e-4], radius: 1.5e-4, density: 1500.0, mass: 1.0850694444444444e-10}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 4.9999999999999996e-05}
physics:
  buoyancy: {g: [0.0, 0.0, -9.81], ambient_density: 1000.0, materials: [sphere]}
time:
  integrator: stokes
  # pressure_stabilisation 1e-3 (Brezzi-Pitkaranta): without it the solve on the perfect lattice leaves
  # near-null pressure modes to the iteration, and the first solve off the lattice gives another flow
  # (the sphere at 0.13-0.4 of its t = 0 speed after step 1); with it the flow is continuous from t = 0
  # (24^3: SPH / FE 1.094 at t = 0 with it, 1.027 without; README, 'A sphere sinking in 3D').
  stokes: {tolerance: 1.0e-3, advection: midpoint, pressure_stabilisation: 1.0e-3}
  end: 1.0e5
  progress_every: 1
output: {directory: output/sphere_stokes_3d_24, every_time: 1.0e4}
