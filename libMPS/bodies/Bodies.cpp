#include "bodies/Bodies.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mps::bodies {

void Bodies::add(FloatingBody& body)
{
    const int b = static_cast<int>(bodies_.size());
    for (int a = 0; a < b; ++a)
        between_[{a, b}] = ContactLaw::between(bodies_[a]->contactLaw(), body.contactLaw());
    bodies_.push_back(&body);
}

void Bodies::addObstacle(ContactSurface surface, const motion::MotionFunction* motion)
{
    if (!surface.empty()) obstacles_.push_back({std::move(surface), motion});
}

namespace {

/// The obstacle's frame at t = 0 for a point x now, with the obstacle's motion m.
Vector toReference(const motion::RigidMotion& m, const Vector& x)
{
    return m.rotation.transpose() * (x - m.translation);
}

motion::RigidMotion motionOf(const motion::MotionFunction* f, scalar t)
{
    return f ? f->at(t) : motion::RigidMotion{};
}

} // namespace

Bodies::Pair Bodies::pair(int body, int other) const
{
    const FloatingBody& a = *bodies_[body];
    if (other >= 0) return {a.contactLaw(), a.body().mass()};
    const scalar ma = a.body().mass(), mb = bodies_[-1 - other]->body().mass();
    return {between_.at({body, -1 - other}), ma * mb / (ma + mb)};
}

void Bodies::findCandidates(scalar t, scalar dt)
{
    candidates_.clear();
    // how far a body's particle may go in the step, beyond the contact's reach of 1.5 L0
    std::vector<scalar> sweep(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b)
    {
        const RigidBody& body = bodies_[b]->body();
        scalar radius = 0;
        for (const Vector& x0 : bodies_[b]->surface().points())
            radius = std::max(radius, (body.position(x0) - body.centreOfMass()).norm());
        sweep[b] = 2 * (body.velocity().norm() + body.angularVelocity().norm() * radius) * dt +
                   0.5 * L0_;
    }
    std::vector<motion::RigidMotion> placed;
    for (const Obstacle& o : obstacles_) placed.push_back(motionOf(o.motion, t));
    for (std::size_t b = 0; b < bodies_.size(); ++b)
    {
        const RigidBody& body = bodies_[b]->body();
        const vectorField& points = bodies_[b]->surface().points();
        for (std::size_t p = 0; p < points.size(); ++p)
        {
            const Vector x = body.position(points[p]);
            for (std::size_t o = 0; o < obstacles_.size(); ++o)
                if (obstacles_[o].surface.near(toReference(placed[o], x), 1.5 * L0_ + sweep[b]))
                    candidates_.push_back({static_cast<int>(b), static_cast<int>(p), static_cast<int>(o)});
            for (std::size_t c = b + 1; c < bodies_.size(); ++c)
                if (bodies_[c]->surface().near(bodies_[c]->body().reference(x),
                                               1.5 * L0_ + sweep[b] + sweep[c]))
                    candidates_.push_back({static_cast<int>(b), static_cast<int>(p), -1 - static_cast<int>(c)});
        }
    }
}

