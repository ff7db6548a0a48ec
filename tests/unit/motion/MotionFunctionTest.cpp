// The solid-body motion functions: positions, velocities and accelerations against their
// formulas and against central differences of the positions; rotations keep a part's shape.

#include "core/Error.hpp"
#include "io/Dictionary.hpp"
#include "motion/MotionFunction.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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
                               "words are :\n6\n(\n    linearMotion\n    multiMotion\n"
                               "    oscillatingLinearMotion\n    oscillatingRotatingMotion\n"
                               "    rotatingMotion\n    tabulated6DoFMotion\n)\n");
        EXPECT_EQ(e.line(), 2);
    }
}

namespace {

namespace fs = std::filesystem;

/// A case directory holding constant/<file> with text; returns the dictionary path to parse as.
fs::path tableCase(const std::string& name, const std::string& file, const std::string& text)
{
    const fs::path dir = fs::path(MPS_TEST_TMP) / "motion" / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "constant");
    std::ofstream(dir / "constant" / file) << text;
    return dir / "constant" / "motionProperties";
}

std::unique_ptr<motion::MotionFunction> tabulated(const fs::path& dict, const std::string& coeffs)
{
    const io::Dictionary d = io::Dictionary::parse(
        "solidBodyMotionFunction tabulated6DoFMotion;\ntabulated6DoFMotionCoeffs\n{\n" + coeffs + "\n}\n",
        dict.string(), "constant/motionProperties");
    return motion::selectMotion(d);
}

/// Rows t = 0, 0.1, ..., 1 of OpenFOAM's format with dx = 0.5 t^2 and the angles given.
std::string openFOAMTable(scalar rx, scalar ry, scalar rz)
{
    std::ostringstream s;
    s << "// t ((dx dy dz) (rx ry rz))\n11\n(\n";
    for (int k = 0; k <= 10; ++k)
    {
        const scalar t = 0.1 * k;
        s << "(" << t << " ((" << 0.5 * t * t << " 0 0) (" << rx * t << " " << ry * t * t << " "
          << rz * t << ")))\n";
    }
    s << ")\n";
    return s.str();
}

} // namespace

TEST(TabulatedMotion, aQuadraticTableGivesItsPositionVelocityAndAccelerationBetweenRows)
{
    // between rows not at the ends the central-difference slopes are the quadratic's: the
    // cubic through the rows is the quadratic itself
    const auto f = tabulated(tableCase("quadratic", "motion.dat", openFOAMTable(0, 0, 0)),
                             "CofG (0 0 0); timeDataFileName \"constant/motion.dat\";");
    const motion::RigidMotion m = f->at(0.45);
    const Vector x = m.position(Vector(1, 2, 0));
    expectNear(x, Vector(1 + 0.5 * 0.45 * 0.45, 2, 0), 1e-14, "position");
    expectNear(m.velocity(x), Vector(0.45, 0, 0), 1e-12, "velocity");
    expectNear(m.acceleration(x), Vector(1, 0, 0), 1e-10, "acceleration");
    // at a row, the row
    expectNear(f->at(0.3).position(Vector::Zero()), Vector(0.045, 0, 0), 1e-15, "a row");
}

TEST(TabulatedMotion, anglesTurnAboutCofGInTheOrderXYZWithTheirRates)
{
    // rz = 10 t degrees about CofG (0.45 0 0): by hand
    const auto roll = tabulated(tableCase("roll", "motion.dat", openFOAMTable(0, 0, 10)),
                                "CofG (0.45 0 0); timeDataFileName \"constant/motion.dat\";");
    const scalar t = 0.55, angle = 10 * t * std::numbers::pi / 180, dx = 0.5 * t * t;
    const Vector x = roll->at(t).position(Vector(0.45, 0.5, 0));
    expectNear(x, Vector(0.45 - 0.5 * std::sin(angle) + dx, 0.5 * std::cos(angle), 0), 1e-14, "position");
    // three angles together: the rates against central differences of the positions
    const auto tumble = tabulated(tableCase("tumble", "motion.dat", openFOAMTable(30, 20, -40)),
                                  "CofG (0.1 0.2 0.3); timeDataFileName \"constant/motion.dat\";");
    // at the row t = 0.5: R = Rx(15) Ry(5) Rz(-20) degrees, then dx = 0.125
    const scalar deg = std::numbers::pi / 180;
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(15 * deg, Vector::UnitX()) *
                               Eigen::AngleAxisd(5 * deg, Vector::UnitY()) *
                               Eigen::AngleAxisd(-20 * deg, Vector::UnitZ()))
                                  .toRotationMatrix();
    const Vector cofg(0.1, 0.2, 0.3), x0(1, -0.5, 0.7);
    expectNear(tumble->at(0.5).position(x0), cofg + R * (x0 - cofg) + Vector(0.125, 0, 0), 1e-14,
               "R = Rx Ry Rz");
    expectRatesMatchDifferences(*tumble, Vector(1, -0.5, 0.7), 0.47);
    expectRatesMatchDifferences(*tumble, Vector(-0.3, 0.4, 0.2), 0.72);
}

