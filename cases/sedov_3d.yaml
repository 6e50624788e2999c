# Sedov-Taylor blast in 3D at 1e5 particles (48^3 = 110 592): ideal gas gamma 5/3, rho0 = 1 kg/m^3,
# E = 1 J at the centre, t_end = 0.05 s (exact R = 0.2408, 0.3013, 0.3475 m at t = 0.02, 0.035,
# 0.05 s; python3 -m sph.sedov, spherical gamma 5/3: xi0 = 1.15167). Equal-mass particles on
# [-0.5, 0.5]^3 m (dx = 0.02083 m), reflective walls (0.15 m beyond the shock at t_end). The energy
# goes into the particles within 0.0625 m (3 dx) of the centre, weighted by the cubic B-spline of that
# support (initial_conditions.energy_deposits); ambient pressure 1e-5 Pa.
# The Sedov scheme of cases/sedov_2d.yaml (README, 'Sedov-Taylor blasts'), with the compatible energy
# update from 2026-12-22 (energy to round-off; the trade atlas benchmarks/trade/sedov_3d.yaml was
# measured before, without it). cases/sedov_3d_1e5.yaml is the same particles in a smaller box. Run:
#   mpirun -np 2 build/sph cases/sedov_3d.yaml && python3 -m sph.compare_sedov output/sedov_3d
scene: sedov_3d
dimension: 3
units: {length: m, mass: kg, time: s}
domain: {min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5], reflective: [true, true, true]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.6666666666666667}
initial_conditions:
  builder: lattices
  lattices:
    - {material: gas, min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5], spacing: 0.020833333333333333, density: 1.0, pressure: 1.0e-5}
  energy_deposits:
    - {center: [0.0, 0.0, 0.0], radius: 0.0625, energy: 1.0}
kernel: wendland_c2
smoothing_length: {mode: variable, eta: 1.5}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0, eta2_factor: 0.01}
  energy_equation: {form: lagrangian, energy_rate_limit: true, compatible: true}
time: {mode: adaptive, courant: 0.3, end: 0.05, progress_every: 50}
output: {directory: output/sedov_3d, every_time: 0.005}
