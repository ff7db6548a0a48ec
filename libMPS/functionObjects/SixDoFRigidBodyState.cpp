#include "functionObjects/SixDoFRigidBodyState.hpp"

#include "functionObjects/Probes.hpp"
#include "motion/MovingWalls.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>

namespace mps::functionObjects {

namespace {

const bool added = functionObjects().add<SixDoFRigidBodyState>("sixDoFRigidBodyState");

/// roll, pitch, yaw [deg] of R = Rz(yaw) Ry(pitch) Rx(roll).
Vector rollPitchYaw(const Eigen::Matrix3d& R)
{
    const scalar degrees = 180 / std::numbers::pi;
    const Vector angles(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                        std::atan2(R(1, 0), R(0, 0)));
    return angles * degrees + Vector::Zero(); // + 0: no -0 in the file
}

const bodies::FloatingBody* find(const motion::MovingWalls& walls, const word& name)
{
    for (const bodies::FloatingBody* body : walls.floatingBodies())
        if (body->name() == name) return body;
    return nullptr;
}

} // namespace

SixDoFRigidBodyState::SixDoFRigidBodyState(const io::Dictionary& dict, const word& name,
                                           const RunInfo& run)
    : FunctionObject(dict, name, run)
{
    dict.checkKeywords({"type", "writeControl", "writeInterval", "bodies"});
    if (!run.movingWalls || !run.movingWalls->hasBodies())
        dict.fatal("the case has no floating body (sixDoFRigidBodyMotionCoeffs in "
                   "constant/motionProperties)",
                   dict.line());
    std::vector<word> names;
    for (const bodies::FloatingBody* body : run.movingWalls->floatingBodies())
        names.push_back(body->name());
    bodies_ = dict.getOrDefault<std::vector<word>>("bodies", names);
    for (const word& body : bodies_)
        if (!find(*run.movingWalls, body))
            dict.fatal(io::unknownWordMessage("floating body", body, dict.name(), names),
                       dict.entry("bodies").line);
    if (!writesOutput()) return;
    const char* force = run.kernel.dimension() == 2 ? "N/m" : "N";
    for (const word& body : bodies_)
    {
        files_.push_back(std::make_unique<std::ofstream>(outputDirectory() / (body + ".dat")));
        *files_.back() << "# Floating body " << body << ": centre of mass [m], roll pitch yaw [deg] "
                       << "(R = Rz(yaw) Ry(pitch) Rx(roll)), velocity [m/s], angular velocity "
                       << "[rad/s], the fluid's force [" << force << "]\n"
                       << "# Time x y z roll pitch yaw Ux Uy Uz omegax omegay omegaz Fx Fy Fz\n";
    }
}

void SixDoFRigidBodyState::write(const ParticleSet&)
{
    if (!writesOutput()) return;
    for (std::size_t k = 0; k < bodies_.size(); ++k)
    {
        const bodies::FloatingBody& body = *find(*run_.movingWalls, bodies_[k]);
        const bodies::RigidBody& rigid = body.body();
        std::ofstream& os = *files_[k];
        writeProbesTime(os, run_.time.value());
        for (const Vector& v : {rigid.centreOfMass(), rollPitchYaw(rigid.rotation()),
                                rigid.velocity(), rigid.angularVelocity(), body.fluidLoad().force()})
            for (int d = 0; d < 3; ++d) os << ' ' << std::setw(16) << v[d];
        os << '\n';
        os.flush();
    }
}

} // namespace mps::functionObjects
