#pragma once
// Neighbour lists kept between searches (a Verlet list, Verlet 1967): a cell-list search finds
// the candidates within radius + skin, and while no particle has moved more than skin/2 since,
// every pair within radius is among them, so each later call only filters the candidates at
// the current positions. For the weakly compressible scheme's substeps, in which a particle
// moves a small fraction of L0 (docs/method.md, Neighbour search). With a skin of 0 every call
// is a search straight into the list (CellList::build, nothing filtered).
// Each row keeps its candidates' order (the cell order of the search that found them).

#include "neighbours/CellList.hpp"

namespace mps {

/// Candidates within radius + skin from a cell list, filtered to radius at each call.
class VerletList
{
public:
    VerletList(int dimension, scalar skin) : cells_(dimension), skin_(skin) {}

    /// The neighbours within radius of every fluid and wall particle at the current
    /// positions (as CellList::build gives them, up to their order): a new search if search is
    /// set, if the particles are not those of the last search or if one has moved more than
    /// skin/2 since; otherwise the last search's candidates filtered.
    void build(const ParticleSet& particles, scalar radius, NeighbourList& list, bool search);

    scalar skin() const { return skin_; }
    /// How many calls searched and how many filtered.
    label searches() const { return searches_; }
    label filters() const { return filters_; }

private:
    bool candidatesHold(const ParticleSet& particles, scalar radius) const;
    void filter(const ParticleSet& particles, scalar radius, NeighbourList& list);

    CellList cells_;
    scalar skin_;
    NeighbourList candidates_;
    scalar candidateRadius_ = 0;  ///< the radius the candidates were searched for
    vectorField searchPositions_; ///< the particles' positions at the last search
    labelField searchIds_;        ///< and their ids
    std::vector<scalar> squaredDistance_;
    std::vector<std::size_t> count_;
    label searches_ = 0, filters_ = 0;
};

} // namespace mps
