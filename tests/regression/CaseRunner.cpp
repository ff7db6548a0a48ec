#include "CaseRunner.hpp"

#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace mps::test {

fs::path copyTutorial(const std::string& tutorial, const std::string& name)
{
    const fs::path source = fs::path(MPS_SOURCE_DIR) / "tutorials" / tutorial;
    const fs::path target = fs::path(MPS_TEST_TMP) / "tutorials" / name;
    fs::remove_all(target);
    fs::create_directories(target);
    for (const char* d : {"0", "constant", "system"})
        if (fs::exists(source / d)) fs::copy(source / d, target / d, fs::copy_options::recursive);
    return target;
}

void selectVariant(const fs::path& caseDir, const std::string& variant)
{
    const fs::path solution = caseDir / "system" / "mpsSolution";
    std::string text = readText(solution);
    const std::string from = "#include \"mpsModels.improved\"";
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << solution;
    text.replace(at, from.size(), "#include \"mpsModels." + variant + "\"");
    std::ofstream(solution) << text;
}

void selectGradient(const fs::path& caseDir, const std::string& model)
{
    const fs::path schemes = caseDir / "system" / "mpsSchemes";
    std::string text = readText(schemes);
    const std::size_t at = text.find("\ngradient ");
    ASSERT_NE(at, std::string::npos) << schemes;
    text.replace(at + 1, text.find(';', at) - at - 1, "gradient " + model);
    std::ofstream(schemes) << text;
}

void selectOriginalWithCollision(const fs::path& caseDir)
{
    selectVariant(caseDir, "original");
    const fs::path models = caseDir / "system" / "mpsModels.original";
    std::string text = readText(models);
    const std::size_t at = text.find("model", text.find("\ncollision"));
    ASSERT_NE(at, std::string::npos) << models;
    text.replace(at, text.find(';', at) - at,
                 "model Wu2014; Wu2014Coeffs { alpha 0.2; beta 0.5; }");
    std::ofstream(models) << text;
}

std::size_t particlesDiffering(const ParticleSet& a, const ParticleSet& b)
{
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        differing += a.position[i] != b.position[i] || a.velocity[i] != b.velocity[i] ||
                     a.pressure[i] != b.pressure[i] || a.density[i] != b.density[i] ||
                     a.id[i] != b.id[i];
    return differing;
}

CommandResult serialRun(const fs::path& caseDir)
{
    const int status = runApplication(caseDir, "mpsFoam", "", "OMP_NUM_THREADS=1");
    return {status, readText(caseDir / "log.mpsFoam")};
}

void runWithRestart(const fs::path& restarted, const std::string& stopTime,
                    const std::string& endTime, const CaseRun& first, const CaseRun& second)
{
    setEntry(restarted / "system" / "controlDict", "endTime", stopTime);
    ASSERT_EQ(runApplication(restarted, "createParticles"), 0);
    const CommandResult firstRun = first(restarted);
    ASSERT_EQ(firstRun.status, 0) << firstRun.output;
    setEntry(restarted / "system" / "controlDict", "endTime", endTime);
    const CommandResult secondRun = second(restarted);
    ASSERT_EQ(secondRun.status, 0) << secondRun.output;
    EXPECT_NE(secondRun.output.find("Reading particles from time " + stopTime), std::string::npos);
}

void expectRestartReproduces(const fs::path& straight, const fs::path& restarted,
                             const std::string& stopTime, const std::string& endTime)
{
    setEntry(straight / "system" / "controlDict", "endTime", endTime);
    ASSERT_EQ(runApplication(straight, "createParticles"), 0);
    ASSERT_EQ(serialRun(straight).status, 0);
    runWithRestart(restarted, stopTime, endTime);
    if (::testing::Test::HasFatalFailure()) return;

    EXPECT_EQ(particlesDiffering(io::readTimeDirectory(straight, endTime),
                                 io::readTimeDirectory(restarted, endTime)),
              0u);
    EXPECT_EQ(io::readTimeState(straight, endTime, 0).index,
              io::readTimeState(restarted, endTime, 0).index);
}

fs::path coarseHydrostatic(const std::string& name, const std::string& endTime)
{
    const fs::path caseDir = copyTutorial("hydrostatic", name);
    setEntry(caseDir / "constant" / "particleProperties", "L0", "0.02");
    setEntry(caseDir / "system" / "controlDict", "endTime", endTime);
    setEntry(caseDir / "system" / "controlDict", "deltaT", "0.002");
    setEntry(caseDir / "system" / "controlDict", "maxDeltaT", "0.002");
    setEntry(caseDir / "system" / "controlDict", "writeInterval", "0.1");
    return caseDir;
}

fs::path coarseCiemito(const std::string& tutorial, const std::string& name,
                       const std::string& endTime, const std::string& writeInterval)
{
    const fs::path caseDir = copyTutorial(tutorial, name);
    setEntry(caseDir / "constant" / "particleProperties", "L0", "0.02");
    const fs::path dict = caseDir / "system" / "createParticlesDict";
    setEntry(dict, "pistonFace", "1.04");
    setEntry(dict, "depth", "0.30");
    setEntry(dict, "tankHeight", "0.56");
    const fs::path control = caseDir / "system" / "controlDict";
    setEntry(control, "endTime", endTime);
    setEntry(control, "deltaT", "0.002");
    setEntry(control, "maxDeltaT", "0.002");
    setEntry(control, "writeInterval", writeInterval);
    return caseDir;
}

