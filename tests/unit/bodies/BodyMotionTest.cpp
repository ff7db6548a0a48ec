// A floating body's motion without water (bodies/Bodies.hpp): its constraints, restraints and
// contacts against their analytic motions. Each step is a push with no fluid load (gravity
// alone) and the bodies' advance, as mpsFoam does with the fluid's load.

#include "bodies/Bodies.hpp"
#include "bodies/FloatingBody.hpp"
#include "core/Error.hpp"
#include "kernel/KernelSetup.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace mps;

namespace {

constexpr scalar L0 = 0.01, pi = std::numbers::pi;

/// The lattice sites (m + 1/2) L0 of [x0, x0 + a] x [y0, y0 + b] (x [z0, z0 + c] in 3-D).
vectorField block(const Vector& origin, scalar a, scalar b, scalar c = 0)
{
    vectorField points;
    const long nz = c > 0 ? std::lround(c / L0) : 1;
    for (long k = 0; k < nz; ++k)
        for (long j = 0; j < std::lround(b / L0); ++j)
            for (long i = 0; i < std::lround(a / L0); ++i)
                points.push_back(origin + Vector((i + 0.5) * L0, (j + 0.5) * L0, c > 0 ? (k + 0.5) * L0 : 0.0));
    return points;
}

struct World
{
    int dimension;
    Vector g;
    kernel::Kernel kernel;
    std::vector<std::unique_ptr<bodies::FloatingBody>> list;
    bodies::Bodies bodies{L0};
    scalar t = 0;

    World(int d, const Vector& gravity)
        : dimension(d), g(gravity),
          kernel(kernel::readKernel(io::Dictionary::parse("kernel koshizukaOka;", "mpsSchemes",
                                                          "system/mpsSchemes"),
                                    L0, d))
    {
    }

    bodies::FloatingBody& add(const std::string& coeffs, const vectorField& x0)
    {
        const io::Dictionary dict =
            io::Dictionary::parse(coeffs, "constant/motionProperties", "sixDoFRigidBodyMotionCoeffs");
        list.push_back(std::make_unique<bodies::FloatingBody>(dict, "body", x0, kernel, 1000.0,
                                                              1e-6, g));
        bodies.add(*list.back());
        return *list.back();
    }
    void floor(const vectorField& particles)
    {
        bodies.addObstacle(bodies::ContactSurface(particles, L0, dimension), nullptr);
    }
    void step(scalar dt)
    {
        for (auto& body : list) body->push(boundaries::WallLoad{}, dt);
        bodies.advance(t, dt);
        t += dt;
    }
};

/// Times of the upward zero crossings of f(t) sampled every dt (linear between samples).
struct Crossings
{
    scalar last = 0;
    bool first = true;
    std::vector<scalar> times;
    void add(scalar t, scalar value, scalar dt)
    {
        if (!first && last < 0 && value >= 0) times.push_back(t - dt * value / (value - last));
        last = value;
        first = false;
    }
    scalar period() const { return (times.back() - times.front()) / static_cast<scalar>(times.size() - 1); }
};

} // namespace

TEST(Constraints, aLineHoldsTheCentreOfMassOnIt)
{
    // a 3-D box pushed obliquely moves along the line only, at F.d/m: a leapfrog whose first
    // step took no load (FloatingBody.hpp), x_N = a dt^2 N (N + 1)/2 after N steps more
    World w(3, Vector(1, 2, 3));
    bodies::FloatingBody& body = w.add(
        "rho 500; constraints { heave { sixDoFRigidBodyMotionConstraint line; direction (0 2 0); } }",
        block(Vector::Zero(), 0.1, 0.1, 0.1));
    const Vector c0 = body.body().centreOfMass();
    w.step(0.01); // the first step waits for a load
    for (int k = 0; k < 100; ++k) w.step(0.01);
    const Vector d = body.body().centreOfMass() - c0;
    const scalar leapfrog = 0.01 * 0.01 * 100 * 101 / 2.0;
    EXPECT_NEAR(d.y(), 2 * leapfrog, 1e-12);
    EXPECT_EQ(d.x(), 0);
    EXPECT_EQ(d.z(), 0);
}

