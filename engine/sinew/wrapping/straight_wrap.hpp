#pragma once
// The result every wrapping kernel gives when the line stays straight from o to i (obstacle
// frame): no contact, the chord's length, and the status that says why.
#include "sinew/wrapping/wrap_kernels.hpp"

namespace sinew {

inline WrapResult straight_wrap(const Vec3& o, const Vec3& i, WrapStatus status) {
  WrapResult w;
  w.status = status;
  w.entry = o;
  w.exit = i;
  w.length = (i - o).norm();
  return w;
}

}  // namespace sinew
