#include "bodies/Contact.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

namespace mps::bodies {

namespace {
scalar dampingRatioOf(scalar restitution);
}

ContactLaw ContactLaw::make(scalar stiffness, scalar restitution, scalar friction)
{
    return {stiffness, restitution, friction, dampingRatioOf(restitution)};
}

ContactLaw ContactLaw::read(const io::Dictionary& coeffs, scalar mass, scalar gravity, scalar L0)
{
    ContactLaw law;
    law.stiffness = mass * (gravity > 0 ? gravity : 9.81) / (0.01 * L0);
    if (!coeffs.found("contact")) return make(law.stiffness, law.restitution, law.friction);
    const io::Dictionary& dict = coeffs.subDict("contact");
    dict.checkKeywords({"stiffness", "restitution", "friction"});
    law.stiffness = dict.getOrDefault<scalar>("stiffness", law.stiffness);
    law.restitution = dict.getOrDefault<scalar>("restitution", law.restitution);
    law.friction = dict.getOrDefault<scalar>("friction", law.friction);
    if (!(law.stiffness > 0))
        dict.fatal("the contact stiffness must be positive", dict.entry("stiffness").line);
    if (!(law.restitution > 0 && law.restitution <= 1))
        dict.fatal("the restitution must lie in (0, 1]", dict.entry("restitution").line);
    if (!(law.friction >= 0))
        dict.fatal("the friction coefficient must not be negative", dict.entry("friction").line);
    return make(law.stiffness, law.restitution, law.friction);
}

ContactLaw ContactLaw::between(const ContactLaw& a, const ContactLaw& b)
{
    return make(0.5 * (a.stiffness + b.stiffness), 0.5 * (a.restitution + b.restitution),
                0.5 * (a.friction + b.friction));
}

namespace {

/// The restitution of the spring-dashpot of damping ratio zeta that pushes but never pulls: in
/// units of its frequency, penetration d'' = -(d + 2 zeta d') from d = 0, d' = 1 until its
/// force d + 2 zeta d' comes to zero; e = -d' then (RK4, steps of 1e-3).
scalar clippedRestitution(scalar zeta)
{
    auto rate = [zeta](const Eigen::Vector2d& y) { return Eigen::Vector2d(y[1], -(y[0] + 2 * zeta * y[1])); };
    Eigen::Vector2d y(0, 1);
    const scalar h = 1e-3;
    for (int k = 0; k < 100000; ++k)
    {
        const Eigen::Vector2d k1 = rate(y), k2 = rate(y + h / 2 * k1), k3 = rate(y + h / 2 * k2),
                              k4 = rate(y + h * k3);
        const Eigen::Vector2d next = y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        const scalar force = next[0] + 2 * zeta * next[1];
        if (next[0] <= 0 || force <= 0)
        {
            // the release between the two: linear in the force (or the penetration)
            const scalar before = y[0] <= 0 ? 0 : y[0] + 2 * zeta * y[1];
            const scalar after = next[0] <= 0 ? next[0] : force;
            const scalar f = before / (before - after);
            return -(y[1] + f * (next[1] - y[1]));
        }
        y = next;
    }
    return 0;
}

// the damping ratio of a linear spring-dashpot gives e = exp(-zeta pi / sqrt(1 - zeta^2)) if
// it may pull; one that only pushes lets go early (at zero force, before zero penetration)
// and keeps more: zeta is found for the clipped restitution (bisection)
scalar dampingRatioOf(scalar restitution)
{
    if (restitution >= 1) return 0;
    scalar low = 0, high = 2;
    for (int k = 0; k < 50; ++k)
    {
        const scalar zeta = 0.5 * (low + high);
        (clippedRestitution(zeta) > restitution ? low : high) = zeta;
    }
    return 0.5 * (low + high);
}

} // namespace

std::array<long, 3> ContactSurface::cellOf(const Vector& x) const
{
    return {static_cast<long>(std::floor(x.x() / cell_)), static_cast<long>(std::floor(x.y() / cell_)),
            dimension_ == 3 ? static_cast<long>(std::floor(x.z() / cell_)) : 0L};
}

long long ContactSurface::key(const std::array<long, 3>& c)
{
    constexpr long long offset = 1 << 20, bits = 21;
    return ((c[0] + offset) << (2 * bits)) | ((c[1] + offset) << bits) | (c[2] + offset);
}

template <class F>
void ContactSurface::forEachWithin(const Vector& x, scalar radius, F&& f) const
{
    const std::array<long, 3> c = cellOf(x);
    const long reach = static_cast<long>(std::ceil(radius / cell_));
    const long reachZ = dimension_ == 3 ? reach : 0;
    for (long k = -reachZ; k <= reachZ; ++k)
        for (long j = -reach; j <= reach; ++j)
            for (long i = -reach; i <= reach; ++i)
            {
                const auto it = cells_.find(key({c[0] + i, c[1] + j, c[2] + k}));
                if (it == cells_.end()) continue;
                for (const int p : it->second)
                    if ((points_[p] - x).squaredNorm() < radius * radius)
                        if (!f(p)) return;
            }
}

ContactSurface::ContactSurface(const vectorField& particles, scalar L0, int dimension)
    : L0_(L0), cell_(1.5 * L0), dimension_(dimension)
{
    // the one-sided particles: s_j = sum_k (x_j - x_k)(re/r - 1) over the object's own
    // particles within re = 2.1 L0
    const scalar re = 2.1 * L0;
    ContactSurface all;
    all.cell_ = re;
    all.dimension_ = dimension;
    all.points_ = particles;
    for (std::size_t j = 0; j < particles.size(); ++j)
        all.cells_[all.key(all.cellOf(particles[j]))].push_back(static_cast<int>(j));
    for (std::size_t j = 0; j < particles.size(); ++j)
    {
        Vector s = Vector::Zero();
        scalar weights = 0;
        all.forEachWithin(particles[j], re, [&](int k) {
            const Vector d = particles[j] - particles[k];
            const scalar r = d.norm();
            if (r > 0)
            {
                s += d * (re / r - 1);
                weights += re / r - 1;
            }
            return true;
        });
        // a flat face gives |s|/sum w = 0.49 L0 in 2-D, the inside 0
        if (weights > 0 && s.norm() > 0.2 * L0 * weights) points_.push_back(particles[j]);
    }
    for (std::size_t j = 0; j < points_.size(); ++j)
        cells_[key(cellOf(points_[j]))].push_back(static_cast<int>(j));
}

bool ContactSurface::near(const Vector& x, scalar radius) const
{
    bool found = false;
    forEachWithin(x, radius, [&](int) {
        found = true;
        return false;
    });
    return found;
}

std::optional<ContactSurface::Touch> ContactSurface::touch(const Vector& x) const
{
    // the overlap of the particle's cell with each surface cell near it, the product of the
    // overlaps along the lattice's axes (the cells as they lie at t = 0), each pushing along
    // the axis of its least overlap
    scalar penetration = 0;
    Vector push = Vector::Zero();
    forEachWithin(x, 1.5 * L0_, [&](int j) {
        const Vector d = x - points_[j];
        scalar overlap = 1;
        int least = 0;
        for (int k = 0; k < dimension_; ++k)
        {
            const scalar o = L0_ - std::abs(d[k]);
            if (o <= 0) return true;
            overlap *= o / L0_;
            if (o < L0_ - std::abs(d[least])) least = k;
        }
        const scalar depth = overlap * L0_; // the overlapping volume over a cell's face
        penetration += depth;
        push[least] += (d[least] < 0 ? -1.0 : 1.0) * depth;
        return true;
    });
    if (!(penetration > 0) || !(push.norm() > 0)) return std::nullopt;
    return Touch{penetration, push.normalized()};
}

} // namespace mps::bodies
