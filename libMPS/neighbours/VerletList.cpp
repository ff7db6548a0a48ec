#include "neighbours/VerletList.hpp"

#include <cmath>

namespace mps {

void VerletList::build(const ParticleSet& particles, scalar radius, NeighbourList& list,
                       bool search)
{
    if (skin_ == 0)
    {
        cells_.build(particles, radius, list);
        ++searches_;
        return;
    }
    if (search || !candidatesHold(particles, radius))
    {
        cells_.build(particles, radius + skin_, candidates_);
        candidateRadius_ = radius;
        searchPositions_ = particles.position;
        searchIds_ = particles.id;
        ++searches_;
    }
    else
        ++filters_;
    filter(particles, radius, list);
}

// Every pair within radius now was within radius + skin at the search if neither particle has
// moved more than skin/2 since; the same particles in the same places of the set (a
// reordering or a migration changes them) and none deactivated since
bool VerletList::candidatesHold(const ParticleSet& particles, scalar radius) const
{
    const std::size_t n = particles.size();
    if (radius != candidateRadius_ || searchIds_.size() != n || searchIds_ != particles.id)
        return false;
    const scalar limit2 = 0.25 * skin_ * skin_;
    bool hold = true;
#pragma omp parallel for schedule(static) reduction(&& : hold)
    for (std::size_t i = 0; i < n; ++i)
        hold = hold && (particles.position[i] - searchPositions_[i]).squaredNorm() <= limit2;
    return hold;
}

// Two passes over the candidates (count, fill), as CellList::build, so that the list does not
// depend on the thread count; the squared distances of the first serve the second.
void VerletList::filter(const ParticleSet& particles, scalar radius, NeighbourList& list)
{
    const std::size_t n = particles.size();
    const scalar radius2 = radius * radius;
    squaredDistance_.resize(candidates_.pairs());
    count_.assign(n, 0);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        std::size_t c = 0;
        for (std::size_t k = candidates_.begin(i); k < candidates_.end(i); ++k)
        {
            const int j = candidates_.index[k];
            // a particle deactivated since the search is nobody's neighbour
            const scalar r2 = particles.type[j] == ParticleType::inactive
                                  ? radius2
                                  : (particles.position[j] - particles.position[i]).squaredNorm();
            squaredDistance_[k] = r2;
            c += r2 < radius2;
        }
        count_[i] = c;
    }
    list.radius = radius;
    list.setRowSizes(count_);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] == ParticleType::inactive) continue;
        std::size_t out = list.offset[i];
        for (std::size_t k = candidates_.begin(i); k < candidates_.end(i); ++k)
        {
            if (squaredDistance_[k] >= radius2) continue;
            list.index[out] = candidates_.index[k];
            list.distance[out] = std::sqrt(squaredDistance_[k]);
            ++out;
        }
    }
}

} // namespace mps
