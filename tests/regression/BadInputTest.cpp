// The bad-input corpus (tests/badInput/corpus): every malformed case exits with status 1 and
// a message naming the file and what is wrong; none crashes, hangs or leaves output behind.

#include "CaseRunner.hpp"
#include "io/Time.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace mps;

namespace {

struct Operation
{
    std::string kind;                 // edit, remove, truncate, prepare
    std::vector<std::string> fields;  // separated by " | "
};

struct BadCase
{
    std::string name;
    std::vector<Operation> operations;
    std::string application;
    std::string expect;
};

/// gtest prints a case by its name.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

std::string trim(const std::string& s)
{
    const auto a = s.find_first_not_of(' ');
    const auto b = s.find_last_not_of(' ');
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> splitFields(const std::string& s)
{
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true)
    {
        const auto bar = s.find(" | ", start);
        fields.push_back(trim(s.substr(start, bar - start)));
        if (bar == std::string::npos) break;
        start = bar + 3;
    }
    return fields;
}

std::vector<BadCase> readCorpus()
{
    std::vector<BadCase> cases;
    std::ifstream in(fs::path(MPS_SOURCE_DIR) / "tests" / "badInput" / "corpus");
    for (std::string line; std::getline(in, line);)
    {
        if (line.empty() || line[0] == '#') continue;
        const auto colon = line.find(':');
        const std::string key = line.substr(0, colon);
        const std::string value = line.substr(colon + 2);
        if (key == "case")
            cases.push_back({value, {}, "", ""});
        else if (key == "run")
            cases.back().application = value;
        else if (key == "expect")
            cases.back().expect = value;
        else
            cases.back().operations.push_back({key, splitFields(value)});
    }
    return cases;
}

/// The coarse hydrostatic case with its 0/ written in ASCII, made once.
const fs::path& baseCase()
{
    static const fs::path base = [] {
        const fs::path dir = test::copyTutorial("hydrostatic", "badInput-base");
        test::setEntry(dir / "constant" / "particleProperties", "L0", "0.05");
        test::setEntry(dir / "system" / "controlDict", "endTime", "0.01");
        test::setEntry(dir / "system" / "controlDict", "deltaT", "0.005");
        test::setEntry(dir / "system" / "controlDict", "writeInterval", "0.005");
        test::setEntry(dir / "system" / "controlDict", "writeFormat", "ascii");
        if (test::runApplication(dir, "createParticles") != 0)
            throw std::runtime_error("the base case of the bad-input corpus does not run");
        return dir;
    }();
    return base;
}

/// Run an application with a time limit; the exit status (124 for a hang, 128+n for a crash).
int runLimited(const fs::path& caseDir, const std::string& application)
{
    const std::string command = "timeout 60 " + std::string(MPS_BIN_DIR) + "/" + application +
                                " -case '" + caseDir.string() + "' > '" +
                                (caseDir / "log.test").string() + "' 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void apply(const fs::path& dir, const Operation& op)
{
    const fs::path file = dir / op.fields.at(0);
    if (op.kind == "edit")
    {
        std::string text = test::readText(file);
        std::smatch m;
        const std::regex pattern(op.fields.at(1));
        ASSERT_TRUE(std::regex_search(text, m, pattern)) << op.fields[1] << " not in " << file;
        std::string replacement = op.fields.size() > 2 ? op.fields[2] : "";
        replacement = std::regex_replace(replacement, std::regex("\\\\n"), "\n");
        text = m.prefix().str() + m.format(replacement) + m.suffix().str();
        std::ofstream(file, std::ios::binary) << text;
    }
    else if (op.kind == "write")
        std::ofstream(file, std::ios::binary)
            << std::regex_replace(op.fields.at(1), std::regex("\\\\n"), "\n");
    else if (op.kind == "remove")
        fs::remove_all(file);
    else if (op.kind == "truncate")
        fs::resize_file(file, std::stoul(op.fields.at(1)));
    else if (op.kind == "prepare")
        ASSERT_EQ(test::runApplication(dir, op.fields.at(0)), 0);
    else
        FAIL() << "unknown corpus operation " << op.kind;
}

} // namespace

class RegressionBadInput : public ::testing::TestWithParam<BadCase>
{
};

TEST_P(RegressionBadInput, exitsWithOneClearMessage)
{
    const BadCase& c = GetParam();
    const fs::path dir = fs::path(MPS_TEST_TMP) / "tutorials" / ("badInput-" + c.name);
    fs::remove_all(dir);
    fs::copy(baseCase(), dir, fs::copy_options::recursive);
    fs::remove(dir / "log.createParticles");
    for (const auto& op : c.operations)
    {
        apply(dir, op);
        if (HasFatalFailure()) return;
    }
    if (c.application == "createParticles") fs::remove_all(dir / "0");
    const auto timesBefore = io::Time::listTimes(dir).size();

    const int status = runLimited(dir, c.application);
    const std::string log = test::readText(dir / "log.test");
    EXPECT_EQ(status, 1) << log;
    EXPECT_NE(log.find(c.expect), std::string::npos) << log;
    EXPECT_NE(log.find("FATAL"), std::string::npos) << log;
    // the message names the file the defect is in
    const auto defect = std::find_if(c.operations.rbegin(), c.operations.rend(),
                                     [](const Operation& op) { return op.kind != "prepare"; });
    ASSERT_NE(defect, c.operations.rend());
    const std::string file = fs::path(defect->fields.at(0)).filename().string();
    EXPECT_NE(log.find(file), std::string::npos) << "no mention of " << file << "\n" << log;
    EXPECT_EQ(io::Time::listTimes(dir).size(), timesBefore) << "partial output";
    EXPECT_FALSE(fs::exists(dir / "VTK"));
    EXPECT_FALSE(fs::exists(dir / "postProcessing"));
}

INSTANTIATE_TEST_SUITE_P(Corpus, RegressionBadInput, ::testing::ValuesIn(readCorpus()),
                         [](const auto& info) { return info.param.name; });

// every case of the corpus is read (a case lost to a parsing slip, or dropped, fails here):
// a case added or removed changes this number and the README's with it
TEST(RegressionBadInputCorpus, holdsSeventyThreeCases) { EXPECT_EQ(readCorpus().size(), 73u); }
