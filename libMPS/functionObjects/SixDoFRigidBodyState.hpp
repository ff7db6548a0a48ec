#pragma once
// sixDoFRigidBodyState { type sixDoFRigidBodyState; bodies (box); }: the state of the floating
// bodies of constant/motionProperties (all of them without bodies), after OpenFOAM's function
// object of that name. One file per body, postProcessing/<name>/<startTime>/<body>.dat, a row
// per write:
//     Time, centre of mass (x y z) [m], roll pitch yaw [deg], velocity (x y z) [m/s],
//     angular velocity (x y z) [rad/s], the fluid's force on it (x y z) [N; 2-D: N/m]
// roll, pitch and yaw are the turns about x, y and z of R = Rz(yaw) Ry(pitch) Rx(roll), R the
// rotation since t = 0 (a 2-D body turns about z only: its yaw column). The state is the
// solver's at the step's end; postProcess reads it from each time's uniform/bodies.

#include "functionObjects/FunctionObject.hpp"

#include <fstream>
#include <memory>
#include <vector>

namespace mps::functionObjects {

class SixDoFRigidBodyState : public FunctionObject
{
public:
    SixDoFRigidBodyState(const io::Dictionary& dict, const word& name, const RunInfo& run);
    void write(const ParticleSet& particles) override;

private:
    std::vector<word> bodies_;
    std::vector<std::unique_ptr<std::ofstream>> files_;
};

} // namespace mps::functionObjects
