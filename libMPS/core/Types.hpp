#pragma once
// Scalar, label and vector types shared by every module.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace mps {

using scalar = double;
using label = std::int64_t;
/// Positions and velocities are 3-vectors; in 2-D cases z is 0.
using Vector = Eigen::Vector3d;
using word = std::string;

using scalarField = std::vector<scalar>;
using labelField = std::vector<label>;
using vectorField = std::vector<Vector>;

} // namespace mps
