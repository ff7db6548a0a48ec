// Dictionary syntax and the exact error messages users see.

#include "core/Error.hpp"
#include "io/Dictionary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using mps::FatalIOError;
using mps::Vector;
using mps::io::Dictionary;

namespace {

Dictionary parse(const std::string& text)
{
    return Dictionary::parse(text, "case/system/testDict", "system/testDict");
}

/// The report of the FatalIOError that f throws.
template <class F> std::string errorOf(F&& f)
{
    try
    {
        f();
    }
    catch (const FatalIOError& e)
    {
        return e.report();
    }
    return "no error";
}

std::filesystem::path scratch(const std::string& name)
{
    auto dir = std::filesystem::path(MPS_TEST_TMP) / "dictionary" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

void writeFile(const std::filesystem::path& p, const std::string& text)
{
    std::ofstream(p) << text;
}

} // namespace

TEST(Dictionary, keywordsValuesAndHeader)
{
    const Dictionary d = parse(R"(
FoamFile { version 2.0; format ascii; class dictionary; object testDict; }
endTime     2;      // a comment
deltaT      5e-4;   /* a block
                       comment */
solver      PCG;
name        "quoted string";
adjust      yes;
)");
    EXPECT_EQ(d.get<mps::label>("endTime"), 2);
    EXPECT_DOUBLE_EQ(d.get<mps::scalar>("deltaT"), 5e-4);
    EXPECT_EQ(d.get<mps::word>("solver"), "PCG");
    EXPECT_EQ(d.get<mps::word>("name"), "quoted string");
    EXPECT_TRUE(d.get<bool>("adjust"));
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"endTime", "deltaT", "solver", "name", "adjust"}));
    EXPECT_EQ(d.subDict("FoamFile").get<mps::word>("class"), "dictionary");
}

TEST(Dictionary, nestedDictionariesAndDefaults)
{
    const Dictionary d = parse("pressure { solver PCG; inner { tolerance 1e-9; } }");
    const Dictionary& p = d.subDict("pressure");
    EXPECT_EQ(p.name(), "system/testDict/pressure");
    EXPECT_DOUBLE_EQ(p.subDict("inner").get<mps::scalar>("tolerance"), 1e-9);
    EXPECT_EQ(p.getOrDefault<mps::label>("maxIter", 1000), 1000);
    EXPECT_FALSE(d.found("missing"));
}

TEST(Dictionary, listsOfScalarsVectorsAndCountedLists)
{
    const Dictionary d = parse(R"(
values      (1 2.5 -3);
counted     3(4 5 6);
points      ((0 0 0) (3.22 0.16 0));
nested      2((1 2 3) (4 5 6));
words       (p U);
point       (1 2 3);
)");
    EXPECT_EQ(d.get<std::vector<mps::scalar>>("values"), (std::vector<mps::scalar>{1, 2.5, -3}));
    EXPECT_EQ(d.get<std::vector<mps::label>>("counted"), (std::vector<mps::label>{4, 5, 6}));
    const auto points = d.get<std::vector<Vector>>("points");
    ASSERT_EQ(points.size(), 2u);
    EXPECT_EQ(points[1], Vector(3.22, 0.16, 0));
    EXPECT_EQ(d.get<std::vector<Vector>>("nested")[1], Vector(4, 5, 6));
    EXPECT_EQ(d.get<std::vector<mps::word>>("words"), (std::vector<mps::word>{"p", "U"}));
    EXPECT_EQ(d.get<Vector>("point"), Vector(1, 2, 3));
}

