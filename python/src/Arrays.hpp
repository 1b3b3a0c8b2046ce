// NumPy arrays of the kernel's body arrays. Two kinds:
// - views: the BodyStore's own memory in storage order (zero copy). The
//   kernel re-sorts and may reallocate its arrays at any neighbour rebuild,
//   so a view is valid until the simulation steps again;
// - copies in body-id order (the rows of the result file's /frames), which
//   stay valid and keep their order.
#pragma once

#include "vedo/Simulation.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <vector>

namespace vedo::python {

namespace py = pybind11;

// Body indices by ascending id (row r of an id-ordered array is body rows[r]).
std::vector<Index> rowsById(const Simulation& sim);

// [N, 3] view of an array of Vec3 (or [N, 4] of quaternions, x y z w as Eigen
// stores them), [N] of scalars or integers; `owner` is kept alive by the view.
py::array viewOf(const std::vector<Vec3>& a, py::handle owner);
py::array viewOf(const std::vector<Quat>& a, py::handle owner);
py::array viewOf(const std::vector<Scalar>& a, py::handle owner);
py::array viewOf(const std::vector<std::uint32_t>& a, py::handle owner);
py::array viewOf(const std::vector<BodyId>& a, py::handle owner);

// Copies in id order.
py::array_t<double> byId(const Simulation& sim, const std::vector<Vec3>& a);
py::array_t<double> byId(const Simulation& sim, const std::vector<Scalar>& a);
py::array_t<std::uint32_t> byId(const Simulation& sim, const std::vector<std::uint32_t>& a);
py::array_t<std::uint64_t> idsSorted(const Simulation& sim);
// Orientations as the result file has them: w, x, y, z.
py::array_t<double> orientationsById(const Simulation& sim);

// A [N, 3] float64 array (anything NumPy converts) checked against the
// number of bodies; ValueError naming `what` otherwise.
py::array_t<double, py::array::c_style | py::array::forcecast>
perBodyVectors(const py::handle& values, std::size_t n, const char* what);

} // namespace vedo::python
