# Plane Poiseuille flow, 2D: fluid between two walls at rest (y = 0 and y = L = 1 m), periodic in x,
# driven from rest by a body force g = 1 m/s^2 along x. Steady state (Morris, Fox & Zhu 1997,
# J. Comput. Phys. 136:214, eq. 22 at t -> infinity): u(y) = g y (L - y) / (2 nu), u_max = g L^2 /
# (8 nu) = 0.125 m/s with nu = mu / rho = 1 m^2/s; the start-up decays as exp(-pi^2 nu t / L^2),
# e-folding time 0.101 s. Walls: four rows of particles per wall with the Adami et al. (2012)
# extrapolated pressure and mirrored velocity. h = 2 dx: at h = 1.3 dx the Morris
# Laplacian's lattice sum is ~5 % short on this lattice and u_max comes out 6 % high (measured).
scene: poiseuille_2d
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, -0.2], max: [0.5, 1.2], periodic: [true, false]}
materials:
  - name: fluid
    rest_density: 1.0           # kg/m^2 (2D)
    viscosity: 1.0              # Pa s
    eos: {type: tait, sound_speed: 1.25, gamma: 1.0}   # p = c^2 (rho - rho0): Mach 0.1 at u_max
initial_conditions:
  builder: lattices
  lattices:
    - {material: fluid, min: [0.0, 0.0], max: [0.5, 1.0], spacing: 0.05, density: 1.0}
    - {material: fluid, boundary: true, min: [0.0, -0.2], max: [0.5, 0.0], spacing: 0.05, density: 1.0}
    - {material: fluid, boundary: true, min: [0.0, 1.0], max: [0.5, 1.2], spacing: 0.05, density: 1.0}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 0.1}
physics:
  summation_density: {}
  equation_of_state: {boundary_pressure: extrapolated}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris, boundary_velocity: extrapolated}
  gravity: {g: [1.0, 0.0]}
time:
  mode: fixed
  dt: 2.0e-4
  end: 3.0
  progress_every: 1000
  steady_state: {tolerance: 1.0e-3, every_steps: 250, cells: 10, sample_every: 25}
output: {directory: output/poiseuille_2d}
