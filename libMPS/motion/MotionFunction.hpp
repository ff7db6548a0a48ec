#pragma once
// Prescribed rigid motions of a moving part, after OpenFOAM's solidBodyMotionFunctions: chosen by
// solidBodyMotionFunction <word>; with the coefficients in <word>Coeffs { }, from the table
// motionFunctions(). Each returns the part's RigidMotion at a time t (t = 0: the particles as
// createParticles drew them):
//     linearMotion               velocity U:           d = U t
//     rotatingMotion             origin, axis, omega:  a turn of omega t [rad] about the axis
//     oscillatingLinearMotion    amplitude A, omega:   d = A sin(omega t)
//     oscillatingRotatingMotion  origin, amplitude (degrees), omega: a turn of
//                                |amplitude| sin(omega t) about amplitude's direction
//     multiMotion                the motions of its sub-dictionaries, each applied after the
//                                one before (OpenFOAM's multiMotion)
//     tabulated6DoFMotion        CofG, timeDataFileName, outOfBounds: displacement and angles
//                                from a table (OpenFOAM's format or CSV; Tabulated6DoFMotion.cpp)
// Angles in 2-D turn about the normal of the case's plane, the z axis.

#include "io/SelectionTable.hpp"
#include "motion/RigidMotion.hpp"

#include <memory>

namespace mps::motion {

class MotionFunction
{
public:
    virtual ~MotionFunction() = default;
    virtual RigidMotion at(scalar t) const = 0;
};

/// By the word of solidBodyMotionFunction; constructed from the part's dictionary.
using MotionFunctionTable = io::SelectionTable<MotionFunction>;
MotionFunctionTable& motionFunctions();

/// The motion function of a part's dictionary (its solidBodyMotionFunction entry).
std::unique_ptr<MotionFunction> selectMotion(const io::Dictionary& dict);

} // namespace mps::motion
