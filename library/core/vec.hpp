#pragma once
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace dpm {
using Vec3 = Eigen::Vector3d;
static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is three packed doubles");

// An array of Vec3 as 3n doubles, for the inner loops. A cast of the pointer, so that an empty array gives a
// null pointer rather than a member access through one.
inline double* flatData(std::vector<Vec3>& v) { return reinterpret_cast<double*>(v.data()); }
inline const double* flatData(const std::vector<Vec3>& v) { return reinterpret_cast<const double*>(v.data()); }
}  // namespace dpm
