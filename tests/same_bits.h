#pragma once
// Bit-for-bit comparisons for the tests of computations that promise identical results (the
// culled passes against the exhaustive ones): == would call -0.0 and 0.0 equal and NaN unequal.
#include <cstring>
#include <type_traits>

#include <Eigen/Core>

namespace uavnav::testing {

template <typename T>
bool SameBits(const T& a, const T& b) {
  static_assert(std::is_trivially_copyable_v<T>, "SameBits compares object representations");
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

inline bool SameVector(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return SameBits(a.x(), b.x()) && SameBits(a.y(), b.y()) && SameBits(a.z(), b.z());
}

}  // namespace uavnav::testing
