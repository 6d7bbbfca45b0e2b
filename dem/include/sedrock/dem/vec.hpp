// Vector type of the DEM library: 3-vectors everywhere (2D runs keep z = 0 and rotate about z).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sedrock::dem {
using Vec3 = Eigen::Vector3d;
}  // namespace sedrock::dem
