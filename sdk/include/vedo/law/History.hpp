// A typed view of one contact's history (its doubles in the solver's state
// array), instead of `state + slot * N` written by hand in every law.
#pragma once

#include "vedo/Contact.hpp"

namespace vedo::law {

class History {
public:
  History(Scalar* state, const Contact& c, unsigned stride)
      : p_(state + std::size_t(c.slot) * stride), n_(stride) {}
  Scalar& operator[](unsigned k) { return p_[k]; }
  Scalar operator[](unsigned k) const { return p_[k]; }
  // Three doubles from offset k as a vector (a spring's displacement).
  Eigen::Map<Vec3> vec3(unsigned k) { return Eigen::Map<Vec3>(p_ + k); }
  void clear() {
    for (unsigned k = 0; k < n_; ++k) p_[k] = 0;
  }
  Scalar* data() { return p_; }

private:
  Scalar* p_;
  unsigned n_;
};

} // namespace vedo::law
