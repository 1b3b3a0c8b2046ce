// A check before the run: does a rectangular wall (any shape whose row holds
// half_length_x and half_length_y: plate, plate-with-hole, rounded-plate,
// sieve) stop short of another wall by more than the smallest particle? Such
// a gap in a container lets the particles leak out (the quickstart box once
// lost 1,192 of its 2,000 beads under two side plates turned the wrong way).
#pragma once

#include "vedo/DOWorld.hpp"
#include "vedo/Simulation.hpp"
#include <string>
#include <vector>

namespace vedo::host {

struct WallGap {
  BodyId plate = 0, other = 0; // the wall that stops short, the wall it points at
  Vec3 edgePoint = Vec3::Zero();
  Scalar gap = 0;      // distance from the edge point to the other wall, m
  Scalar smallest = 0; // the smallest mobile particle's diameter, m
};

// For every edge of every fixed or prescribed rectangular wall, points along
// the edge are traced outwards in the wall's plane (sphere tracing on the
// shapes' surface distances) up to twice the wall's half length across that
// edge: a wall met within that reach is one the edge was meant to close on,
// and a clearance larger than `smallest` (default: the smallest diameter of
// the bodies that respond to forces) is reported, once per plate edge.
// Edges that rest on another wall (within `smallest`) along a quarter of
// their 17 sample points or more (the part beyond overhangs the container,
// as the walls of a hopper past its corners), or point at nothing within
// reach (an open top, a funnel's orifice between two edges), pass.
std::vector<WallGap> wallGaps(const Simulation& s, Scalar smallest = 0);

// "scenario.yaml:18:5: the plate (model 'side') stops 0.01 m short of the
// wall at scenario.yaml:17:5 ...", for each gap; `bodies` are the scenario's
// (for the locations, by id).
std::vector<std::string> describeWallGaps(const std::vector<WallGap>& gaps, const Simulation& s,
                                          const std::vector<DOStatus>& bodies);

} // namespace vedo::host