std::vector<Bodies::Load> Bodies::fastLoads(scalar t, scalar h)
{
    std::vector<Load> loads(bodies_.size());
    for (std::size_t b = 0; b < bodies_.size(); ++b)
        bodies_[b]->restrain(loads[b].force, loads[b].moment);
    if (candidates_.empty()) return loads;

    std::vector<motion::RigidMotion> placed;
    for (const Obstacle& o : obstacles_) placed.push_back(motionOf(o.motion, t));
    struct Touching
    {
        const Candidate* candidate;
        Vector x, normal, velocity; ///< where, the other's outward normal, the relative velocity
        scalar penetration;
    };
    std::vector<Touching> touching;
    std::map<std::pair<int, int>, label> count; // particles touching between two objects
    for (const Candidate& c : candidates_)
    {
        const RigidBody& body = bodies_[c.body]->body();
        const Vector x = body.position(bodies_[c.body]->surface().points()[c.point]);
        std::optional<ContactSurface::Touch> touch;
        Vector normal, otherVelocity;
        if (c.other >= 0)
        {
            const motion::RigidMotion& m = placed[c.other];
            touch = obstacles_[c.other].surface.touch(toReference(m, x));
            if (!touch) continue;
            normal = m.rotation * touch->normal;
            otherVelocity = m.velocity(x);
        }
        else
        {
            const RigidBody& other = bodies_[-1 - c.other]->body();
            touch = bodies_[-1 - c.other]->surface().touch(other.reference(x));
            if (!touch) continue;
            normal = other.rotation() * touch->normal;
            otherVelocity = other.velocityAt(x);
        }
        touching.push_back({&c, x, normal, body.velocityAt(x) - otherVelocity, touch->penetration});
        ++count[{c.body, c.other}];
    }
    touching_ = static_cast<label>(touching.size());
    for (const Touching& t : touching)
    {
        const Candidate& c = *t.candidate;
        const FloatingBody& a = *bodies_[c.body];
        const Pair p = pair(c.body, c.other);
        const ContactLaw& law = p.law;
        const scalar share = p.mass / static_cast<scalar>(count[{c.body, c.other}]);
        const scalar vn = t.velocity.dot(t.normal);
        const scalar damping = 2 * law.dampingRatio * std::sqrt(law.stiffness * share);
        const scalar Fn = std::max(scalar(0), law.stiffness * t.penetration - damping * vn);
        Vector F = Fn * t.normal;
        const Vector vt = t.velocity - vn * t.normal;
        const scalar speed = vt.norm();
        if (speed > 0) F -= std::min(law.friction * Fn, share / (8 * h) * speed) / speed * vt;
        loads[c.body].force += F;
        loads[c.body].moment += (t.x - a.body().centreOfMass()).cross(F);
        if (c.other < 0)
        {
            Load& other = loads[-1 - c.other];
            other.force -= F;
            other.moment -= (t.x - bodies_[-1 - c.other]->body().centreOfMass()).cross(F);
        }
    }
    return loads;
}

void Bodies::advance(scalar t, scalar dt)
{
    findCandidates(t, dt);
    // the substep: 0.2 / the fastest rate, of a body's restraints or of a contact between two
    // objects, sqrt(k N / m*) with N of the body's particles that may touch the other
    std::map<std::pair<int, int>, label> mayTouch;
    for (const Candidate& c : candidates_) ++mayTouch[{c.body, c.other}];
    scalar rate = 0;
    bool fast = !candidates_.empty();
    for (const FloatingBody* body : bodies_)
    {
        const scalar restraints = body->restraintRate();
        fast = fast || restraints > 0;
        rate = std::max(rate, restraints);
    }
    for (const auto& [objects, n] : mayTouch)
    {
        const Pair p = pair(objects.first, objects.second);
        rate = std::max(rate, std::sqrt(p.law.stiffness * static_cast<scalar>(n) / p.mass));
    }
    touching_ = 0;
    if (!fast)
    {
        for (FloatingBody* body : bodies_) body->body().drift(dt);
        substeps_ = 1;
        return;
    }
    const label n = std::max<label>(1, static_cast<label>(std::ceil(dt * rate / 0.2)));
    const scalar h = dt / static_cast<scalar>(n);
    std::vector<Load> loads = fastLoads(t, h);
    for (label s = 0; s < n; ++s)
    {
        for (std::size_t b = 0; b < bodies_.size(); ++b)
            bodies_[b]->body().kick(loads[b].force, loads[b].moment, h);
        for (FloatingBody* body : bodies_) body->body().drift(h);
        loads = fastLoads(t + static_cast<scalar>(s + 1) * h, h);
        for (std::size_t b = 0; b < bodies_.size(); ++b)
            bodies_[b]->body().kick(loads[b].force, loads[b].moment, h);
    }
    // the motion's acceleration: of every force on the body at the step's end
    for (std::size_t b = 0; b < bodies_.size(); ++b)
        bodies_[b]->body().setLoad(bodies_[b]->slowForce() + loads[b].force,
                                   bodies_[b]->slowMoment() + loads[b].moment);
    substeps_ = n;
}

} // namespace mps::bodies
