#pragma once
// The vector types every layer shares, declared once.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dsem {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

}  // namespace dsem
