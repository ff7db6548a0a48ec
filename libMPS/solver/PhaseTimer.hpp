#pragma once
// Wall-clock time spent in each phase of the step, reported at the end of a run.

#include "core/Types.hpp"

#include <chrono>
#include <iosfwd>
#include <string>
#include <vector>

namespace mps::solver {

/// Accumulates seconds per named phase, in the order phases were first seen.
class PhaseTimer
{
public:
    /// Times the enclosing scope into one phase.
    class Scope
    {
    public:
        Scope(PhaseTimer& timer, const char* phase);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

    private:
        PhaseTimer& timer_;
        std::size_t phase_;
        std::chrono::steady_clock::time_point start_;
    };

    void add(const char* phase, scalar seconds);
    scalar seconds(const std::string& phase) const;
    scalar total() const;
    /// A table: phase, seconds, share of the total.
    void report(std::ostream& os) const;
    const std::vector<std::pair<std::string, scalar>>& phases() const { return phases_; }

private:
    std::size_t index(const char* phase);
    std::vector<std::pair<std::string, scalar>> phases_;
};

} // namespace mps::solver
