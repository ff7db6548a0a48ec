#pragma once
// The floating bodies of a case over one step, together: after each body's kick by the fluid
// and gravity (FloatingBody::push), the step dt in n substeps of h = dt/n, each a velocity
// Verlet step under the fast forces, the restraints' and the contacts' (Contact.hpp):
//     kick h/2 (F_fast),  drift h,  F_fast at the new state,  kick h/2 (F_fast)
// (the multiple-time-step splitting of Tuckerman, Berne & Martyna 1992: the slow load's kicks
// frame the fast force's substeps, and the whole stays symplectic). The substep resolves the
// fastest rate w of a body, its restraints' and sqrt(k N/m*) of its contacts (N the particles
// that may touch in the step): h <= 0.2 / w. A step with neither is one drift of dt.
// The objects the bodies touch: the other bodies, and obstacles, the fixed walls and the parts
// moving by a prescribed motion (their surfaces at t = 0, placed by their motion at each
// substep's time).

#include "bodies/Contact.hpp"
#include "bodies/FloatingBody.hpp"
#include "motion/MotionFunction.hpp"

#include <map>
#include <vector>

namespace mps::bodies {

class Bodies
{
public:
    Bodies() = default;
    explicit Bodies(scalar L0) : L0_(L0) {}

    void add(FloatingBody& body);
    /// An object the bodies touch: fixed (motion null) or moving as motion has it.
    void addObstacle(ContactSurface surface, const motion::MotionFunction* motion);

    /// Every body from t to t + dt (their kicks by the fluid taken).
    void advance(scalar t, scalar dt);

    /// Of the last step: substeps taken, and particles touching at its end.
    label substeps() const { return substeps_; }
    label touching() const { return touching_; }

private:
    /// A body's surface particle that may touch another object in the step.
    struct Candidate
    {
        int body, point;
        int other; ///< an obstacle (>= 0) or the body -1 - other
    };
    struct Load
    {
        Vector force = Vector::Zero(), moment = Vector::Zero();
    };
    void findCandidates(scalar t, scalar dt);
    /// The fast forces at time t on each body.
    std::vector<Load> fastLoads(scalar t, scalar h);
    /// The contact law and the mass m* of body with other (an obstacle, or the body -1 - other:
    /// the mean law, the reduced mass).
    struct Pair
    {
        const ContactLaw& law;
        scalar mass;
    };
    Pair pair(int body, int other) const;

    struct Obstacle
    {
        ContactSurface surface;
        const motion::MotionFunction* motion;
    };
    scalar L0_ = 0;
    std::vector<FloatingBody*> bodies_;
    std::map<std::pair<int, int>, ContactLaw> between_; ///< of two bodies, by their indices
    std::vector<Obstacle> obstacles_;
    std::vector<Candidate> candidates_;
    label substeps_ = 0, touching_ = 0;
};

} // namespace mps::bodies
