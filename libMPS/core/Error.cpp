#include "core/Error.hpp"

#include <iostream>

namespace mps {

FatalError::FatalError(const std::string& message) : std::runtime_error(message) {}

std::string FatalError::report() const
{
    return "\n--> FATAL ERROR: " + std::string(what()) + "\n";
}

FatalIOError::FatalIOError(const std::string& message, const std::string& file, int line)
    : FatalError(message + " (file: " + file + ", line " + std::to_string(line) + ")"),
      message_(message), file_(file), line_(line)
{
}

std::string FatalIOError::report() const
{
    return "\n--> FATAL IO ERROR: " + message_ + "\n    file: " + file_ + ", line " +
           std::to_string(line_) + "\n";
}

void ioWarning(const std::string& message, const std::string& file, int line)
{
    std::cerr << "\n--> WARNING: " << message << "\n    file: " << file << ", line " << line
              << "\n"
              << std::endl;
}

int runGuarded(const std::function<int()>& body)
{
    try
    {
        return body();
    }
    catch (const FatalError& error)
    {
        std::cout.flush();
        std::cerr << error.report() << "\nFOAM exiting\n" << std::endl;
        return 1;
    }
    catch (const std::exception& error)
    {
        std::cout.flush();
        std::cerr << "\n--> FATAL ERROR: " << error.what() << "\n\nFOAM exiting\n" << std::endl;
        return 1;
    }
}

} // namespace mps
