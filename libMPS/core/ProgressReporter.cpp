#include "core/ProgressReporter.hpp"

#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace mps {

ProgressReporter::ProgressReporter(scalar startTime, scalar endTime, scalar intervalSeconds)
    : startTime_(startTime), endTime_(endTime), interval_(intervalSeconds),
      start_(std::chrono::steady_clock::now()), last_(start_), terminal_(isatty(STDERR_FILENO))
{
}

void ProgressReporter::update(scalar time)
{
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<scalar>(now - last_).count() < interval_) return;
    last_ = now;
    const scalar elapsed = std::chrono::duration<scalar>(now - start_).count();
    const scalar span = endTime_ - startTime_;
    const scalar done = span > 0 ? (time - startTime_) / span : 1;
    const scalar remaining = done > 0 ? elapsed * (1 - done) / done : 0;
    char line[200];
    std::snprintf(line, sizeof line,
                  "Progress: %5.1f %% of endTime (t = %g of %g s), elapsed %.0f s, "
                  "remaining about %.0f s",
                  100 * done, time, endTime_, elapsed, remaining);
    (terminal_ ? std::cerr : std::cout) << line << std::endl;
}

} // namespace mps
