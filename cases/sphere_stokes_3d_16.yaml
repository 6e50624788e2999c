# A coarse version of cases/large/sphere_stokes_3d.yaml (a dense sphere sinking in a closed cube, Stokes
# regime, 3D) at 16^3 fluid particles (4096; 10 648 with the walls), for the test of 1 against 2 ranks
# and against the finite-element speed (tests/test_stokes_sphere.cpp): the sphere's 56 particles hold
# 0.967 of the exact sphere's volume.
scene: sphere_stokes_3d_16
dimension: 3
units: {length: m, mass: kg, time: s}
domain: {min: [-0.0001875, -0.0001875, -0.0001875], max: [0.0011875, 0.0011875, 0.0011875]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: sphere, rest_density: 1500.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: wall, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0, 0.0], max: [0.001, 0.001, 0.001], spacing: 6.25e-05, density: 1000.0}
    # walls: three layers of fixed particles at the fluid's spacing (as cases/blob_stokes.yaml), at rest
    - {material: wall, boundary: true, min: [-0.0001875, -0.0001875, -0.0001875], max: [0.0011875, 0.0011875, 0.0], spacing: 6.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-0.0001875, -0.0001875, 0.001], max: [0.0011875, 0.0011875, 0.0011875], spacing: 6.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-0.0001875, -0.0001875, 0.0], max: [0.0, 0.0011875, 0.001], spacing: 6.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.001, -0.0001875, 0.0], max: [0.0011875, 0.0011875, 0.001], spacing: 6.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.0, -0.0001875, 0.0], max: [0.001, 0.0, 0.001], spacing: 6.25e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.0, 0.001, 0.0], max: [0.001, 0.0011875, 0.001], spacing: 6.25e-05, density: 1000.0}
  regions:
    # the sphere (shape circle: in 3D the ball |x - center| <= radius): its particles carry 1.5 times the mass
    - {material: sphere, shape: circle, center: [5.0e-4, 5.0e-4, 5.0e-4], radius: 1.5e-4, density: 1500.0, mass: 3.662109375e-10}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 7.5e-05}
physics:
  buoyancy: {g: [0.0, 0.0, -9.81], ambient_density: 1000.0, materials: [sphere]}
time:
  integrator: stokes
  # No pressure stabilisation: this scene is the t = 0 check against FE (tests/test_stokes_sphere.cpp);
  # for runs from rest add time.stokes.pressure_stabilisation=1e-3 as the cases/large/ spheres do.
  stokes: {tolerance: 1.0e-3, advection: midpoint}
  end: 1.0e5
  progress_every: 1
output: {directory: output/sphere_stokes_3d_16, every_time: 1.0e4}
