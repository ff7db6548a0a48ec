// Field files and time directories round-trip in ASCII and binary; defects are reported.

#include "core/Error.hpp"
#include "io/FieldIO.hpp"
#include "io/TimeDirectory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace mps;

namespace {

fs::path scratch(const std::string& name)
{
    auto dir = fs::path(MPS_TEST_TMP) / "fieldIO" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

ParticleSet sampleParticles()
{
    ParticleSet p;
    p.add(Vector(0.1, 0.2, 0), ParticleType::fluid, 7);
    p.add(Vector(1.0 / 3.0, -2e-7, 0), ParticleType::wall, 3);
    p.add(Vector(5, 6, 0), ParticleType::dummy, 11);
    p.velocity[0] = Vector(0.5, -1.25, 0);
    p.pressure[0] = 4414.5;
    p.pressure[1] = 1.0 / 7.0;
    p.numberDensity[0] = 6.54;
    p.freeSurface[2] = 1;
    return p;
}

std::string readText(const fs::path& p)
{
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

class FieldRoundTrip : public ::testing::TestWithParam<io::WriteFormat>
{
};

TEST_P(FieldRoundTrip, timeDirectoryKeepsEveryFieldExactly)
{
    const auto root = scratch(GetParam() == io::WriteFormat::ascii ? "ascii" : "binary");
    const ParticleSet p = sampleParticles();
    io::writeTimeDirectory(root, "0.5", p, {0.5, 1000, 5e-4}, GetParam(), 8);
    const ParticleSet q = io::readTimeDirectory(root, "0.5");
    ASSERT_EQ(q.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(q.position[i], p.position[i]);
        EXPECT_EQ(q.velocity[i], p.velocity[i]);
        EXPECT_EQ(q.pressure[i], p.pressure[i]);
        EXPECT_EQ(q.type[i], p.type[i]);
        EXPECT_EQ(q.id[i], p.id[i]);
        EXPECT_EQ(q.freeSurface[i], p.freeSurface[i]);
    }
    const auto state = io::readTimeState(root, "0.5", 0);
    EXPECT_EQ(state.value, 0.5);
    EXPECT_EQ(state.index, 1000);
    EXPECT_EQ(state.deltaT, 5e-4);
    EXPECT_FALSE(fs::exists(root / ".0.5.writing"));
    // no density (the semi-implicit scheme's particles): no rho file
    EXPECT_FALSE(fs::exists(root / "0.5" / "rho"));
    EXPECT_FALSE(q.hasDensity());
}

// The weakly compressible scheme's density is written as rho and read back to the last bit.
TEST_P(FieldRoundTrip, theDensityIsWrittenAsRhoAndReadBackExactly)
{
    const auto root = scratch(GetParam() == io::WriteFormat::ascii ? "asciiRho" : "binaryRho");
    ParticleSet p = sampleParticles();
    p.density = {1000.0 + 1.0 / 3.0, 999.87654321987654, 1000};
    io::writeTimeDirectory(root, "0.5", p, {0.5, 1000, 5e-4}, GetParam(), 8);
    ASSERT_TRUE(fs::exists(root / "0.5" / "rho"));
    const ParticleSet q = io::readTimeDirectory(root, "0.5");
    ASSERT_EQ(q.density.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(q.density[i], p.density[i]);
}

INSTANTIATE_TEST_SUITE_P(Formats, FieldRoundTrip,
                         ::testing::Values(io::WriteFormat::ascii, io::WriteFormat::binary));

TEST(FieldIO, headerIsOpenFoamStyle)
{
    const auto root = scratch("header");
    io::writeField(root / "p", "0", scalarField{1, 2}, io::WriteFormat::ascii, 6);
    const std::string text = readText(root / "p");
    EXPECT_NE(text.find("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                        "    class       scalarField;\n    location    \"0\";\n"
                        "    object      p;\n}"),
              std::string::npos);
    EXPECT_NE(text.find("2\n(\n1\n2\n)\n"), std::string::npos);
}

namespace {
std::string errorOf(const fs::path& file)
{
    try
    {
        io::readVectorField(file);
    }
    catch (const FatalIOError& e)
    {
        return e.message() + " @" + std::to_string(e.line());
    }
    return "no error";
}
} // namespace

TEST(FieldIO, truncatedAsciiFieldNamesTheLine)
{
    const auto root = scratch("truncated");
    io::writeField(root / "U", "0", vectorField(3, Vector(1, 2, 3)), io::WriteFormat::ascii, 6);
    std::string text = readText(root / "U");
    text = text.substr(0, text.find("(1 2 3)\n(1 2 3)") + 8);
    std::ofstream(root / "U", std::ios::binary) << text;
    EXPECT_EQ(errorOf(root / "U"), "unexpected end of file: expected '(' opening vector 1 @17");
}

TEST(FieldIO, truncatedBinaryField)
{
    const auto root = scratch("truncatedBinary");
    io::writeField(root / "U", "0", vectorField(3, Vector(1, 2, 3)), io::WriteFormat::binary, 6);
    std::string text = readText(root / "U");
    const auto open = text.find("3\n(");
    std::ofstream(root / "U", std::ios::binary) << text.substr(0, open + 3 + 40);
    EXPECT_EQ(errorOf(root / "U"),
              "truncated binary field: expected 3 values, the file ends early @15");
}

TEST(FieldIO, binaryDataUnderAnAsciiHeaderIsAnError)
{
    const auto root = scratch("binaryAsAscii");
    io::writeField(root / "U", "0", vectorField(2, Vector(0.25, 2, 3)), io::WriteFormat::binary, 6);
    std::string text = readText(root / "U");
    text.replace(text.find("binary"), 6, "ascii ");
    std::ofstream(root / "U", std::ios::binary) << text;
    EXPECT_NE(errorOf(root / "U").find("expected '(' opening vector 0"), std::string::npos);
}

TEST(FieldIO, wrongClassAndMismatchedLengths)
{
    const auto root = scratch("mismatch");
    io::writeTimeDirectory(root, "0", sampleParticles(), {}, io::WriteFormat::ascii, 6);
    io::writeField(root / "0" / "p", "0", scalarField{1, 2}, io::WriteFormat::ascii, 6);
    try
    {
        io::readTimeDirectory(root, "0");
        FAIL() << "no error";
    }
    catch (const FatalIOError& e)
    {
        EXPECT_EQ(e.message(), "field p has 2 values but position has 3");
        EXPECT_EQ(e.file(), (root / "0" / "p").string());
    }
    io::writeField(root / "0" / "U", "0", scalarField{1, 2, 3}, io::WriteFormat::ascii, 6);
    EXPECT_EQ(errorOf(root / "0" / "U"), "field file has class scalarField, expected vectorField @8");
}