TEST(Constraints, aPlaneHoldsTheCentreOfMassInIt)
{
    World w(3, Vector(1, 2, 3));
    bodies::FloatingBody& body = w.add(
        "rho 500; constraints { c { sixDoFRigidBodyMotionConstraint plane; normal (0 0 1); } }",
        block(Vector::Zero(), 0.1, 0.1, 0.1));
    const Vector c0 = body.body().centreOfMass();
    w.step(0.01);
    for (int k = 0; k < 100; ++k) w.step(0.01);
    const Vector d = body.body().centreOfMass() - c0;
    const scalar leapfrog = 0.01 * 0.01 * 100 * 101 / 2.0;
    EXPECT_NEAR(d.x(), leapfrog, 1e-12);
    EXPECT_NEAR(d.y(), 2 * leapfrog, 1e-12);
    EXPECT_EQ(d.z(), 0);
}

TEST(Constraints, anAxisTurnsTheBodyAboutItOnlyWithItsMomentAboutIt)
{
    // a 3-D box 0.2 x 0.1 x 0.1 m with a moment off the axis: it turns about a = (1 1 0)/sqrt 2
    // at (a.tau) t / I_a, I_a = a^T I a
    World w(3, Vector::Zero());
    bodies::FloatingBody& body = w.add(
        "rho 500; constraints { c { sixDoFRigidBodyMotionConstraint axis; axis (1 1 0); } }",
        block(Vector::Zero(), 0.2, 0.1, 0.1));
    bodies::RigidBody& rigid = body.body();
    const Vector a = Vector(1, 1, 0).normalized(), tau(0.3, 0.1, 0.5);
    const scalar Ia = a.dot(bodies::massProperties(block(Vector::Zero(), 0.2, 0.1, 0.1),
                                                    500 * L0 * L0 * L0, L0, 3)
                                .inertia *
                            a);
    const scalar dt = 0.001;
    rigid.kick(Vector::Zero(), tau, dt); // L_a = dt/2 a.tau
    rigid.kick(Vector::Zero(), Vector::Zero(), dt);
    EXPECT_LT((rigid.angularVelocity() - 0.5 * dt * a.dot(tau) / Ia * a).norm(), 1e-15);
    for (int k = 0; k < 1000; ++k) rigid.drift(dt);
    const Eigen::AngleAxisd turn(rigid.rotation());
    EXPECT_NEAR(turn.angle(), 0.5 * dt * a.dot(tau) / Ia * 1.0, 1e-12);
    EXPECT_LT((turn.axis() - a).norm(), 1e-9);
}

TEST(Constraints, anOrientationConstraintKeepsTheBodyFromTurning)
{
    World w(2, Vector::Zero());
    bodies::FloatingBody& body = w.add(
        "rho 500; constraints { c { sixDoFRigidBodyMotionConstraint orientation; } }",
        block(Vector::Zero(), 0.2, 0.1));
    body.body().kick(Vector(1, 0, 0), Vector(0, 0, 5), 0.01);
    for (int k = 0; k < 100; ++k) body.body().drift(0.01);
    EXPECT_EQ((body.body().rotation() - Eigen::Matrix3d::Identity()).norm(), 0);
    EXPECT_GT(body.body().velocity().x(), 0);
}

