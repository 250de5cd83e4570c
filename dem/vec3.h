#pragma once
// Small fixed-size linear algebra used throughout the DEM engine.
#include <Eigen/Core>
#include <Eigen/Geometry> // cross products

namespace fe2dem::dem
{
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
} // namespace fe2dem::dem
