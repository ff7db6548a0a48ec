#pragma once
// What holds a floating body's motion, after OpenFOAM's sixDoFRigidBodyMotionConstraints: in the
// body's sixDoFRigidBodyMotionCoeffs,
//
//     constraints
//     {
//         heaveOnly { sixDoFRigidBodyMotionConstraint line; direction (0 1 0); }
//         noTurn    { sixDoFRigidBodyMotionConstraint orientation; }
//     }
//
// one word each, from the table constraints():
//     line         direction d:  the centre of mass moves along d only
//     plane        normal n:     the centre of mass moves in the plane normal to n only
//     point                      the centre of mass stays where it is
//     axis         axis a:       the body turns about a (through its centre of mass) only
//     orientation                the body does not turn
// The line and the plane pass through the centre of mass; an OpenFOAM centreOfRotation, if
// given, must lie on them. A 2-D case is itself held to the x-y plane and turns about z
// (Freedom::planar); a constraint that contradicts it is an error. Each constraint names the
// directions it takes from the body (RigidBody.hpp: the projector onto the translations left,
// and none, one or every axis to turn about).

#include "bodies/RigidBody.hpp"
#include "io/SelectionTable.hpp"

#include <vector>

namespace mps::bodies {

class Constraint
{
public:
    virtual ~Constraint() = default;
    /// The translations it forbids (directions spanning them).
    virtual std::vector<Vector> fixedTranslations() const { return {}; }
    /// The rotations it forbids (axes spanning them).
    virtual std::vector<Vector> fixedRotations() const { return {}; }
};

/// By the word of sixDoFRigidBodyMotionConstraint; constructed from its dictionary with the
/// body's centre of mass and the case's dimension.
using ConstraintTable = io::SelectionTable<Constraint, const Vector&, int>;
ConstraintTable& constraints();

/// Two unit vectors normal to the unit vector a (with a, an orthonormal basis).
std::vector<Vector> normalsTo(const Vector& a);

/// The unit vector of the dictionary's keyword (an error at its line if it is zero), checked
/// against a 2-D case: in the x-y plane (inPlane) or along z.
Vector readDirection(const io::Dictionary& dict, const std::string& keyword, int dimension,
                     bool inPlane);

/// What the constraints of coeffs (its optional constraints { } dictionary) leave a body whose
/// centre of mass is at centre, in a case of dimension.
Freedom readFreedom(const io::Dictionary& coeffs, const Vector& centre, int dimension);

} // namespace mps::bodies
