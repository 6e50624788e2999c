# A dense sphere sinking in a closed cube in the Stokes regime, in 3D (issue 14; README, 'A sphere
# sinking in 3D'): the cube [0, 1e-3]^3 m of fluid (46^3 = 97 336 particles on a lattice of spacing
# L / 46) inside three layers of fixed wall particles at rest on every face (43 272; 140 608 in all), a
# sphere of radius R = 1.5e-4 m at the centre of rest density 1500 kg/m^3 in fluid of 1000, one viscosity
# 5e3 Pa s (no contrast), buoyancy along -z, time.integrator: stokes (each step the inertia-free Stokes
# flow of the positions, then the particles advect at dt = 0.25 h / max|v|). At 46^3 the sphere's 1376
# particles hold 0.99996 of the exact sphere's volume. The t = 0 solve gives the sinking speed, compared
# with the finite-element flow of the same set-up (python3 -m sph.stokes_sphere_reference). It lies in
# cases/large/, outside the scenes that tests/test_scene.cpp constructs (and so solves at t = 0) on every
# test run: its t = 0 solve costs ~440 CPU s on 2 ranks.
#   mpirun -np 2 build/sph cases/large/sphere_stokes_3d.yaml --set time.max_steps=1
scene: sphere_stokes_3d
dimension: 3
units: {length: m, mass: kg, time: s}
domain: {min: [-6.521739130434783e-05, -6.521739130434783e-05, -6.521739130434783e-05], max: [0.001065217391304348, 0.001065217391304348, 0.001065217391304348]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: sphere, rest_density: 1500.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: wall, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0, 0.0], max: [0.001, 0.001, 0.001], spacing: 2.173913043478261e-05, density: 1000.0}
    # walls: three layers of fixed particles at the fluid's spacing (as cases/blob_stokes.yaml), at rest
    - {material: wall, boundary: true, min: [-6.521739130434783e-05, -6.521739130434783e-05, -6.521739130434783e-05], max: [0.001065217391304348, 0.001065217391304348, 0.0], spacing: 2.173913043478261e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-6.521739130434783e-05, -6.521739130434783e-05, 0.001], max: [0.001065217391304348, 0.001065217391304348, 0.001065217391304348], spacing: 2.173913043478261e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [-6.521739130434783e-05, -6.521739130434783e-05, 0.0], max: [0.0, 0.001065217391304348, 0.001], spacing: 2.173913043478261e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.001, -6.521739130434783e-05, 0.0], max: [0.001065217391304348, 0.001065217391304348, 0.001], spacing: 2.173913043478261e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.0, -6.521739130434783e-05, 0.0], max: [0.001, 0.0, 0.001], spacing: 2.173913043478261e-05, density: 1000.0}
    - {material: wall, boundary: true, min: [0.0, 0.001, 0.0], max: [0.001, 0.001065217391304348, 0.001], spacing: 2.173913043478261e-05, density: 1000.0}
  regions:
    # the sphere (shape circle: in 3D the ball |x - center| <= radius): its particles carry 1.5 times the mass
    - {material: sphere, shape: circle, center: [5.0e-4, 5.0e-4, 5.0e-4], radius: 1.5e-4, density: 1500.0, mass: 1.5410536697624726e-11}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 2.608695652173913e-05}
physics:
  buoyancy: {g: [0.0, 0.0, -9.81], ambient_density: 1000.0, materials: [sphere]}
time:
  integrator: stokes
  # pressure_stabilisation 1e-3 (Brezzi-Pitkaranta): without it the solve on the perfect lattice leaves
  # near-null pressure modes to the iteration, and the first solve off the lattice gives another flow
  # (the sphere at 0.13-0.4 of its t = 0 speed after step 1); with it the flow is continuous from t = 0
  # (46^3: SPH / FE 1.053 at t = 0 with it, 1.020 without; README, 'A sphere sinking in 3D').
  stokes: {tolerance: 1.0e-3, advection: midpoint, pressure_stabilisation: 1.0e-3}
  end: 1.0e5
  progress_every: 1
output: {directory: output/sphere_stokes_3d, every_time: 1.0e4}
