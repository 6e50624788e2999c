# blowup_1d.yaml moved right by 0.5 m, beside a block of cold gas at rest far to the left: the
# same blow-up (a negative internal energy in the first step), now on particles that rank 1 owns
# in a 2-rank slab decomposition (the 220 particles split 110/110 inside the left block of 120, so
# rank 1 owns the moving gas wherever it goes in the step).
# The blow-up diagnosis must name the same particle on any rank count (tests/test_watchdog.cpp).
scene: blowup_right_1d
dimension: 1
domain: {min: [-2.5], max: [2.0]}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
initial_conditions:
  lattices:
    - {material: gas, min: [-2.1], max: [-0.9], spacing: 0.01, density: 1.0, pressure: 1.0e-6}
    - {material: gas, min: [0.0], max: [0.5], spacing: 0.01, density: 1.0, pressure: 1.0e-6, velocity: [-20.0]}
    - {material: gas, min: [0.5], max: [1.0], spacing: 0.01, density: 1.0, pressure: 1.0, velocity: [20.0]}
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.02}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  energy_equation: {}
time: {mode: adaptive, end: 1.0, courant: 1.0}
decomposition: {type: slab, axis: 0}
