// What `vedo-sim view` draws, read from a result file. The file may come
// from someone else, so it is read through ResultReader: every dataset is
// checked for type and shape before it is read, every index before it is
// used, and the amount read is bounded by `maxFloats`, not by counts the
// file states.
//
// Bodies with a finite radius that are not walls are drawn as spheres of
// that radius (a capsule or a polyhedron as its bounding sphere); walls (the
// fixed and prescribed bodies of /walls) as their triangles.
#pragma once

#include "vedo/Types.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vedo::host {

struct ResultScene {
  std::string file;                  // the result file
  std::size_t bodies = 0;            // spheres drawn (B)
  std::size_t fileFrames = 0;        // frames in the file
  std::vector<std::uint64_t> frames; // [F] the frames shown (indices into the file's)
  std::vector<double> time;          // [F] their times, s
  Vec3 centre = Vec3::Zero();        // positions are stored relative to it
  double extent = 1;                 // the scene's size, for the camera
  std::vector<float> radius;         // [B] m
  std::vector<float> group;          // [B] index into groupNames
  std::vector<std::string> groupNames;
  std::vector<float> position;          // [F, B, 3] m, NaN: not in the run at that frame
  std::vector<float> speed;             // [F, B] m/s
  std::vector<std::uint32_t> triangles; // [T, 3] wall triangles (into one block's vertices)
  std::size_t wallVertices = 0;         // V
  std::vector<float> wallPoints;        // [P, V, 3] m: the wall corners, one block per move
  std::vector<std::uint32_t> wallBlock; // [F] the block of each frame shown
};

// Reads up to `maxFrames` frames spread evenly over the run (the first and
// the last among them), fewer if the bodies' arrays would exceed
// `maxFloats` floats. Throws InputError naming the file and what is wrong.
ResultScene readResultScene(const std::string& path, std::size_t maxFrames, std::size_t maxFloats);

} // namespace vedo::host
