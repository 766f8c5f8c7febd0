#pragma once
// Fixed-size Eigen aliases shared by every layer.
#include <Eigen/Core>

namespace smcv::core {
using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;
using Vec4 = Eigen::Vector4d;
}  // namespace smcv::core
