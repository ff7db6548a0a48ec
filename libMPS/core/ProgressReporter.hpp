#pragma once
// A progress line every few seconds of wall time: share of endTime done and time remaining.
// To stderr when it is a terminal (the log stays clean), to the log otherwise.

#include "core/Types.hpp"

#include <chrono>

namespace mps {

/// Reports progress of simulated time from start to end.
class ProgressReporter
{
public:
    ProgressReporter(scalar startTime, scalar endTime, scalar intervalSeconds = 5);
    /// Print a line if intervalSeconds have passed since the last one.
    void update(scalar time);

private:
    scalar startTime_, endTime_, interval_;
    std::chrono::steady_clock::time_point start_, last_;
    bool terminal_;
};

} // namespace mps
