# Sod shock tube, 1D (the book's code, not a seed figure; docs/scenes.md section 1), kernel: cubic_spline. Liu & Liu (2003)
# set-up as the book's code runs it: 400 equal-mass particles, h = 0.015 constant, alpha = 1, beta = 1, t_end = 0.2 s.
# The book's code: beta = 1, dt = 0.005 s (40 steps), which is stable.
scene: sod_liu_liu_book
dimension: 1
units: {length: m, mass: kg, time: s}
domain: {min: [-0.6], max: [0.6]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.4}
initial_conditions:
  builder: lattices
  lattices:
    # Liu & Liu: x = -0.6 + (i - 1) dx, i = 1..320 (rho 1, p 1, e 2.5)
    - {material: gas, min: [-0.6], max: [0.0], spacing: 0.001875, offset: 0.0, density: 1.0, pressure: 1.0}
    # Liu & Liu: x = 0.0075 k, k = 1..80 (rho 0.25, p 0.1795, e 1.795)
    - {material: gas, min: [0.0], max: [0.6], spacing: 0.0075, offset: 1.0, include_max: true,
       density: 0.25, pressure: 0.1795}
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.015}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 1.0, eta2_factor: 0.01}
  energy_equation: {}
# The book's 0.005 s is above the predicted stable step of the cubic spline (0.47 x 0.007923 s,
# measured with beta = 2; README, 'Time step'), and completes with this scene's beta = 1: the t = 0
# check is off (stability_check: false); the run still stops if the step exceeds the limit later.
time: {mode: fixed, dt: 0.005, end: 0.2, progress_every: 10, stability_check: false}
output: {directory: output/sod_liu_liu_book, every_time: 0.05}
decomposition: {type: slab, axis: 0}
analysis:
  riemann: {left: [1.0, 0.0, 1.0], right: [0.25, 0.0, 0.1795], x0: 0.0, gamma: 1.4, window: [-0.35, 0.35]}
