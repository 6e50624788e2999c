# Sedov-Taylor blast in 3D for issue 13's 1e5 target: cases/sedov_3d.yaml (48^3 = 110 592 particles,
# E = 1 J, gamma 5/3, rho0 = 1 kg/m^3, t_end = 0.05 s, exact R = 0.2408, 0.3013, 0.3475 m at
# t = 0.02, 0.035, 0.05 s) in the smaller box [-0.4, 0.4]^3 m, so the same particles are 1.25x finer
# (dx = 0.016667 m, the spacing of 60^3 in the unit box), with the compatible energy update on.
# The reflective walls stay 0.0525 m beyond the shock at t_end, about the kernel support there
# (2h = 3 dx = 0.05 m): at t_end the front's smoothed precursor (rho > 1.01 rho0) reaches the
# particle layer next to the walls at the six face centres (speeds there <= 0.03 m/s, 2 m/s behind
# the shock; measured 2026-12-22). The energy goes into the particles within
# 0.05 m (3 dx) of the centre, weighted by the cubic B-spline (initial_conditions.energy_deposits).
# Scheme: that of cases/sedov_2d.yaml (README, 'Sedov-Taylor blasts'). Run on 2 ranks:
#   mpirun -np 2 build/sph cases/sedov_3d_1e5.yaml && python3 -m sph.compare_sedov output/sedov_3d_1e5
scene: sedov_3d_1e5
dimension: 3
units: {length: m, mass: kg, time: s}
domain: {min: [-0.4, -0.4, -0.4], max: [0.4, 0.4, 0.4], reflective: [true, true, true]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.6666666666666667}
initial_conditions:
  builder: lattices
  lattices:
    - {material: gas, min: [-0.4, -0.4, -0.4], max: [0.4, 0.4, 0.4], spacing: 0.016666666666666666, density: 1.0, pressure: 1.0e-5}
  energy_deposits:
    - {center: [0.0, 0.0, 0.0], radius: 0.05, energy: 1.0}
kernel: wendland_c2
smoothing_length: {mode: variable, eta: 1.5}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0, eta2_factor: 0.01}
  energy_equation: {form: lagrangian, energy_rate_limit: true, compatible: true}
time: {mode: adaptive, courant: 0.3, end: 0.05, progress_every: 50}
output: {directory: output/sedov_3d_1e5, every_time: 0.005}
