#pragma once
// Springs and dampers on a floating body, after OpenFOAM's sixDoFRigidBodyMotionRestraints: in
// the body's sixDoFRigidBodyMotionCoeffs,
//
//     restraints
//     {
//         mooring { sixDoFRigidBodyMotionRestraint linearSpring; anchor (..); refAttachmentPt (..);
//                   stiffness 50; damping 2; restLength 0.3; }
//     }
//
// one word each, from the table restraints():
//     linearSpring            anchor, refAttachmentPt (the body's point at t = 0), stiffness k,
//                             damping c, restLength l0: along e from the anchor to the point,
//                             F = -(k (|d| - l0) + c v.e) e at the point
//     linearDamper            coeff c: F = -c v at the centre of mass
//     sphericalAngularSpring  stiffness k, damping c, referenceOrientation (R_ref, default the
//                             orientation at t = 0): tau = -k theta - c omega, theta the
//                             rotation vector of R R_ref^T
//     angularDamper           coeff c: tau = -c omega
// Units per metre of depth in 2-D. They act with the contacts, in the substeps of a step
// (bodies/Bodies.hpp), as the fast forces of the body.

#include "bodies/RigidBody.hpp"
#include "io/SelectionTable.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace mps::bodies {

class Restraint
{
public:
    virtual ~Restraint() = default;
    /// Add its force and its moment about the centre of mass on the body as it is now.
    virtual void restrain(const RigidBody& body, Vector& force, Vector& moment) const = 0;
    /// The fastest rate it brings [1/s]: a spring's sqrt(k/m), a damper's c/m (with the
    /// body's turningInertia for a turning one); the substeps resolve it.
    virtual scalar rate(const RigidBody& body) const = 0;
};

using RestraintTable = io::SelectionTable<Restraint>;
RestraintTable& restraints();

/// The restraints of coeffs' optional restraints { } dictionary.
std::vector<std::unique_ptr<Restraint>> readRestraints(const io::Dictionary& coeffs);

/// A non-negative coefficient of a restraint (default when absent, if given).
scalar readCoefficient(const io::Dictionary& dict, const std::string& keyword,
                       std::optional<scalar> fallback = std::nullopt);

} // namespace mps::bodies
