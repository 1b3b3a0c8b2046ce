# Sieve analysis of polyhedral aggregates (paper section 5.4), written by
# tools/sieve-analysis generate; 618 aggregates of 20 random-hull models
# (vertex lists: random points in an ellipsoid 1.4 : 1 : 0.7, scaled by vedo-sim to
# the sieve size given). Shaken for 6 s: a horizontal circle of 2 mm at 15 Hz
# and a vertical throw of 1.5 mm at 19.3 Hz (peak vertical acceleration 2.2 g).
vedo: 1
plugins: [walls, polyhedra]
system:
  dt: 7e-06
  end_time: 6
  output: {file: sieve.h5, every: 0.05}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
  skin: 1.0e-3
models:
  agg0_0: {shape: polyhedron, generator: vertices, size: 0.0106183, size_by: sieve, density: 2650, group: aggregates,
    vertices: "0.413404 0.332254 0.010644; -0.313458 -0.404032 0.092896; 0.223446 0.106803 0.306319; -0.426917 0.362240 0.003356; 0.050331 0.267810 0.015926; -0.036384 -0.410659 -0.076533; 0.105824 0.354880 0.168857; 0.095215 -0.385535 0.007103; 0.132315 0.475623 -0.015775; 0.073757 -0.350756 -0.090939; 0.629047 -0.021067 0.103573; 0.154658 -0.101093 -0.284437; 0.316992 -0.411642 -0.096689; 0.466047 0.178578 -0.180995"}
  sieve0: {shape: sieve, half_length_x: 0.04, half_length_y: 0.04, opening: 0.0095, wire: 0.0025, density: 0, group: screens, behavior: {law: shaker, amplitude: [0.002, 0.002, 0.0015], frequency: [15, 15, 19.3], phase: [0, 1.5707963, 0]}}
  sieve1: {shape: sieve, half_length_x: 0.04, half_length_y: 0.04, opening: 0.00475, wire: 0.0014, density: 0, group: screens, behavior: {law: shaker, amplitude: [0.002, 0.002, 0.0015], frequency: [15, 15, 19.3], phase: [0, 1.5707963, 0]}}
  sieve2: {shape: sieve, half_length_x: 0.04, half_length_y: 0.04, opening: 0.00236, wire: 0.001, density: 0, group: screens, behavior: {law: shaker, amplitude: [0.002, 0.002, 0.0015], frequency: [15, 15, 19.3], phase: [0, 1.5707963, 0]}}
  pan: {shape: plate, half_length_x: 0.044, half_length_y: 0.044, thickness: 0.004, density: 0, group: box, behavior: {law: shaker, amplitude: [0.002, 0.002, 0.0015], frequency: [15, 15, 19.3], phase: [0, 1.5707963, 0]}}
  wall: {shape: plate, half_length_x: 0.2025, half_length_y: 0.2025, thickness: 0.004, density: 0, group: box, behavior: {law: shaker, amplitude: [0.002, 0.002, 0.0015], frequency: [15, 15, 19.3], phase: [0, 1.5707963, 0]}}
objects:
  - {model: sieve0, position: [0, 0, 0.105]}
  - {model: sieve1, position: [0, 0, 0.07]}
  - {model: sieve2, position: [0, 0, 0.035]}
  - {model: pan, position: [0, 0, -0.002]}
  - {model: wall, position: [0.042, 0, 0.1925], axis: [1, 0, 0]}
  - {model: wall, position: [-0.042, 0, 0.1925], axis: [-1, 0, 0]}
  - {model: wall, position: [0, 0.042, 0.1925], axis: [0, 1, 0]}
  - {model: wall, position: [0, -0.042, 0.1925], axis: [0, -1, 0]}
  - {model: agg0_0, position: [0.0122776, -0.0297504, 0.117], orientation: [0.575906, -0.620526, -0.522598, 0.100848]}
interactions:
  - between: [aggregates, aggregates]
    solver: polyhedral-contact
    params: {kn: 2000, restitution: 0.3, friction: 0.5}
  - between: [aggregates, screens]
    solver: polyhedral-contact
    params: {kn: 2000, restitution: 0.3, friction: 0.5}
  - between: [aggregates, box]
    solver: polyhedral-contact
    params: {kn: 2000, restitution: 0.3, friction: 0.5}
measurements:
  sieving: {type: sieve-passing, group: aggregates}
