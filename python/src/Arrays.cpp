#include "Arrays.hpp"

#include <algorithm>
#include <numeric>
#include <string>

namespace vedo::python {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");

std::vector<Index> rowsById(const Simulation& sim) {
  const BodyStore& b = sim.bodies;
  // Ids are usually dense (1..N): then a walk over the kernel's id map gives
  // the order in O(N) instead of a sort (it matters for a callback every step).
  BodyId maxId = 0;
  for (BodyId id : b.id) maxId = std::max(maxId, id);
  if (maxId < 4 * BodyId(b.size()) + 64) {
    std::vector<Index> rows;
    rows.reserve(b.size());
    for (BodyId id = 0; id <= maxId; ++id)
      if (const Index k = sim.indexOf(id); k != kNoIndex && k < b.size() && b.id[k] == id)
        rows.push_back(k);
    if (rows.size() == b.size()) return rows;
  }
  std::vector<Index> rows(b.size());
  std::iota(rows.begin(), rows.end(), Index(0));
  std::sort(rows.begin(), rows.end(), [&](Index p, Index q) { return b.id[p] < b.id[q]; });
  return rows;
}

namespace {

template <class T>
py::array readOnly(std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, const T* data,
                   py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  // Writing would bypass the kernel (neighbour lists, energies); views are for reading.
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

} // namespace

py::array viewOf(const std::vector<Vec3>& a, py::handle owner) {
  return readOnly<double>({py::ssize_t(a.size()), 3}, {sizeof(Vec3), sizeof(double)},
                          a.empty() ? nullptr : a[0].data(), owner);
}
py::array viewOf(const std::vector<Quat>& a, py::handle owner) {
  return readOnly<double>({py::ssize_t(a.size()), 4}, {sizeof(Quat), sizeof(double)},
                          a.empty() ? nullptr : a[0].coeffs().data(), owner);
}
py::array viewOf(const std::vector<Scalar>& a, py::handle owner) {
  return readOnly<double>({py::ssize_t(a.size())}, {sizeof(Scalar)}, a.data(), owner);
}
py::array viewOf(const std::vector<std::uint32_t>& a, py::handle owner) {
  return readOnly<std::uint32_t>({py::ssize_t(a.size())}, {sizeof(std::uint32_t)}, a.data(), owner);
}
py::array viewOf(const std::vector<BodyId>& a, py::handle owner) {
  return readOnly<std::uint64_t>({py::ssize_t(a.size())}, {sizeof(BodyId)}, a.data(), owner);
}

py::array_t<double> byId(const Simulation& sim, const std::vector<Vec3>& a) {
  const std::vector<Index> rows = rowsById(sim);
  py::array_t<double> out({py::ssize_t(rows.size()), py::ssize_t(3)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (int c = 0; c < 3; ++c) o(py::ssize_t(r), c) = a[rows[r]][c];
  return out;
}

py::array_t<double> byId(const Simulation& sim, const std::vector<Scalar>& a) {
  const std::vector<Index> rows = rowsById(sim);
  py::array_t<double> out(py::ssize_t(rows.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t r = 0; r < rows.size(); ++r) o(py::ssize_t(r)) = a[rows[r]];
  return out;
}

py::array_t<std::uint32_t> byId(const Simulation& sim, const std::vector<std::uint32_t>& a) {
  const std::vector<Index> rows = rowsById(sim);
  py::array_t<std::uint32_t> out(py::ssize_t(rows.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t r = 0; r < rows.size(); ++r) o(py::ssize_t(r)) = a[rows[r]];
  return out;
}

py::array_t<std::uint64_t> idsSorted(const Simulation& sim) {
  const std::vector<Index> rows = rowsById(sim);
  py::array_t<std::uint64_t> out(py::ssize_t(rows.size()));
  auto o = out.mutable_unchecked<1>();
  for (std::size_t r = 0; r < rows.size(); ++r) o(py::ssize_t(r)) = sim.bodies.id[rows[r]];
  return out;
}

py::array_t<double> orientationsById(const Simulation& sim) {
  const std::vector<Index> rows = rowsById(sim);
  py::array_t<double> out({py::ssize_t(rows.size()), py::ssize_t(4)});
  auto o = out.mutable_unchecked<2>();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Quat& q = sim.bodies.q[rows[r]];
    const py::ssize_t i = py::ssize_t(r);
    o(i, 0) = q.w();
    o(i, 1) = q.x();
    o(i, 2) = q.y();
    o(i, 3) = q.z();
  }
  return out;
}

py::array_t<double, py::array::c_style | py::array::forcecast>
perBodyVectors(const py::handle& values, std::size_t n, const char* what) {
  using Arr = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Arr a = Arr::ensure(values);
  if (!a) {
    PyErr_Clear();
    throw py::value_error(std::string(what) + ": expected an array of numbers of shape (" +
                          std::to_string(n) + ", 3)");
  }
  if (a.ndim() != 2 || a.shape(0) != py::ssize_t(n) || a.shape(1) != 3) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d)
      shape += (d ? ", " : "") + std::to_string(a.shape(d));
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(n) +
                          ", 3), one row per body in id order, got " + shape +
                          (a.ndim() == 1 ? ",)" : ")"));
  }
  return a;
}

} // namespace vedo::python