TEST(Dictionary, dimensionedEntries)
{
    const Dictionary d = parse(R"(
nu      [0 2 -1 0 0 0 0] 1e-06;
rho     rho [1 -3 0 0 0 0 0] 1000;
g       [0 1 -2 0 0 0 0] (0 -9.81 0);
)");
    EXPECT_DOUBLE_EQ(d.get<mps::scalar>("nu"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<mps::scalar>("rho"), 1000);
    EXPECT_EQ(d.get<Vector>("g"), Vector(0, -9.81, 0));
}

TEST(Dictionary, macroExpansionFromSameAndEnclosingDictionaries)
{
    const Dictionary d = parse(R"(
width   0.5;
height  0.7;
box     { min (0 0 0); max ($width $height 0); H $height; }
coeffs  { beta 0.97; }
copy    $coeffs;
merged  { $coeffs; alpha 0.2; }
scoped  $coeffs.beta;
)");
    EXPECT_EQ(d.subDict("box").get<Vector>("max"), Vector(0.5, 0.7, 0));
    EXPECT_DOUBLE_EQ(d.subDict("box").get<mps::scalar>("H"), 0.7);
    EXPECT_DOUBLE_EQ(d.subDict("copy").get<mps::scalar>("beta"), 0.97);
    EXPECT_DOUBLE_EQ(d.subDict("merged").get<mps::scalar>("beta"), 0.97);
    EXPECT_DOUBLE_EQ(d.subDict("merged").get<mps::scalar>("alpha"), 0.2);
    EXPECT_DOUBLE_EQ(d.get<mps::scalar>("scoped"), 0.97);
}

TEST(Dictionary, includeRelativeToTheIncludingFile)
{
    const auto dir = scratch("include");
    std::filesystem::create_directories(dir / "sub");
    writeFile(dir / "main", "#include \"sub/part\"\nafter 2;\n");
    writeFile(dir / "sub" / "part", "#include \"leaf\"\npart 1;\n");
    writeFile(dir / "sub" / "leaf", "leaf 0;\n");
    const Dictionary d = Dictionary::read(dir / "main", "main");
    EXPECT_EQ(d.get<mps::label>("leaf"), 0);
    EXPECT_EQ(d.get<mps::label>("part"), 1);
    EXPECT_EQ(d.get<mps::label>("after"), 2);
}

TEST(Dictionary, laterEntriesOverrideAndSubDictionariesMerge)
{
    const Dictionary d = parse("a 1; a 2; s { x 1; y 2; } s { y 3; }");
    EXPECT_EQ(d.get<mps::label>("a"), 2);
    EXPECT_EQ(d.subDict("s").get<mps::label>("x"), 1);
    EXPECT_EQ(d.subDict("s").get<mps::label>("y"), 3);
}

TEST(DictionaryErrors, missingKeyword)
{
    const Dictionary d = parse("startTime 0;\ndeltaT 0.001;\n");
    EXPECT_EQ(errorOf([&] { d.get<mps::scalar>("endTime"); }),
              "\n--> FATAL IO ERROR: keyword endTime is undefined in dictionary "
              "\"system/testDict\"\n    file: case/system/testDict, line 2\n");
}

TEST(DictionaryErrors, wrongType)
{
    const Dictionary d = parse("a 1;\ndeltaT fast;\n");
    EXPECT_EQ(errorOf([&] { d.get<mps::scalar>("deltaT"); }),
              "\n--> FATAL IO ERROR: wrong token type for keyword deltaT in dictionary "
              "\"system/testDict\": expected scalar, found word 'fast'\n"
              "    file: case/system/testDict, line 2\n");
    EXPECT_EQ(errorOf([&] { d.get<Vector>("a"); }),
              "\n--> FATAL IO ERROR: wrong token type for keyword a in dictionary "
              "\"system/testDict\": expected vector (x y z), found number 1\n"
              "    file: case/system/testDict, line 1\n");
}

TEST(DictionaryErrors, unknownModelWordListsTheValidOnes)
{
    const Dictionary d = parse("pressure\n{\n    solver PCGG;\n}\n");
    EXPECT_EQ(errorOf([&] { d.subDict("pressure").getWord("solver", {"PCG", "CHOLMOD"}); }),
              "\n--> FATAL IO ERROR: Unknown solver 'PCGG' in dictionary "
              "\"system/testDict/pressure\"\n\nValid solver words are :\n2\n(\n    PCG\n"
              "    CHOLMOD\n)\n\n    file: case/system/testDict, line 3\n");
}

TEST(DictionaryErrors, unterminatedBrace)
{
    EXPECT_EQ(errorOf([] { parse("a 1;\nsolvers\n{\n    p { solver PCG; }\n"); }),
              "\n--> FATAL IO ERROR: unexpected end of file: unterminated '{' opened at line 3 "
              "(dictionary \"system/testDict/solvers\")\n    file: case/system/testDict, line 3\n");
}

TEST(DictionaryErrors, unterminatedCommentAndString)
{
    EXPECT_EQ(errorOf([] { parse("a 1;\n/* never closed\nb 2;\n"); }),
              "\n--> FATAL IO ERROR: unterminated block comment '/*' opened at line 2\n"
              "    file: case/system/testDict, line 2\n");
    EXPECT_EQ(errorOf([] { parse("a \"open;\nb 2;\n"); }),
              "\n--> FATAL IO ERROR: unterminated string opened at line 1\n"
              "    file: case/system/testDict, line 1\n");
}

TEST(DictionaryErrors, missingSemicolon)
{
    EXPECT_EQ(errorOf([] { parse("s\n{\n    a 1\n}\n"); }),
              "\n--> FATAL IO ERROR: missing ';' after the value of keyword a in dictionary "
              "\"system/testDict/s\"\n    file: case/system/testDict, line 4\n");
}

TEST(DictionaryErrors, includeCycle)
{
    const auto dir = scratch("cycle");
    writeFile(dir / "a", "x 1;\n#include \"b\"\n");
    writeFile(dir / "b", "#include \"a\"\n");
    const std::string a = std::filesystem::weakly_canonical(dir / "a").string();
    const std::string b = std::filesystem::weakly_canonical(dir / "b").string();
    EXPECT_EQ(errorOf([&] { Dictionary::read(dir / "a", "a"); }),
              "\n--> FATAL IO ERROR: #include cycle: \"" + a + "\" includes \"" + b +
                  "\" includes \"" + a + "\"\n    file: " + (dir / "b").string() + ", line 1\n");
}

TEST(DictionaryErrors, missingIncludeFile)
{
    const auto dir = scratch("missingInclude");
    writeFile(dir / "a", "x 1;\n#include \"nowhere\"\n");
    EXPECT_EQ(errorOf([&] { Dictionary::read(dir / "a", "a"); }),
              "\n--> FATAL IO ERROR: cannot open include file \"" + (dir / "nowhere").string() +
                  "\"\n    file: " + (dir / "a").string() + ", line 2\n");
}

TEST(DictionaryErrors, undefinedMacro)
{
    EXPECT_EQ(errorOf([] { parse("a 1;\nb $c;\n"); }),
              "\n--> FATAL IO ERROR: cannot expand $c: keyword c is undefined in dictionary "
              "\"system/testDict\" and its enclosing dictionaries\n"
              "    file: case/system/testDict, line 2\n");
}

TEST(DictionaryErrors, badListAndExcessTokens)
{
    const Dictionary d = parse("v (1 2);\nl 3(1 2);\ne 1 2;\n");
    EXPECT_EQ(errorOf([&] { d.get<Vector>("v"); }),
              "\n--> FATAL IO ERROR: wrong token type for keyword v in dictionary "
              "\"system/testDict\": expected vector (x y z), found punctuation ')'\n"
              "    file: case/system/testDict, line 1\n");
    EXPECT_EQ(errorOf([&] { d.get<std::vector<mps::scalar>>("l"); }),
              "\n--> FATAL IO ERROR: list size 3 of keyword l in dictionary \"system/testDict\" "
              "does not match its 2 elements\n    file: case/system/testDict, line 2\n");
    EXPECT_EQ(errorOf([&] { d.get<mps::scalar>("e"); }),
              "\n--> FATAL IO ERROR: excess tokens in the value of keyword e in dictionary "
              "\"system/testDict\": found number 2\n    file: case/system/testDict, line 3\n");
}
