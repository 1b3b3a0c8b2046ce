# The quick-start box filled during the run: glass beads of log-normal sizes
# (median 2 mm, sigma of ln d 0.25, truncated to 1.2-3.2 mm) enter through a
# face 6 cm up at 10 000 beads/s for 0.2 s, then settle. The run summary and
# /insert/0 in the result file give what entered (count, mass, d10/d50/d90).
vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 2.0e-5
  end_time: 0.4
  output: {file: pour-stream.h5, every: 0.01}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
  side: {shape: plate, half_length_x: 0.02, half_length_y: 0.04, density: 0, behavior: fixed, group: walls}
objects:
  - {model: floor, position: [0, 0, 0]}
  - {model: side, position: [-0.012, 0, 0.04], axis: [1, 0, 0]}
  - {model: side, position: [0.012, 0, 0.04], axis: [-1, 0, 0]}
  - {model: side, position: [0, -0.012, 0.04], axis: [0, 1, 0]}
  - {model: side, position: [0, 0.012, 0.04], axis: [0, -1, 0]}
insert:
  - model: bead
    face: {centre: [0, 0, 0.06], normal: [0, 0, -1], half_length_x: 0.011, half_length_y: 0.011}
    rate: 10000
    start: 0
    end: 0.2
    velocity: [0, 0, -0.5]
    distribution: {type: log-normal, median: 2.0e-3, sigma: 0.25, min: 1.2e-3, max: 3.2e-3}
    seed: 1
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
