# Two beads dropped onto a floor, held by the out-of-tree linear-viscous law:
# the dashpot must dissipate energy, the spring must keep them above the floor.
vedo: 1
plugins: [spheres, walls, linear-viscous]
system:
  dt: 1.0e-5
  end_time: 0.05
  output: {file: linear-viscous.h5, every: 1.0e-3}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
  floor: {shape: plane, behavior: fixed, group: walls, density: 0}
objects:
  - {model: bead, position: [0, 0, 1.5e-3]}
  - {model: bead, position: [0, 0, 3.7e-3]}
  - {model: floor, position: [0, 0, 0]}
interactions:
  - between: [beads, beads]
    solver: linear-viscous
    params: {k: 1.0e3, c: 2.0e-2}
  - between: [beads, walls]
    solver: linear-viscous
    params: {k: 1.0e3, c: 2.0e-2}
