#include "io/WriteSchedule.hpp"

#include <cmath>

namespace mps::io {

WriteSchedule::WriteSchedule(const Dictionary& dict, const word& defaultControl,
                             scalar defaultInterval, bool allowWriteTime)
{
    std::vector<word> allowed{"timeStep", "runTime", "adjustableRunTime"};
    if (allowWriteTime) allowed.push_back("writeTime");
    const word c = dict.getWordOrDefault("writeControl", allowed, defaultControl);
    control_ = c == "timeStep"            ? Control::timeStep
               : c == "runTime"           ? Control::runTime
               : c == "adjustableRunTime" ? Control::adjustableRunTime
                                          : Control::writeTime;
    interval_ = dict.getOrDefault<scalar>("writeInterval", defaultInterval);
    if (interval_ <= 0)
        dict.fatal("writeInterval must be positive in dictionary \"" + dict.name() + "\"",
                   dict.entry("writeInterval").line);
}

// Intervals are counted from time zero, so a restarted run writes at the same times as an
// uninterrupted one.
void WriteSchedule::start(scalar startTime)
{
    lastIndex_ = static_cast<label>(std::floor(startTime / interval_ + 1e-6));
}

bool WriteSchedule::due(scalar time, label timeIndex, bool solutionWritten)
{
    switch (control_)
    {
    case Control::timeStep:
        return timeIndex % std::max<label>(1, std::llround(interval_)) == 0;
    case Control::writeTime:
        return solutionWritten;
    case Control::runTime:
    case Control::adjustableRunTime:
    {
        // a small tolerance so that round-off in t does not skip a write
        const auto index =
            static_cast<label>(std::floor(time / interval_ + 1e-6));
        if (index > lastIndex_)
        {
            lastIndex_ = index;
            return true;
        }
        return false;
    }
    }
    return false;
}

scalar WriteSchedule::nextTime(scalar time) const
{
    const auto index = static_cast<label>(std::floor(time / interval_ + 1e-6));
    return static_cast<scalar>(index + 1) * interval_;
}

} // namespace mps::io
