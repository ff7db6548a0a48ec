// The solid-body motion functions: positions, velocities and accelerations against their
// formulas and against central differences of the positions; rotations keep a part's shape.

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "motion/MotionFunction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace mps;

namespace {

std::unique_ptr<motion::MotionFunction> motionOf(const std::string& text)
{
    const io::Dictionary d = io::Dictionary::parse(text, "constant/motionProperties",
                                                   "constant/motionProperties");
    return motion::selectMotion(d);
}

void expectNear(const Vector& a, const Vector& b, scalar tolerance, const std::string& what)
{
    EXPECT_LT((a - b).norm(), tolerance) << what << ": " << a.transpose() << " against "
                                         << b.transpose();
}

/// The velocity and acceleration of the point that starts at x0 against central differences
/// of its positions (step h: error h^2).
void expectRatesMatchDifferences(const motion::MotionFunction& f, const Vector& x0, scalar t)
{
    const scalar h = 1e-4;
    const Vector before = f.at(t - h).position(x0), now = f.at(t).position(x0),
                 after = f.at(t + h).position(x0);
    const motion::RigidMotion m = f.at(t);
    expectNear(m.velocity(now), (after - before) / (2 * h), 1e-6, "velocity");
    expectNear(m.acceleration(now), (after - 2 * now + before) / (h * h), 1e-4, "acceleration");
}

} // namespace

TEST(MotionFunction, linearMotionMovesAtItsVelocity)
{
    const auto f = motionOf("solidBodyMotionFunction linearMotion; linearMotionCoeffs { velocity (0.5 -1 0); }");
    const motion::RigidMotion m = f->at(2);
    expectNear(m.position(Vector(1, 1, 0)), Vector(2, -1, 0), 1e-15, "position");
    expectNear(m.velocity(Vector(7, 3, 0)), Vector(0.5, -1, 0), 1e-15, "velocity");
    expectNear(m.acceleration(Vector(7, 3, 0)), Vector::Zero(), 1e-15, "acceleration");
}

TEST(MotionFunction, oscillatingLinearMotionIsASine)
{
    // a piston: 0.1 m at 2 rad/s
    const auto f = motionOf("solidBodyMotionFunction oscillatingLinearMotion;"
                            " oscillatingLinearMotionCoeffs { amplitude (0.1 0 0); omega 2; }");
    const scalar t = 0.7;
    const motion::RigidMotion m = f->at(t);
    expectNear(m.position(Vector::Zero()), Vector(0.1 * std::sin(1.4), 0, 0), 1e-15, "position");
    expectNear(m.velocity(Vector(3, 0, 0)), Vector(0.2 * std::cos(1.4), 0, 0), 1e-15, "velocity");
    expectNear(m.acceleration(Vector(3, 0, 0)), Vector(-0.4 * std::sin(1.4), 0, 0), 1e-15, "acceleration");
    expectRatesMatchDifferences(*f, Vector(1, 2, 0), t);
}

TEST(MotionFunction, rotatingMotionTurnsAboutItsOrigin)
{
    // a quarter turn a second about z through (1 0 0)
    const auto f = motionOf("solidBodyMotionFunction rotatingMotion; rotatingMotionCoeffs"
                            " { origin (1 0 0); axis (0 0 1); omega 1.5707963267948966; }");
    const motion::RigidMotion m = f->at(1);
    const Vector x = m.position(Vector(2, 0, 0));
    expectNear(x, Vector(1, 1, 0), 1e-15, "position");
    expectNear(m.position(Vector(1, 0, 0)), Vector(1, 0, 0), 1e-15, "the origin stays");
    const scalar w = std::numbers::pi / 2;
    expectNear(m.velocity(x), Vector(-w, 0, 0), 1e-15, "velocity: omega x r");
    expectNear(m.acceleration(x), Vector(0, -w * w, 0), 1e-14, "acceleration: centripetal");
    expectRatesMatchDifferences(*f, Vector(0.3, -0.2, 0.5), 0.4);
}

