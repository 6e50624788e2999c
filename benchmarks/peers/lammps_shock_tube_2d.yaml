# Peer benchmark scene: LAMMPS's SPH example shock_tube/shock2d.lmp (Debian lammps-examples,
# /usr/share/lammps/examples/PACKAGES/sph) rebuilt with the same work: the same 2008 particles on a
# unit square lattice (x = -100..150, y = -4..3, periodic in y, free ends in x), masses 1 and 0.25,
# e = 2.5 and 0.625, support radius 4 (cubic spline, h = 2), summation density every step, ideal gas
# gamma 1.4, Monaghan viscosity alpha 0.75 (LAMMPS sph/idealgas nu = 0.75, no beta), the energy
# equation, fixed dt 0.05, 400 steps (t = 20). benchmarks/peers.sh runs it beside LAMMPS.
scene: lammps_shock_tube_2d
dimension: 2
domain: {min: [-101.0, -4.0], max: [152.0, 4.0], periodic: [false, true]}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
initial_conditions:
  lattices:
    - {material: gas, min: [-100.0, -4.0], max: [0.5, 4.0], spacing: 1.0, offset: 0.0, density: 1.0, pressure: 1.0}
    - {material: gas, min: [1.0, -4.0], max: [150.5, 4.0], spacing: 1.0, offset: 0.0, density: 0.25, pressure: 0.0625}
kernel: cubic_spline
smoothing_length: {mode: constant, value: 2.0}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 0.75, beta: 0.0}
  energy_equation: {}
time: {mode: fixed, dt: 0.05, end: 20.0}
output: {directory: output/lammps_shock_tube_2d, every_time: 0, initial: false}
