# "settle" benchmark, 100k: 50 x 50 x 40 = 100000 spheres on a jittered lattice fall
# in a closed box of six planes for 2000 steps (spec: bench/settle/CASE.md).
# Written by bench/settle/prepare; the bodies are read from data/settle-100k.txt.
# Only the final frame matters (output every = end_time; vedo-sim also writes t = 0).
vedo: 1
plugins: [spheres, walls, contact-laws]
system:
  dt: 1.0e-5
  end_time: 0.02
  output: {file: settle-100k.h5, every: 0.02}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
  skin: 2.0e-4
models:
  grain: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: grains}
  wall: {shape: plane, behavior: fixed, group: walls}
objects:
  - file: {path: data/settle-100k.txt, model: grain, columns: [id, x, y, z, radius]}
  # six planes on the box faces, normals (axis) pointing into the box
  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}
  - {model: wall, position: [0.11, 0, 0], axis: [-1, 0, 0]}
  - {model: wall, position: [0, 0, 0], axis: [0, 1, 0]}
  - {model: wall, position: [0, 0.11, 0], axis: [0, -1, 0]}
  - {model: wall, position: [0, 0, 0], axis: [0, 0, 1]}
  - {model: wall, position: [0, 0, 0.09240000000000001], axis: [0, 0, -1]}
interactions:
  - between: [grains, grains]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5, tangential: liggghts}
  - between: [grains, walls]
    solver: hertz-mindlin
    params: {youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5, tangential: liggghts}
