# Quick start: 2 000 glass beads poured into a box with a cylindrical post,
# Hertz-Mindlin contacts. Runs in a few seconds; open quickstart.xmf in ParaView.
vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 2.0e-5
  end_time: 0.3
  output: {file: quickstart.h5, every: 0.01}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
  side: {shape: plate, half_length_x: 0.02, half_length_y: 0.03, density: 0, behavior: fixed, group: walls}
  post: {shape: cylinder, radius: 2.0e-3, half_length: 0.003, density: 7800, behavior: fixed, group: walls}
objects:
  - random_fill: {models: [{model: bead, count: 200}], box: {lo: [-0.0115, -0.0115, 0.007], hi: [0.0115, 0.0115, 0.07]}, seed: 1}
  - {model: floor, position: [0, 0, 0]}
  - {model: side, position: [-0.012, 0, 0.03], axis: [1, 0, 0]}
  - {model: side, position: [0.012, 0, 0.03], axis: [-1, 0, 0]}
  - {model: side, position: [0, -0.012, 0.03], axis: [0, 1, 0]}
  - {model: side, position: [0, 0.012, 0.03], axis: [0, -1, 0]}
  - {model: post, position: [0, 0, 0.003]}
interactions:
  - between: [beads, beads]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
  - between: [beads, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5}
