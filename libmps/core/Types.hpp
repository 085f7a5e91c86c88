// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
//- Scalar and vector types used throughout libmps. Positions and velocities are stored as 3D
//  vectors in 2D cases too (z = 0); the dimension d enters the operators' coefficients and the
//  neighbour search.
#include <Eigen/Core>
#include <cstdint>

namespace mps
{
using Scalar = double;
using Vector = Eigen::Vector3d;
using Label = std::int64_t;
} // namespace mps
