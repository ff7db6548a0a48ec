#pragma once
// Command-line options in the OpenFOAM manner: -case DIR, -help, and per-application options.

#include <map>
#include <string>
#include <vector>

namespace mps {

/// Declared options and the values given for them.
class ArgList
{
public:
    /// application: its name; synopsis: one line saying what it does.
    ArgList(std::string application, std::string synopsis);

    /// Declare an option; argument is the name of its value ("" for a flag).
    void addOption(const std::string& name, const std::string& argument, const std::string& help);

    /// Parse argv. Prints usage and returns false for -help; throws FatalError on a bad option.
    bool parse(int argc, char* argv[]);

    bool found(const std::string& name) const { return values_.count(name) > 0; }
    const std::string& value(const std::string& name) const { return values_.at(name); }
    /// The case directory (-case, or the current directory), absolute.
    std::string casePath() const;
    const std::string& application() const { return application_; }
    /// The command line as typed, for the banner.
    const std::string& commandLine() const { return commandLine_; }
    void printUsage() const;

private:
    struct Option
    {
        std::string name, argument, help;
    };
    std::string application_;
    std::string synopsis_;
    std::vector<Option> options_;
    std::map<std::string, std::string> values_;
    std::string commandLine_;
};

/// Print the start-of-run banner: build, command, date, host, PID, case, threads.
void printBanner(const ArgList& args);

/// "ExecutionTime = 1.2 s  ClockTime = 2 s" since the program started.
std::string executionTimeLine();

} // namespace mps
