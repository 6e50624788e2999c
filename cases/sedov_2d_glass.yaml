# Sedov-Taylor blast in 2D of cases/sedov_2d.yaml (PySPH's set-up: gamma 5/3, rho0 = 1 kg/m^2, E = 1 J/m,
# t_end = 0.1 s, exact R = 0.3649 m), its 10 816 particles on a glass instead of the 104 x 104 lattice
# (README 'Glass initial arrangement'): the lattice's diagonals, along which particles stream through
# the shock, are gone. The glass (python3 -m sph.glass: a lattice displaced by 2 spacings, relaxed by particle
# shifting against mirror images of the walls, seed 1, 500 steps) is made first:
#   PYTHONPATH=python python3 -m sph.glass cases/glass/sedov_2d_glass.hdf5 --min -0.5 -0.5 \
#       --max 0.5 0.5 --spacing 0.009615384615384616
#   build/sph cases/sedov_2d_glass.yaml && python3 -m sph.compare_sedov output/sedov_2d_glass --rho0 1
#   (the file has no lattice: compare_sedov takes rho0 = 1 from --rho0 1)
# The deposit reaches 0.04 m (4.2 dx, ~55 particles; the lattice scene's 0.03 m reaches ~30, whose
# arrangement on a glass is anisotropic enough to dent the shock: README). Everything else is
# cases/sedov_2d.yaml: reflective walls (the glass is relaxed against their mirror images), cubic
# B-spline deposit weights, ambient pressure 1e-5 Pa m (e = p / ((gamma - 1) rho) = 1.5e-5 J/kg), the
# Sedov scheme.
scene: sedov_2d_glass
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [-0.5, -0.5], max: [0.5, 0.5], reflective: [true, true]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.6666666666666667}
initial_conditions:
  builder: file
  file: glass/sedov_2d_glass.hdf5   # relative to this file: shipped in cases/glass/, made by the command above
  material: gas
  internal_energy: 1.5e-5
  energy_deposits:
    - {center: [0.0, 0.0], radius: 0.04, energy: 1.0}
kernel: wendland_c2
smoothing_length: {mode: variable, eta: 1.5}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0, eta2_factor: 0.01}
  energy_equation: {form: lagrangian, energy_rate_limit: true, compatible: true}
time: {mode: adaptive, courant: 0.3, end: 0.1, progress_every: 200}
output: {directory: output/sedov_2d_glass, every_time: 0.05}
