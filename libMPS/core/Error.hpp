#pragma once
// Errors with context, printed in the OpenFOAM manner:
//   --> FATAL IO ERROR: <message>
//       file: <file>, line <line>

#include <functional>
#include <stdexcept>
#include <string>

namespace mps {

/// A fatal error without a file position (bad state, bad command line).
class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& message);
    /// The message as printed: "--> FATAL ERROR: ...".
    virtual std::string report() const;
};

/// A fatal error in an input file: carries the file and line it refers to.
class FatalIOError : public FatalError
{
public:
    FatalIOError(const std::string& message, const std::string& file, int line);
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& message() const { return message_; }
    std::string report() const override;

private:
    std::string message_;
    std::string file_;
    int line_;
};

/// Print a warning with file and line, as OpenFOAM's IOWarning does.
void ioWarning(const std::string& message, const std::string& file, int line);

/// Run an application body; fatal errors are printed to stderr and give exit status 1.
int runGuarded(const std::function<int()>& body);

} // namespace mps
