#pragma once
// Particle collision models, applied to the predicted velocities after the prediction step.

#include "io/Dictionary.hpp"
#include "neighbours/NeighbourList.hpp"
#include "particles/ParticleSet.hpp"

#include <memory>

namespace mps::collision {

/// Changes predicted velocities (and positions, r* = r^n + dt v*) of colliding particles.
class CollisionModel
{
public:
    virtual ~CollisionModel() = default;
    virtual word name() const = 0;
    /// list holds every pair that could be in contact; dt is the step just predicted.
    virtual void collide(ParticleSet& particles, const NeighbourList& list, scalar dt) = 0;

    /// Select from a collision { model ...; <model>Coeffs { } } dictionary.
    static std::unique_ptr<CollisionModel> New(const io::Dictionary& dict, scalar L0);
};

/// No collisions: the original MPS.
class NoCollision : public CollisionModel
{
public:
    word name() const override { return "none"; }
    void collide(ParticleSet&, const NeighbourList&, scalar) override {}
};

} // namespace mps::collision
