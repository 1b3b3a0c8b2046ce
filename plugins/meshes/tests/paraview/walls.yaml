# Every wall shape once, one of them turning, for the ParaView check
# (walls_check.sh): the sidecar's "walls" grid shows them all.
vedo: 1
plugins: [spheres, walls, meshes, capsules, polyhedra, contact-laws]
system:
  dt: 1.0e-4
  end_time: 0.002
  output: {file: walls.h5, every: 0.001}
models:
  ball: {shape: sphere, radius: 0.01, density: 2500}
  floor: {shape: plane, density: 0, behavior: fixed}
  plate: {shape: plate, half_length_x: 0.1, half_length_y: 0.05, density: 0, behavior: fixed}
  drum: {shape: cylinder, radius: 0.1, half_length: 0.05, side: inner, density: 0, behavior: fixed}
  rounded: {shape: rounded-plate, half_length_x: 0.05, half_length_y: 0.03, radius: 0.01, density: 7800, behavior: fixed}
  outlet: {shape: plate-with-hole, half_length_x: 0.05, half_length_y: 0.05, hole_radius: 0.02, density: 0, behavior: fixed}
  bar: {shape: capsule, radius: 0.01, half_length: 0.05, density: 7800, behavior: fixed}
  block: {shape: polyhedron, generator: box, half_extents: [0.02, 0.02, 0.02], density: 2500, behavior: fixed}
  mixer: {shape: mesh, file: box.obj, density: 0, behavior: {law: prescribed, angular_velocity: [0, 0, 5]}}
objects:
  - {model: ball, position: [0, 0, 0.5]}
  - {model: floor, position: [0, 0, 0]}
  - {model: plate, position: [0, 0.3, 0.1]}
  - {model: drum, position: [0.4, 0, 0.2]}
  - {model: rounded, position: [-0.3, 0, 0.1]}
  - {model: outlet, position: [0, -0.3, 0.1]}
  - {model: bar, position: [0.3, 0.3, 0.1]}
  - {model: block, position: [-0.3, 0.3, 0.1]}
  - {model: mixer, position: [-0.3, -0.3, 0.1]}
