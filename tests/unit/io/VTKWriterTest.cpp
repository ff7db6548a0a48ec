// The .vtp files read back with VTK's own reader; the .pvd lists every write and is named
// by the case directory.

#include "io/Case.hpp"
#include "io/VTKWriter.hpp"

#include <gtest/gtest.h>

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using namespace mps;

TEST(VTKWriter, polyDataReadsBackWithEveryArray)
{
    const auto root = fs::path(MPS_TEST_TMP) / "vtk" / "damBreak";
    fs::remove_all(root);
    fs::create_directories(root);
    ParticleSet p;
    for (int i = 0; i < 5; ++i) p.add(Vector(0.01 * i, 0.02, 0), ParticleType::fluid, i);
    p.type[4] = ParticleType::inactive;
    p.pressure[2] = 123.5;

    io::VTKWriter writer(root, 0);
    writer.write(p, 0.0, 0);
    writer.write(p, 0.05, 100);
    writer.write(p, 0.1, 200);

    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((root / "VTK" / "damBreak_100.vtp").c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    EXPECT_EQ(data->GetNumberOfPoints(), 4); // the inactive particle is left out
    EXPECT_EQ(data->GetNumberOfVerts(), 4);
    for (const char* name : {"p", "U", "n", "type", "id", "freeSurface"})
        EXPECT_NE(data->GetPointData()->GetArray(name), nullptr) << name;
    EXPECT_EQ(data->GetPointData()->GetArray("U")->GetNumberOfComponents(), 3);
    EXPECT_DOUBLE_EQ(data->GetPointData()->GetArray("p")->GetTuple1(2), 123.5);

    std::ifstream in(root / "VTK" / "damBreak.pvd");
    const std::string text(std::istreambuf_iterator<char>(in), {});
    const std::regex item("<DataSet timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
    std::vector<std::string> files;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), item); it != std::sregex_iterator(); ++it)
        files.push_back((*it)[1].str() + " " + (*it)[2].str());
    EXPECT_EQ(files, (std::vector<std::string>{"0 damBreak_0.vtp", "0.05 damBreak_100.vtp",
                                               "0.1 damBreak_200.vtp"}));

    // a restart from 0.05 keeps the series up to there and continues it
    io::VTKWriter restarted(root, 0.05);
    restarted.write(p, 0.07, 140);
    std::ifstream again(root / "VTK" / "damBreak.pvd");
    const std::string text2(std::istreambuf_iterator<char>(again), {});
    EXPECT_NE(text2.find("damBreak_140.vtp"), std::string::npos);
    EXPECT_EQ(text2.find("damBreak_200.vtp"), std::string::npos);
}

TEST(VTKWriter, threeDimensionalPositionsAndVelocitiesReadBack)
{
    const auto root = fs::path(MPS_TEST_TMP) / "vtk" / "box3D";
    fs::remove_all(root);
    fs::create_directories(root);
    ParticleSet p;
    for (int i = 0; i < 8; ++i)
    {
        p.add(Vector(0.01 * (i % 2), 0.01 * ((i / 2) % 2), 0.01 * (i / 4) + 0.5),
              i == 7 ? ParticleType::wall : ParticleType::fluid, i);
        p.velocity.back() = Vector(0.1 * i, -0.2 * i, 0.3 * i);
    }
    io::VTKWriter(root, 0).write(p, 0.0, 0);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((root / "VTK" / "box3D_0.vtp").c_str());
    reader->Update();
    vtkPolyData* data = reader->GetOutput();
    ASSERT_EQ(data->GetNumberOfPoints(), 8);
    for (vtkIdType k = 0; k < 8; ++k)
    {
        double r[3], u[3];
        data->GetPoint(k, r);
        data->GetPointData()->GetArray("U")->GetTuple(k, u);
        const int i = static_cast<int>(data->GetPointData()->GetArray("id")->GetTuple1(k));
        for (int d = 0; d < 3; ++d)
        {
            EXPECT_NEAR(r[d], p.position[i][d], 1e-6) << "particle " << i << ", component " << d;
            EXPECT_NEAR(u[d], p.velocity[i][d], 1e-6) << "particle " << i << ", component " << d;
        }
    }
}

TEST(VTKWriter, seriesIsNamedByTheCaseDirectoryWhateverPathNamesIt)
{
    const auto root = fs::path(MPS_TEST_TMP) / "vtk" / "namedCase";
    const auto link = fs::path(MPS_TEST_TMP) / "vtk" / "linkToNamedCase";
    fs::remove_all(root);
    fs::remove(link);
    fs::create_directories(root);
    fs::create_directory_symlink(root, link);
    ParticleSet p;
    p.add(Vector(0, 0, 0), ParticleType::fluid, 0);
    // "-case .", "-case dir/", "-case dir/./" and a link all name the directory itself
    const fs::path here = fs::current_path();
    fs::current_path(root);
    const std::vector<fs::path> spellings = {".", root.string() + "/", root / ".", link};
    for (const fs::path& spelling : spellings)
    {
        fs::remove_all(root / "VTK");
        const io::VTKWriter writer(spelling, 0);
        EXPECT_EQ(writer.pvdPath().filename(), "namedCase.pvd") << spelling;
        const io::Case caseDir(spelling);
        EXPECT_EQ(caseDir.name(), "namedCase") << spelling;
        EXPECT_TRUE(caseDir.root().has_filename()) << spelling << ": " << caseDir.root();
    }
    io::VTKWriter(".", 0).write(p, 0, 0);
    fs::current_path(here);
    EXPECT_TRUE(fs::exists(root / "VTK" / "namedCase.pvd"));
    EXPECT_TRUE(fs::exists(root / "VTK" / "namedCase_0.vtp"));
    EXPECT_FALSE(fs::exists(root / "VTK" / ".pvd"));
}
