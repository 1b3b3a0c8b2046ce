// Volume, centre of mass and inertia tensor of a closed polyhedron (unit
// density) by the divergence theorem over its fan-triangulated faces
// (Eberly, "Polyhedral Mass Properties (Revisited)", after Mirtich 1996).
#pragma once

#include "ConvexMesh.hpp"

namespace vedo::poly {

struct PolyMass {
  Scalar volume = 0;
  Vec3 centre = Vec3::Zero();
  Mat3 inertia = Mat3::Zero(); // about the centre, unit density
};

PolyMass polyhedronMass(const ConvexMesh& m);

// The mesh moved to its principal frame at the centre of mass: returns the
// rotation R (columns: principal axes in the input frame) and the principal
// moments (unit density); m's vertices become R^T (v - centre).
struct PrincipalFrame {
  Mat3 rotation = Mat3::Identity();
  Vec3 centre = Vec3::Zero();
  Vec3 moments = Vec3::Zero();
  Scalar volume = 0;
};
PrincipalFrame toPrincipalFrame(ConvexMesh& m);

} // namespace vedo::poly
