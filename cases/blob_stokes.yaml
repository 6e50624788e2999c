# Sinking dense blob at 5e3 Pa s in the Stokes regime (seed figure S.6 at the seed's viscosity; issue 14):
# the box and blob of cases/blob_sinking.yaml (L = 1e-3 m, walls of three rows of fixed particles at rest,
# a circle of radius 1.5e-4 m at (5e-4, 7e-4) m of rest density 1500 kg/m^2 in fluid of 1000 kg/m^2, one
# viscosity), integrated with time.integrator: stokes: each step the inertia-free Stokes flow of the
# positions (pressure and velocity as one coupled system), then the particles advect with it at
# dt = 0.25 h / max|v|. The run goes from rest (the t = 0 solve) until the blob's centroid is within
# 1.5 R of the floor (python3 -m sph.compare_stokes --track). h = 1.4 spacings (1.2 gave an L2
# difference of 6.1 % from the FE field at t = 0, 1.4 gives 3.9 %). The constraint's kernel gradients are
# corrected (gradient_correction: without it the div v = 0 rows of the disordered particles hold the blob
# back, and it reaches 1.5 R at 1.64 x the time of the quasi-steady FE track of sph.blob_track_reference,
# 1.9 x at h = 1.4), and the particles are shifted with A = 2 (shifting: with the correction alone the blob
# runs 6 % ahead). With both it reaches 1.5 R at 1.002 of the FE track's time, its area within 1 %
# (README, 'Stokes regime').
scene: blob_stokes
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-7.5e-5, -7.5e-5], max: [1.075e-3, 1.075e-3]}
materials:
  - {name: fluid, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: blob, rest_density: 1500.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
  - {name: wall, rest_density: 1000.0, viscosity: 5.0e3, eos: {type: tait, sound_speed: 5.0, gamma: 1.0}}
initial_conditions:
  lattices:
    - {material: fluid, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
    # walls: three rows of fixed particles at the fluid's spacing (Morris et al. 1997), at rest
    - {material: wall, boundary: true, min: [-7.5e-5, 1.0e-3], max: [1.075e-3, 1.075e-3], spacing: 2.5e-5, density: 1000.0}
    - {material: wall, boundary: true, min: [-7.5e-5, -7.5e-5], max: [1.075e-3, 0.0], spacing: 2.5e-5, density: 1000.0}
    - {material: wall, boundary: true, min: [-7.5e-5, 0.0], max: [0.0, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
    - {material: wall, boundary: true, min: [1.0e-3, 0.0], max: [1.075e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
  regions:
    # the blob: its particles carry 1.5 times the mass, so they start at the blob's rest density
    - {material: blob, shape: circle, center: [5.0e-4, 7.0e-4], radius: 1.5e-4, density: 1500.0, mass: 9.375e-7}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 3.5e-5}
physics:
  buoyancy: {g: [0.0, -9.81], ambient_density: 1000.0, materials: [blob]}
time:
  integrator: stokes
  # tolerance 1e-3: the t = 0 velocity then agrees with the 1e-5 solve to 1e-4 (README, 'Stokes regime')
  # max_iterations 5000: a solve of the disordered particles took up to 1330 Schur-complement iterations
  stokes: {tolerance: 1.0e-3, advection: midpoint, gradient_correction: true, shifting: 2.0, max_iterations: 5000}
  end: 3.0e5
  progress_every: 10
output: {directory: output/blob_stokes, every_time: 1.0e4}
