#pragma once
// When output is due: every N steps (timeStep), every interval of simulated time (runTime,
// adjustableRunTime), or with the solution (writeTime, for function objects).

#include "core/Types.hpp"
#include "io/Dictionary.hpp"

namespace mps::io {

/// One writeControl/writeInterval pair and the bookkeeping that decides when it is due.
class WriteSchedule
{
public:
    enum class Control
    {
        timeStep,
        runTime,
        adjustableRunTime,
        writeTime
    };

    WriteSchedule() = default;
    /// Reads writeControl and writeInterval from dict; allowWriteTime adds the writeTime choice.
    WriteSchedule(const Dictionary& dict, const word& defaultControl, scalar defaultInterval,
                  bool allowWriteTime);

    Control control() const { return control_; }
    scalar interval() const { return interval_; }

    /// Start at startTime: the next runTime write is the next multiple of the interval.
    void start(scalar startTime);
    /// True when output is due after the step that reached (time, timeIndex).
    bool due(scalar time, label timeIndex, bool solutionWritten);
    /// The next time a runTime schedule falls due (for adjustableRunTime).
    scalar nextTime(scalar time) const;

private:
    Control control_ = Control::timeStep;
    scalar interval_ = 1;
    label lastIndex_ = 0;
};

} // namespace mps::io