TEST(Constraints, aConstraintThatContradictsTheCasesDimensionIsAnError)
{
    World w(2, Vector::Zero());
    try
    {
        w.add("rho 500;\nconstraints { c { sixDoFRigidBodyMotionConstraint axis;\naxis (1 0 0); } }",
              block(Vector::Zero(), 0.2, 0.1));
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_NE(std::string(e.what()).find(
                      "axis (1 0 0) contradicts the case's dimension: a 2-D body moves in the "
                      "x-y plane and turns about z, so axis must be the z axis"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
    EXPECT_THROW(w.add("rho 500; constraints { c { sixDoFRigidBodyMotionConstraint line; "
                       "direction (0 1 1); } }",
                       block(Vector::Zero(), 0.2, 0.1)),
                 FatalIOError);
}

TEST(Restraints, aSpringAndMassOscillateWithTheirPeriodWithinOnePercent)
{
    // 2-D: m = 5 kg/m, k = 500 N/m/m: T = 2 pi sqrt(m/k) = 0.6283 s; stretched by 1 cm
    World w(2, Vector::Zero());
    bodies::FloatingBody& body = w.add(
        "rho 500; restraints { s { sixDoFRigidBodyMotionRestraint linearSpring; anchor (0.36 0.05 0); "
        "refAttachmentPt (0.05 0.05 0); stiffness 500; damping 0; restLength 0.3; } }",
        block(Vector::Zero(), 0.1, 0.1));
    const scalar m = body.body().mass(), T = 2 * pi * std::sqrt(m / 500.0), dt = 0.04;
    Crossings x;
    for (int k = 0; k < 250; ++k)
    {
        w.step(dt);
        x.add(w.t, body.body().centreOfMass().x() - 0.06, dt);
    }
    ASSERT_GE(x.times.size(), 10u);
    std::cout << "spring-mass period " << x.period() << " s (" << T << " s)" << std::endl;
    EXPECT_NEAR(x.period() / T, 1, 0.01);
    EXPECT_EQ(w.bodies.substeps(), 2); // dt sqrt(k/m) = 0.4: the spring in two substeps
}

TEST(Restraints, anAngularSpringTurnsTheBodyWithItsPeriodWithinOnePercent)
{
    World w(2, Vector::Zero());
    bodies::FloatingBody& body = w.add(
        "rho 500; restraints { s { sixDoFRigidBodyMotionRestraint sphericalAngularSpring; "
        "stiffness 2; damping 0; } }",
        block(Vector::Zero(), 0.2, 0.1));
    const scalar I = body.body().turningInertia(), T = 2 * pi * std::sqrt(I / 2.0), dt = 0.002;
    body.body().kick(Vector::Zero(), Vector(0, 0, 0.1), dt);
    Crossings angle;
    for (int k = 0; k < 3000; ++k)
    {
        w.step(dt);
        angle.add(w.t, body.body().angularVelocity().z(), dt);
    }
    ASSERT_GE(angle.times.size(), 5u);
    std::cout << "angular spring period " << angle.period() << " s (" << T << " s)" << std::endl;
    EXPECT_NEAR(angle.period() / T, 1, 0.01);
}

TEST(Restraints, aLinearDamperSlowsTheBodyExponentially)
{
    World w(2, Vector::Zero());
    bodies::FloatingBody& body = w.add(
        "rho 500; restraints { d { sixDoFRigidBodyMotionRestraint linearDamper; coeff 10; } }",
        block(Vector::Zero(), 0.1, 0.1));
    const scalar m = body.body().mass(), dt = 0.001;
    body.body().kick(Vector(2 * m / dt, 0, 0), Vector::Zero(), dt); // v = 1 m/s
    for (int k = 0; k < 500; ++k) w.step(dt);
    EXPECT_NEAR(body.body().velocity().x() / std::exp(-10 / m * 0.5), 1, 0.01);
}

TEST(Contact, aCubeDroppedOnAFloorComesToRestWithoutSinkingIntoIt)
{
    // 3-D: a 0.1 m cube of 500 kg/m^3 let go 5 cm above a floor of three particle layers;
    // at rest its bottom face on the floor's, overlapping by less than 1 % of L0
    World w(3, Vector(0, 0, -9.81));
    vectorField floor = block(Vector(-0.1, -0.1, -0.03), 0.3, 0.3, 0.03);
    w.floor(floor);
    bodies::FloatingBody& body = w.add("rho 500; contact { restitution 0.5; friction 0.3; }",
                                       block(Vector(0, 0, 0.05), 0.1, 0.1, 0.1));
    // (its velocity at the steps' ends jitters by g dt: gravity's kick of each step, taken back
    // by the contact within the step)
    scalar low = 1, high = -1;
    for (int k = 0; k < 1500; ++k)
    {
        w.step(0.001);
        if (k < 1300) continue;
        low = std::min(low, body.body().centreOfMass().z());
        high = std::max(high, body.body().centreOfMass().z());
    }
    const scalar sunk = 0.05 - body.body().centreOfMass().z();
    std::cout << "a cube at rest on a floor overlaps it by " << sunk / L0 << " L0, moving "
              << (high - low) / L0 << " L0 over 0.2 s" << std::endl;
    EXPECT_GT(sunk, 0);
    EXPECT_LT(sunk, 0.01 * L0);
    EXPECT_LT(high - low, 0.001 * L0); // at rest over the last 0.2 s
    EXPECT_LT(Eigen::AngleAxisd(body.body().rotation()).angle(), 1e-6);
}

TEST(Contact, aBoxPushedOnAFloorStopsAtTheDistanceOfCoulombFriction)
{
    // 2-D: a 0.1 m box at rest on the floor set sliding at 1 m/s: it stops after
    // v0^2 / (2 mu g) = 0.1699 m with mu = 0.3
    World w(2, Vector(0, -9.81, 0));
    w.floor(block(Vector(-0.5, -0.03, 0), 1.5, 0.03));
    bodies::FloatingBody& body = w.add("rho 500; contact { restitution 0.5; friction 0.3; }",
                                       block(Vector::Zero(), 0.1, 0.1));
    const scalar dt = 0.001, m = body.body().mass();
    w.step(dt); // the first step takes no kick
    for (int k = 0; k < 200; ++k) w.step(dt); // settled on the floor
    const scalar x0 = body.body().centreOfMass().x();
    body.body().kick(Vector(2 * m / dt, 0, 0), Vector::Zero(), dt);
    for (int k = 0; k < 1000; ++k) w.step(dt);
    const scalar travelled = body.body().centreOfMass().x() - x0;
    std::cout << "a box sliding at 1 m/s with mu 0.3 stops after " << travelled << " m ("
              << 1.0 / (2 * 0.3 * 9.81) << " m by Coulomb)" << std::endl;
    EXPECT_NEAR(travelled / (1.0 / (2 * 0.3 * 9.81)), 1, 0.03);
    EXPECT_LT(std::abs(body.body().velocity().x()), 1e-3);
    EXPECT_LT(std::abs(std::atan2(body.body().rotation()(1, 0), body.body().rotation()(0, 0))), 0.01);
}

TEST(Contact, aBoxBouncesOffAFloorWithItsRestitution)
{
    // 2-D, no friction: dropped from 0.1 m it leaves the floor at e sqrt(2 g h)
    for (const scalar e : {0.5, 0.8})
    {
        World w(2, Vector(0, -9.81, 0));
        w.floor(block(Vector(-0.5, -0.03, 0), 1.1, 0.03));
        bodies::FloatingBody& body =
            w.add("rho 500; contact { restitution " + std::to_string(e) + "; friction 0; }",
                  block(Vector(0, 0.1, 0), 0.1, 0.1));
        scalar impact = 0, rebound = 0;
        for (int k = 0; k < 300; ++k)
        {
            w.step(0.0005);
            const scalar v = body.body().velocity().y();
            impact = std::min(impact, v);
            if (impact < -1) rebound = std::max(rebound, v);
        }
        EXPECT_NEAR(-impact / std::sqrt(2 * 9.81 * 0.1), 1, 0.01);
        std::cout << "restitution of a box bouncing off a floor: " << rebound / -impact << " ("
                  << e << " given)" << std::endl;
        EXPECT_NEAR(rebound / -impact, e, 0.02);
    }
}

TEST(Contact, twoBodiesPushEachOtherApartAndKeepTheirMomentum)
{
    // 2-D, no gravity, no friction: a box meets the face of a taller one head on; the
    // momentum of the pair is kept through the contact, and they part at e of their closing
    // speed
    World w(2, Vector::Zero());
    bodies::FloatingBody& a = w.add("rho 500; contact { restitution 0.8; friction 0; }",
                                    block(Vector(0, 0, 0), 0.1, 0.1));
    bodies::FloatingBody& b = w.add("rho 1000; contact { restitution 0.8; friction 0; }",
                                    block(Vector(0.15, -0.1, 0), 0.1, 0.3));
    const scalar dt = 0.0005;
    a.body().kick(Vector(2 * a.body().mass() / dt, 0, 0), Vector::Zero(), dt);   // 1 m/s
    b.body().kick(Vector(-2 * b.body().mass() / dt * 0.5, 0, 0), Vector::Zero(), dt); // -0.5
    const Vector p0 = a.body().mass() * a.body().velocity() + b.body().mass() * b.body().velocity();
    for (int k = 0; k < 400; ++k) w.step(dt);
    const Vector p = a.body().mass() * a.body().velocity() + b.body().mass() * b.body().velocity();
    EXPECT_LT((p - p0).norm(), 1e-12 * p0.norm() + 1e-12);
    const scalar e = (b.body().velocity().x() - a.body().velocity().x()) / 1.5;
    std::cout << "restitution of two bodies meeting: " << e << " (0.8 given)" << std::endl;
    EXPECT_NEAR(e, 0.8, 0.02);
}

TEST(Contact, twoBodiesMeetingOffCentreKeepTheirMomentumAndAngularMomentum)
{
    // with friction, half a box off centre: they turn each other
    World w(2, Vector::Zero());
    bodies::FloatingBody& a = w.add("rho 500; contact { restitution 0.5; friction 0.3; }",
                                    block(Vector(0, 0, 0), 0.1, 0.1));
    bodies::FloatingBody& b = w.add("rho 1000; contact { restitution 0.5; friction 0.3; }",
                                    block(Vector(0.15, 0.05, 0), 0.1, 0.1));
    const scalar dt = 0.0005;
    a.body().kick(Vector(2 * a.body().mass() / dt, 0, 0), Vector::Zero(), dt);
    auto momenta = [&] {
        const Vector p = a.body().mass() * a.body().velocity() + b.body().mass() * b.body().velocity();
        // about the origin: each body's own spin and its centre's motion
        const Vector L = a.body().angularMomentum() + b.body().angularMomentum() +
                         a.body().mass() * a.body().centreOfMass().cross(a.body().velocity()) +
                         b.body().mass() * b.body().centreOfMass().cross(b.body().velocity());
        return std::pair{p, L};
    };
    const auto [p0, L0] = momenta();
    for (int k = 0; k < 400; ++k) w.step(dt);
    const auto [p, L] = momenta();
    EXPECT_LT((p - p0).norm(), 1e-12 * p0.norm());
    EXPECT_LT((L - L0).norm(), 1e-9 * p0.norm() * 0.1);
    EXPECT_GT(std::abs(b.body().angularVelocity().z()), 0.1); // they did turn each other
}

TEST(Contact, threeCubesStackedOnAFloorStayStacked)
{
    // 3-D: three 0.1 m cubes of 800 kg/m^3 stacked touching (faces a spacing apart) on a
    // floor: after 0.5 s each is where it started to 1 % of L0, untilted
    World w(3, Vector(0, 0, -9.81));
    w.floor(block(Vector(-0.1, -0.1, -0.03), 0.3, 0.3, 0.03));
    std::vector<bodies::FloatingBody*> stack;
    for (int k = 0; k < 3; ++k)
        stack.push_back(&w.add("rho 800; contact { restitution 0.6; friction 0.15; }",
                               block(Vector(0, 0, 0.1 * k), 0.1, 0.1, 0.1)));
    for (int k = 0; k < 500; ++k) w.step(0.001);
    for (int k = 0; k < 3; ++k)
    {
        const bodies::RigidBody& cube = stack[k]->body();
        const scalar moved = (cube.centreOfMass() - Vector(0.05, 0.05, 0.05 + 0.1 * k)).norm();
        std::cout << "cube " << k << " of the stack moved " << moved / L0 << " L0" << std::endl;
        EXPECT_LT(moved, 0.01 * L0) << "cube " << k;
        EXPECT_LT(Eigen::AngleAxisd(cube.rotation()).angle(), 1e-6) << "cube " << k;
    }
}
