#pragma once
// A region's transform { scale s; rotate ((axis) angle); translate (x y z); }: the same words
// in every region type, applied in that order, x' = R (s x) + t, with R the rotation by
// angle degrees about axis (right-handed) through the origin. Every entry is optional.

#include "io/Dictionary.hpp"

#include <Eigen/Geometry>

namespace mps::generation {

class Transform
{
public:
    /// The identity.
    Transform() = default;
    /// Read the region's transform sub-dictionary, the identity when there is none.
    explicit Transform(const io::Dictionary& region);

    Vector operator()(const Vector& x) const { return rotation_ * (scale_ * x) + translation_; }
    /// A length, scaled.
    scalar length(scalar l) const { return scale_ * l; }
    bool rotates() const { return rotates_; }

private:
    scalar scale_ = 1;
    Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
    Vector translation_ = Vector::Zero();
    bool rotates_ = false;
};

} // namespace mps::generation
