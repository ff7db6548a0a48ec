#include "core/ArgList.hpp"

#include "core/Error.hpp"

#include <chrono>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace mps {

namespace {
const auto programStart = std::chrono::steady_clock::now();
}

ArgList::ArgList(std::string application, std::string synopsis)
    : application_(std::move(application)), synopsis_(std::move(synopsis))
{
    addOption("case", "dir", "Specify case directory to use (instead of the cwd)");
    addOption("help", "", "Display short help and exit");
}

void ArgList::addOption(const std::string& name, const std::string& argument,
                        const std::string& help)
{
    options_.push_back({name, argument, help});
}

bool ArgList::parse(int argc, char* argv[])
{
    commandLine_ = application_;
    for (int i = 1; i < argc; ++i) commandLine_ += std::string(" ") + argv[i];
    for (int i = 1; i < argc; ++i)
    {
        std::string arg = argv[i];
        if (arg.size() > 2 && arg.compare(0, 2, "--") == 0) arg = arg.substr(1);
        if (arg.empty() || arg[0] != '-')
        {
            printUsage();
            throw FatalError("unexpected argument '" + arg + "' (options start with '-')");
        }
        const std::string name = arg.substr(1);
        const Option* option = nullptr;
        for (const auto& o : options_)
            if (o.name == name) option = &o;
        if (!option)
        {
            printUsage();
            throw FatalError("unknown option -" + name + " for " + application_);
        }
        if (option->argument.empty())
            values_[name] = "";
        else
        {
            if (i + 1 >= argc)
                throw FatalError("option -" + name + " expects an argument <" +
                                 option->argument + ">");
            values_[name] = argv[++i];
        }
    }
    if (found("help"))
    {
        printUsage();
        return false;
    }
    return true;
}

std::string ArgList::casePath() const
{
    namespace fs = std::filesystem;
    const fs::path path = found("case") ? fs::path(value("case")) : fs::current_path();
    return fs::absolute(path).lexically_normal().string();
}

void ArgList::printUsage() const
{
    std::cout << "\nUsage: " << application_ << " [OPTIONS]\noptions:\n";
    for (const auto& o : options_)
    {
        std::string left = "  -" + o.name + (o.argument.empty() ? "" : " <" + o.argument + ">");
        std::cout << std::left << std::setw(24) << left << " " << o.help << "\n";
    }
    std::cout << "\n" << synopsis_ << "\n\n";
}

void printBanner(const ArgList& args)
{
    char host[256] = "unknown";
    gethostname(host, sizeof host);
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    int threads = 1;
#ifdef _OPENMP
    threads = omp_get_max_threads();
#endif
    std::cout << "/*---------------------------------------------------------------------------*\\\n"
                 "| libMPS: Moving Particle Semi-implicit method for free-surface flow         |\n"
                 "| Version: 0.1                                                              |\n"
                 "\\*---------------------------------------------------------------------------*/\n"
              << "Build  : libMPS 0.1 (" << __DATE__ << ")\n"
              << "Exec   : " << args.commandLine() << "\n"
              << "Date   : " << std::put_time(&local, "%b %d %Y") << "\n"
              << "Time   : " << std::put_time(&local, "%H:%M:%S") << "\n"
              << "Host   : " << host << "\n"
              << "PID    : " << getpid() << "\n"
              << "Case   : " << args.casePath() << "\n"
              << "threads: " << threads << " (OpenMP; set OMP_NUM_THREADS to change)\n"
              << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
              << std::endl;
}

std::string executionTimeLine()
{
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - programStart).count();
    const double cpu = static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
    std::ostringstream s;
    s << "ExecutionTime = " << std::fixed << std::setprecision(2) << cpu
      << " s  ClockTime = " << std::setprecision(0) << wall << " s";
    return s.str();
}

} // namespace mps
