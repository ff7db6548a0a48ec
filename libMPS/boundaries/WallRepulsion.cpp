#include "boundaries/WallRepulsion.hpp"

#include <cmath>
#include <iostream>

namespace mps::boundaries {

WallRepulsion::WallRepulsion(const io::Dictionary& dict, scalar gravity, scalar L0)
{
    dict.checkKeywords({"enabled", "H", "D", "r0", "P1", "P2"});
    enabled_ = dict.getOrDefault<bool>("enabled", true);
    P1_ = dict.getOrDefault<scalar>("P1", 4);
    P2_ = dict.getOrDefault<scalar>("P2", 2);
    r0_ = dict.getOrDefault<scalar>("r0", 1.0) * L0;
    D_ = 0;
    if (!enabled_)
    {
        std::cout << "Selecting wall repulsion none" << std::endl;
        return;
    }
    if (dict.found("D"))
        D_ = dict.get<scalar>("D");
    else
    {
        const scalar H = dict.get<scalar>("H");
        if (H <= 0) dict.fatal("wallRepulsion H must be positive", dict.entry("H").line);
        D_ = 5 * gravity * H;
    }
    std::cout << "Selecting wall repulsion Monaghan1994: D " << D_ << " m2/s2, r0 " << r0_
              << " m, P1 " << P1_ << ", P2 " << P2_ << std::endl;
}

void WallRepulsion::addTo(const ParticleSet& particles, const NeighbourList& list,
                          vectorField& acceleration) const
{
    if (!enabled_) return;
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.isFluid(i)) continue;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const int j = list.index[k];
            const scalar r = list.distance[k];
            if (particles.type[j] != ParticleType::wall || r >= r0_ || r <= 0) continue;
            const scalar q = r0_ / r;
            acceleration[i] += D_ * (std::pow(q, P1_) - std::pow(q, P2_)) / (r * r) *
                               (particles.position[i] - particles.position[j]);
        }
    }
}

} // namespace mps::boundaries