TEST(MotionFunction, oscillatingRotatingMotionRollsAboutItsOrigin)
{
    // a roll of 4 degrees at 1.5 rad/s about the bottom centre of a tank, as a sloshing case
    const auto f = motionOf("solidBodyMotionFunction oscillatingRotatingMotion;"
                            " oscillatingRotatingMotionCoeffs { origin (0.45 0 0);"
                            " amplitude (0 0 4); omega 1.5; }");
    const scalar t = 0.9, angle = 4 * std::numbers::pi / 180 * std::sin(1.5 * t);
    const Vector x = f->at(t).position(Vector(0.45, 0.5, 0));
    expectNear(x, Vector(0.45 - 0.5 * std::sin(angle), 0.5 * std::cos(angle), 0), 1e-15, "position");
    expectRatesMatchDifferences(*f, Vector(0, 0.5, 0), t);
    expectRatesMatchDifferences(*f, Vector(0.9, 0.1, 0), 2.1);
}

TEST(MotionFunction, multiMotionAppliesItsMotionsInOrder)
{
    const auto f = motionOf("solidBodyMotionFunction multiMotion; multiMotionCoeffs {"
                            " roll { solidBodyMotionFunction oscillatingRotatingMotion;"
                            "   oscillatingRotatingMotionCoeffs { origin (0 0 0); amplitude (10 0 20); omega 3; } }"
                            " spin { solidBodyMotionFunction rotatingMotion;"
                            "   rotatingMotionCoeffs { origin (0.2 0.1 0); axis (1 1 1); omega 0.7; } }"
                            " heave { solidBodyMotionFunction oscillatingLinearMotion;"
                            "   oscillatingLinearMotionCoeffs { amplitude (0 0.1 0.05); omega 2; } } }");
    const scalar t = 0.8;
    const Vector x0(0.3, -0.4, 0.2);
    // by hand: each motion applied to the result of the one before
    const auto roll = motionOf("solidBodyMotionFunction oscillatingRotatingMotion;"
                               " oscillatingRotatingMotionCoeffs { origin (0 0 0); amplitude (10 0 20); omega 3; }");
    const auto spin = motionOf("solidBodyMotionFunction rotatingMotion;"
                               " rotatingMotionCoeffs { origin (0.2 0.1 0); axis (1 1 1); omega 0.7; }");
    const Vector byHand = spin->at(t).position(roll->at(t).position(x0)) +
                          Vector(0, 0.1, 0.05) * std::sin(2 * t);
    expectNear(f->at(t).position(x0), byHand, 1e-15, "position");
    expectRatesMatchDifferences(*f, x0, t);
    expectRatesMatchDifferences(*f, Vector(-1, 0.5, 2), 1.7);
}

TEST(MotionFunction, aTurnedPartKeepsItsShapeToRoundOff)
{
    // the wall particles of a 0.9 x 0.5 m tank, turned for a thousand steps
    const auto f = motionOf("solidBodyMotionFunction oscillatingRotatingMotion;"
                            " oscillatingRotatingMotionCoeffs { origin (0.45 0 0); amplitude (0 0 6); omega 4; }");
    std::vector<Vector> walls;
    for (int i = 0; i <= 90; ++i) walls.push_back(Vector(0.01 * i, 0, 0));
    for (int j = 1; j <= 50; ++j)
    {
        walls.push_back(Vector(0, 0.01 * j, 0));
        walls.push_back(Vector(0.9, 0.01 * j, 0));
    }
    scalar worst = 0;
    for (int step = 1; step <= 1000; ++step)
    {
        const motion::RigidMotion m = f->at(0.001 * step);
        for (std::size_t k = 1; k < walls.size(); ++k)
        {
            const scalar d0 = (walls[k] - walls[0]).norm();
            const scalar d = (m.position(walls[k]) - m.position(walls[0])).norm();
            worst = std::max(worst, std::abs(d - d0));
        }
    }
    EXPECT_LT(worst, 1e-15);
}

TEST(MotionFunction, anUnknownWordListsTheValidOnes)
{
    try
    {
        motionOf("\nsolidBodyMotionFunction wobble;\n");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "Unknown solidBodyMotionFunction 'wobble' in dictionary "
                               "\"constant/motionProperties\"\n\nValid solidBodyMotionFunction "
                               "words are :\n5\n(\n    linearMotion\n    multiMotion\n"
                               "    oscillatingLinearMotion\n    oscillatingRotatingMotion\n"
                               "    rotatingMotion\n)\n");
        EXPECT_EQ(e.line(), 2);
    }
}
