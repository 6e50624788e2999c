# Sedov-Taylor blast in 2D at 1e5 particles (320 x 320 = 102 400), for the issue's shock radius at
# three times, energy conservation and scatter at equal radius: ideal gas gamma 5/3, rho0 = 1 kg/m^2,
# E = 1 J/m at the centre, t_end = 0.1 s (exact R = 0.2580, 0.3160, 0.3649 m at t = 0.05, 0.075,
# 0.1 s; python3 -m sph.sedov). Equal-mass particles on [-0.5, 0.5]^2 m (dx = 0.003125 m), reflective
# walls. The energy goes into the particles within 0.009375 m (3 dx) of the centre, weighted by the
# cubic B-spline of that support (initial_conditions.energy_deposits); ambient pressure 1e-5 Pa m.
# The Sedov scheme of cases/sedov_2d.yaml (README, 'Sedov-Taylor blasts') but with a wider kernel,
# eta 2.4 (h = 2.4 dx, about 72 neighbours; from 2026-12-22, was 1.5): it smooths the lattice's
# density ripples behind the shock (worst-bin scatter 2.4-4.4 % against 6.0-6.8 % at eta 1.5) and keeps
# the shock radius within 0.25 %, at the cost of a lower peak (88-93 %) and a larger L1. Run on 2 ranks:
#   mpirun -np 2 build/sph cases/sedov_2d_1e5.yaml && python3 -m sph.compare_sedov output/sedov_2d_1e5
scene: sedov_2d_1e5
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-0.5, -0.5], max: [0.5, 0.5], reflective: [true, true]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.6666666666666667}
initial_conditions:
  builder: lattices
  lattices:
    - {material: gas, min: [-0.5, -0.5], max: [0.5, 0.5], spacing: 0.003125, density: 1.0, pressure: 1.0e-5}
  energy_deposits:
    - {center: [0.0, 0.0], radius: 0.009375, energy: 1.0}
kernel: wendland_c2
smoothing_length: {mode: variable, eta: 2.4}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0, eta2_factor: 0.01}
  energy_equation: {form: lagrangian, energy_rate_limit: true, compatible: true}  # Owen 2014: energy to round-off (README)
time: {mode: adaptive, courant: 0.3, end: 0.1, progress_every: 200}
output: {directory: output/sedov_2d_1e5, every_time: 0.025}