TEST(TabulatedMotion, aCsvTableReadsTheColumnsItIsGiven)
{
    // as the SPHERIC test 10 roll record: t_s,angle_deg
    const fs::path dict = tableCase("csv", "roll.csv",
                                    "# roll angle\nt_s,angle_deg\n0,0\n0.5,2\n1,3\n1.5,3.5\n");
    const auto f = tabulated(dict, "CofG (0.45 0 0); timeDataFileName \"constant/roll.csv\";"
                                   " csvColumns { t 0; rz 1; }");
    const scalar angle = 3 * std::numbers::pi / 180;
    expectNear(f->at(1).position(Vector(0.45, 0.5, 0)),
               Vector(0.45 - 0.5 * std::sin(angle), 0.5 * std::cos(angle), 0), 1e-15, "a row");
}

TEST(TabulatedMotion, outsideItsTimesItStopsClampsOrRepeatsAsToldTo)
{
    const fs::path dict = tableCase("bounds", "motion.dat", openFOAMTable(0, 0, 0));
    const std::string file = "CofG (0 0 0); timeDataFileName \"constant/motion.dat\";";
    try
    {
        tabulated(dict, file)->at(1.25);
        FAIL() << "no error";
    }
    catch (const FatalError& e)
    {
        EXPECT_STREQ(e.what(), "time 1.25 is outside the motion table constant/motion.dat (0 to 1 s); "
                               "set outOfBounds clamp or repeat, or extend the table");
    }
    const motion::RigidMotion clamped = tabulated(dict, file + " outOfBounds clamp;")->at(1.25);
    expectNear(clamped.position(Vector::Zero()), Vector(0.5, 0, 0), 1e-15, "clamped to the last row");
    expectNear(clamped.velocity(Vector::Zero()), Vector::Zero(), 1e-15, "clamped: at rest");
    const auto repeat = tabulated(dict, file + " outOfBounds repeat;");
    expectNear(repeat->at(1.3).position(Vector::Zero()), repeat->at(0.3).position(Vector::Zero()), 1e-14,
               "repeated with the table's period");
}

TEST(TabulatedMotion, aBadTableIsOneClearError)
{
    struct Case
    {
        std::string file, text, coeffs, message;
        int line;
    };
    const std::vector<Case> cases{
        {"back.dat", "3\n(\n(0 ((0 0 0) (0 0 0)))\n(0.5 ((0 0 0) (0 0 0)))\n(0.4 ((0 0 0) (0 0 0)))\n)\n", "",
         "motion table constant/back.dat: time 0.4 (line 5) is not after 0.5 (line 4)", 5},
        {"short.csv", "t,x\n0,0\n1\n", " csvColumns { t 0; dx 1; }",
         "motion table constant/short.csv: line 3 has 1 column(s); csvColumns asks for column 1", 3},
        {"bracket.dat", "2\n(\n(0 ((0 0 0) (0 0 0)))\n(1 ((0 0) (0 0 0)))\n)\n", "",
         "motion table constant/bracket.dat: expected a number, found punctuation ')'", 4},
    };
    for (const Case& c : cases)
    {
        const fs::path dict = tableCase("bad", c.file, c.text);
        try
        {
            tabulated(dict, "CofG (0 0 0); timeDataFileName \"constant/" + c.file + "\";" + c.coeffs);
            ADD_FAILURE() << c.file << ": no error";
        }
        catch (const FatalIOError& e)
        {
            EXPECT_EQ(e.message(), c.message);
            EXPECT_EQ(e.line(), c.line) << c.file;
        }
    }
}
