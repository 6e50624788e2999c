# expect: row 20 of /PartType0 of file
scene: bad_scene
dimension: 1
units: {length: m, mass: kg, time: s}
domain: {min: [-0.6], max: [0.6]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.4}
initial_conditions:
  builder: file
  # 20 particles at the cell centres of [-0.5, 0.5); row 20 repeats row 5 (x = -0.225 m)
  file: ic_file_duplicate_particle.h5
  material: gas
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.1}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
time: {mode: fixed, dt: 0.0025, end: 0.01, progress_every: 10}
output: {directory: output/bad_scene, every_time: 0.05}
decomposition: {type: slab, axis: 0}
