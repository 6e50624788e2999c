# Shear-driven cavity, 2D, with the seed's Lennard-Jones range r0 = 2.0e-5 m (docs/scenes.md section 2)
# instead of the book code's r0 = dx/2 = 1.25e-5 m; otherwise cases/cavity_morris.yaml (the book's
# set-up: 40 x 40 fluid particles, 320 virtual particles at dx/2 on the walls, p = c^2 rho with
# c = 0.01 m/s, Morris viscosity, XSPH 0.3, Wendland C2 with h = dx).
# The first fluid row sits 1.25e-5 m from the walls, inside r0, where the force is ~2e5 m/s^2: the
# body-force limit 0.25 sqrt(h / |a|) is 2.2e-6 s, and the seed's fixed 5e-5 s step is refused at the
# start (try: --set time.mode=fixed). This scene therefore runs adaptively (courant 0.9); the first
# rows are pushed off the walls within a few hundred steps, after which the viscous limit (4.4e-5 s)
# sets the step.
scene: cavity_seed_r0_2e-5
dimension: 2
units: {length: m, mass: kg, time: s}
domain: {min: [0.0, 0.0], max: [1.0e-3, 1.0e-3]}
materials:
  - name: water
    rest_density: 1000.0      # kg/m^2 (2D)
    viscosity: 1.0e-3         # Pa s
    eos: {type: morris, sound_speed: 0.01}   # p = c^2 rho, c in m/s
initial_conditions:
  builder: lattices
  lattices:
    # fluid at cell centres, dx = 2.5e-5 m, m = rho dx^2
    - {material: water, min: [0.0, 0.0], max: [1.0e-3, 1.0e-3], spacing: 2.5e-5, density: 1000.0}
  boundaries:
    # virtual particles at dx/2 on the walls: 81 top (moving lid), 81 bottom, 79 left, 79 right
    - {material: water, from: [0.0, 1.0e-3], to: [1.0e-3, 1.0e-3], count: 81, velocity: [1.0e-3, 0.0], mass: 6.25e-7}
    - {material: water, from: [0.0, 0.0], to: [1.0e-3, 0.0], count: 81, mass: 6.25e-7}
    - {material: water, from: [0.0, 1.25e-5], to: [0.0, 9.875e-4], count: 79, mass: 6.25e-7}
    - {material: water, from: [1.0e-3, 1.25e-5], to: [1.0e-3, 9.875e-4], count: 79, mass: 6.25e-7}
kernel: wendland_c2
smoothing_length: {mode: constant, value: 2.5e-5}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  laminar_viscosity: {formulation: morris}
  xsph: {epsilon: 0.3}
  boundary_force: {D: 0.01, r0: 2.0e-5, n1: 12, n2: 4}
time:
  mode: adaptive
  courant: 0.9
  dt: 5.0e-5      # upper bound on the adaptive step: the seed's step
  end: 3.0
  progress_every: 2000
  # statistically steady: window means over 0.5 s change by less than 2.5 % (not reached by 3 s)
  steady_state: {tolerance: 0.025, every_steps: 10000, cells: 8, sample_every: 100}
output: {directory: output/cavity_seed_r0_2e-5, every_time: 0.5}
decomposition: {type: slab, axis: 0}
# The Lennard-Jones push at the start throws the corner particles at up to 92 c (0.92 m/s at step 3,
# 920 times the lid speed; below 8.2 c after step 100, 0.085 c after step 4000; measured to
# t = 0.3 s), far above the watchdog's default speed limit of 10 c, which stops this scene at step
# 1: the scene knowingly starts this way (the seed's r0), so it raises the limit (README, 'Run
# watchdog').
watchdog: {speed_factor: 200}