fs::path coarseDamBreak3D(const std::string& name, const std::string& endTime,
                          const std::string& writeInterval)
{
    const fs::path caseDir = copyTutorial("damBreak3D", name);
    setEntry(caseDir / "constant" / "particleProperties", "L0", "0.05");
    const fs::path regions = caseDir / "system" / "createParticlesDict";
    setEntry(regions, "tankStart", "0.02");  // 3.22 - 64 L0
    setEntry(regions, "waterStart", "1.97"); // 3.22 - 25 L0
    setEntry(regions, "tankHeight", "0.6");
    const fs::path control = caseDir / "system" / "controlDict";
    setEntry(control, "endTime", endTime);
    setEntry(control, "writeInterval", writeInterval);
    setEntry(control, "maxDeltaT", "0.004");
    return caseDir;
}

std::string readText(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string quoted(const fs::path& path)
{
    std::string text(1, '\'');
    text += path.string();
    text += '\'';
    return text;
}

CommandResult runCommand(const std::string& command, const fs::path& log)
{
    const std::string full = "(" + command + ") > '" + log.string() + "' 2>&1";
    const int status = std::system(full.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(log)};
}

void setEntry(const fs::path& file, const std::string& keyword, const std::string& value)
{
    std::string text = readText(file);
    const std::regex line("(^|\\n)([ \\t]*" + keyword + "[ \\t]+)([^;\\n]*);");
    std::smatch m;
    if (!std::regex_search(text, m, line))
        throw std::runtime_error("keyword " + keyword + " not found in " + file.string());
    text.replace(static_cast<std::size_t>(m.position(3)), static_cast<std::size_t>(m.length(3)), value);
    std::ofstream(file, std::ios::binary) << text;
}

int runApplication(const fs::path& caseDir, const std::string& application,
                   const std::string& arguments, const std::string& environment)
{
    const std::string command = environment + " " + std::string(MPS_BIN_DIR) + "/" +
                                application + " -case '" + caseDir.string() + "' " +
                                arguments + " >> '" +
                                (caseDir / ("log." + application)).string() + "' 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int runAndSignal(const fs::path& caseDir, const std::string& signal, const std::string& delay,
                 const std::string& logName, const std::string& environment)
{
    const std::string command = "cd '" + caseDir.string() + "' && (" + environment + " " +
                                std::string(MPS_BIN_DIR) + "/mpsFoam > log." + logName +
                                " 2>&1 & pid=$!; sleep " + delay + "; kill -" + signal +
                                " $pid; wait $pid; echo $? > status." + logName +
                                ") 2> /dev/null";
    std::system(command.c_str());
    return std::stoi(readText(caseDir / ("status." + logName)));
}

ProbeSeries readProbes(const fs::path& file)
{
    ProbeSeries series;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        std::replace(line.begin(), line.end(), '(', ' '); // vector fields: (x y z)
        std::replace(line.begin(), line.end(), ')', ' ');
        std::istringstream s(line);
        scalar t;
        s >> t;
        std::vector<scalar> row;
        for (scalar v; s >> v;) row.push_back(v);
        series.time.push_back(t);
        series.values.push_back(row);
    }
    return series;
}

std::pair<scalar, scalar> ProbeSeries::statistics(std::size_t k, scalar from) const
{
    scalar sum = 0, sum2 = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < time.size(); ++i)
    {
        if (time[i] <= from) continue;
        sum += values[i][k];
        sum2 += values[i][k] * values[i][k];
        ++count;
    }
    if (count == 0) return {0, 0};
    const scalar mean = sum / count;
    return {mean, std::sqrt(std::max(0.0, sum2 / count - mean * mean))};
}

std::vector<std::vector<scalar>> readCsv(const fs::path& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file.string());
    std::vector<std::vector<scalar>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::vector<scalar> row;
        std::stringstream fields(line);
        std::string field;
        try
        {
            while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
        }
        catch (const std::invalid_argument&)
        {
            continue; // the header
        }
        rows.push_back(row);
    }
    return rows;
}

scalar interpolate(const std::vector<scalar>& xs, const std::vector<scalar>& ys, scalar x0)
{
    if (x0 <= xs.front()) return ys.front();
    for (std::size_t k = 1; k < xs.size(); ++k)
        if (x0 <= xs[k])
            return ys[k - 1] + (ys[k] - ys[k - 1]) * (x0 - xs[k - 1]) / (xs[k] - xs[k - 1]);
    return ys.back();
}

std::map<std::string, std::vector<BodyState>> floatingBodyLog(const fs::path& log)
{
    const std::regex report(R"(^Floating body (\S+): centre of mass \(\s*(\S+)\s+(\S+)\s+(\S+)\s*\), )"
                            R"(velocity \(\s*(\S+)\s+(\S+)\s+(\S+)\s*\), turned (\S+) deg about z)");
    std::map<std::string, std::vector<BodyState>> states;
    std::istringstream in(readText(log));
    scalar t = 0;
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
    {
        if (line.rfind("Time = ", 0) == 0)
        {
            t = std::stod(line.substr(7));
            continue;
        }
        if (!std::regex_search(line, m, report)) continue;
        std::vector<BodyState>& s = states[m[1]];
        if (!s.empty() && s.back().t == t) s.pop_back();
        s.push_back({t, Vector(std::stod(m[2]), std::stod(m[3]), std::stod(m[4])),
                     Vector(std::stod(m[5]), std::stod(m[6]), std::stod(m[7])), std::stod(m[8])});
    }
    return states;
}

} // namespace mps::test
