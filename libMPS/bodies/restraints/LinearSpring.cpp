// sixDoFRigidBodyMotionRestraint linearSpring; anchor; refAttachmentPt; stiffness; damping;
// restLength: d = r - anchor from the anchor to the body's point r (refAttachmentPt at t = 0),
// e = d/|d|, F = -(k (|d| - l0) + c v_r.e) e at r, v_r the point's velocity.

#include "bodies/restraints/Restraint.hpp"

#include <cmath>

namespace mps::bodies {

namespace {

class LinearSpring : public Restraint
{
public:
    explicit LinearSpring(const io::Dictionary& dict)
        : anchor_(dict.get<Vector>("anchor")), attachment_(dict.get<Vector>("refAttachmentPt")),
          stiffness_(readCoefficient(dict, "stiffness")),
          damping_(readCoefficient(dict, "damping", 0.0)),
          restLength_(readCoefficient(dict, "restLength"))
    {
        dict.checkKeywords({"sixDoFRigidBodyMotionRestraint", "anchor", "refAttachmentPt",
                            "stiffness", "damping", "restLength"});
    }

    void restrain(const RigidBody& body, Vector& force, Vector& moment) const override
    {
        const Vector r = body.position(attachment_);
        const Vector d = r - anchor_;
        const scalar length = d.norm();
        if (!(length > 0)) return; // on the anchor: no direction
        const Vector e = d / length;
        const Vector F =
            -(stiffness_ * (length - restLength_) + damping_ * body.velocityAt(r).dot(e)) * e;
        force += F;
        moment += (r - body.centreOfMass()).cross(F);
    }

    scalar rate(const RigidBody& body) const override
    {
        return std::sqrt(stiffness_ / body.mass()) + damping_ / body.mass();
    }

private:
    Vector anchor_, attachment_;
    scalar stiffness_, damping_, restLength_;
};

const bool added = restraints().add<LinearSpring>("linearSpring");

} // namespace

} // namespace mps::bodies
