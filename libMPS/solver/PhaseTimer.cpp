#include "solver/PhaseTimer.hpp"

#include <iomanip>
#include <ostream>

namespace mps::solver {

PhaseTimer::Scope::Scope(PhaseTimer& timer, const char* phase)
    : timer_(timer), phase_(timer.index(phase)), start_(std::chrono::steady_clock::now())
{
}

PhaseTimer::Scope::~Scope()
{
    timer_.phases_[phase_].second +=
        std::chrono::duration<scalar>(std::chrono::steady_clock::now() - start_).count();
}

std::size_t PhaseTimer::index(const char* phase)
{
    for (std::size_t k = 0; k < phases_.size(); ++k)
        if (phases_[k].first == phase) return k;
    phases_.emplace_back(phase, 0.0);
    return phases_.size() - 1;
}

void PhaseTimer::add(const char* phase, scalar seconds) { phases_[index(phase)].second += seconds; }

scalar PhaseTimer::seconds(const std::string& phase) const
{
    for (const auto& [name, s] : phases_)
        if (name == phase) return s;
    return 0;
}

scalar PhaseTimer::total() const
{
    scalar t = 0;
    for (const auto& p : phases_) t += p.second;
    return t;
}

void PhaseTimer::report(std::ostream& os) const
{
    const scalar all = total();
    os << "Time spent per phase:\n";
    for (const auto& [name, s] : phases_)
        os << "    " << std::left << std::setw(24) << name << std::right << std::fixed
           << std::setprecision(3) << std::setw(10) << s << " s  " << std::setprecision(1)
           << std::setw(5) << (all > 0 ? 100 * s / all : 0) << " %\n";
    os << "    " << std::left << std::setw(24) << "total" << std::right << std::fixed
       << std::setprecision(3) << std::setw(10) << all << " s\n";
    os.unsetf(std::ios::floatfield);
    os << std::setprecision(6);
}

} // namespace mps::solver
