// solidBodyMotionFunction tabulated6DoFMotion; tabulated6DoFMotionCoeffs { CofG (x y z);
// timeDataFileName "constant/motion.dat"; outOfBounds error; }: the displacement d(t) of the
// part and its rotation angles (degrees, about x, y and z: R = Rx Ry Rz, OpenFOAM's XYZ order)
// about CofG, read from a table:
//   - OpenFOAM's format (any extension but .csv): N ( (t ((dx dy dz) (rx ry rz))) ... );
//   - CSV (.csv): comma-separated rows, '#' lines and a first row of names skipped, the
//     columns of each quantity given by csvColumns { t 0; rz 1; } (t required; dx dy dz rx
//     ry rz as needed, the others zero).
// Between the rows each quantity follows the cubic through the rows' values whose slopes are
// the central differences of the neighbouring rows (one-sided at the ends): the positions pass
// through the table, the velocity is continuous and the acceleration finite (a linear
// interpolation would make it zero between rows and infinite at them). Outside the table's
// times, outOfBounds says what to do: error (the default: a FatalError naming the time),
// clamp (the first or last row, at rest), repeat (the table as a period).

#include "motion/MotionFunction.hpp"

#include "core/Error.hpp"
#include "io/Token.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace mps::motion {

namespace {

constexpr int quantities = 6;  // dx dy dz rx ry rz
const std::array<const char*, quantities> names{"dx", "dy", "dz", "rx", "ry", "rz"};

struct Table
{
    std::vector<scalar> time;
    std::vector<std::array<scalar, quantities>> value;
    std::vector<int> line;
};

std::string readText(const std::filesystem::path& file, const io::Dictionary& coeffs, int line)
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        coeffs.fatal("cannot open the motion table " + file.string(), line);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

/// N ( (t ((dx dy dz) (rx ry rz))) ... ), by the tokenizer of the dictionaries.
Table readOpenFOAMTable(const std::string& text, const std::string& file)
{
    const std::vector<io::Token> tokens = io::tokenize(text, file);
    std::size_t k = 0;
    auto fail = [&](const std::string& expected) -> void {
        const int line = k < tokens.size() ? tokens[k].line : (tokens.empty() ? 1 : tokens.back().line);
        throw FatalIOError("motion table " + file + ": expected " + expected +
                               (k < tokens.size() ? ", found " + tokens[k].describe() : ", found the end"),
                           file, line);
    };
    auto punctuation = [&](char c) {
        if (k >= tokens.size() || !tokens[k].isPunctuation(c)) fail(std::string("'") + c + "'");
        ++k;
    };
    auto number = [&]() {
        if (k >= tokens.size() || tokens[k].kind != io::Token::Kind::number) fail("a number");
        return tokens[k++].number;
    };
    Table table;
    if (k < tokens.size() && tokens[k].kind == io::Token::Kind::number) ++k;  // the row count
    punctuation('(');
    while (k < tokens.size() && !tokens[k].isPunctuation(')'))
    {
        const int line = tokens[k].line;
        punctuation('(');
        const scalar t = number();
        std::array<scalar, quantities> row{};
        punctuation('(');
        for (int part = 0; part < 2; ++part)
        {
            punctuation('(');
            for (int c = 0; c < 3; ++c) row[3 * part + c] = number();
            punctuation(')');
        }
        punctuation(')');
        punctuation(')');
        table.time.push_back(t);
        table.value.push_back(row);
        table.line.push_back(line);
    }
    punctuation(')');
    return table;
}

/// Comma-separated rows; columns[q] is the column of quantity q (-1: none), timeColumn t's.
Table readCsvTable(const std::string& text, const std::string& file, int timeColumn,
                   const std::array<int, quantities>& columns)
{
    Table table;
    std::istringstream in(text);
    std::string row;
    int line = 0;
    bool named = false;
    int needed = timeColumn;
    for (int c : columns) needed = std::max(needed, c);
    while (std::getline(in, row))
    {
        ++line;
        if (row.empty() || row[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream cellStream(row);
        for (std::string cell; std::getline(cellStream, cell, ',');) cells.push_back(cell);
        std::vector<double> values;
        bool numeric = true;
        for (const std::string& cell : cells)
        {
            double v = 0;
            bool integer = false;
            std::string trimmed = cell;
            trimmed.erase(0, trimmed.find_first_not_of(" \t\r"));
            trimmed.erase(trimmed.find_last_not_of(" \t\r") + 1);
            numeric = numeric && io::readNumber(trimmed, v, integer);
            values.push_back(v);
        }
        if (!numeric && !named && table.time.empty())
        {
            named = true;  // the row of column names
            continue;
        }
        if (!numeric)
            throw FatalIOError("motion table " + file + ": line " + std::to_string(line) +
                                   " is not a row of numbers",
                               file, line);
        if (static_cast<int>(values.size()) <= needed)
            throw FatalIOError("motion table " + file + ": line " + std::to_string(line) + " has " +
                                   std::to_string(values.size()) + " column(s); csvColumns asks for column " +
                                   std::to_string(needed),
                               file, line);
        std::array<scalar, quantities> value{};
        for (int q = 0; q < quantities; ++q)
            if (columns[q] >= 0) value[q] = values[columns[q]];
        table.time.push_back(values[timeColumn]);
        table.value.push_back(value);
        table.line.push_back(line);
    }
    return table;
}

class Tabulated6DoFMotion : public MotionFunction
{
public:
    explicit Tabulated6DoFMotion(const io::Dictionary& dict)
    {
        const io::Dictionary coeffs = io::coeffsDict(dict, "tabulated6DoFMotion");
        coeffs.checkKeywords({"CofG", "timeDataFileName", "outOfBounds", "csvColumns"});
        centre_ = coeffs.get<Vector>("CofG");
        outOfBounds_ = coeffs.getWordOrDefault("outOfBounds", {"error", "clamp", "repeat"}, "error");
        const int fileLine = coeffs.entry("timeDataFileName").line;
        const std::string name = coeffs.get<word>("timeDataFileName");
        // relative to the case: the directory of the dictionary's file's directory
        const std::filesystem::path caseDir =
            std::filesystem::path(coeffs.file()).parent_path().parent_path();
        const std::filesystem::path file =
            std::filesystem::path(name).is_absolute() ? std::filesystem::path(name) : caseDir / name;
        const std::string text = readText(file, coeffs, fileLine);
        if (file.extension() == ".csv")
        {
            if (!coeffs.found("csvColumns"))
                coeffs.fatal("a .csv motion table needs csvColumns { t 0; rz 1; } (the column of "
                             "each quantity: t, dx, dy, dz, rx, ry, rz)",
                             fileLine);
            const io::Dictionary& columns = coeffs.subDict("csvColumns");
            std::vector<std::string> allowed{"t"};
            allowed.insert(allowed.end(), names.begin(), names.end());
            columns.checkKeywords(allowed);
            std::array<int, quantities> column{};
            for (int q = 0; q < quantities; ++q) column[q] = columns.getOrDefault<int>(names[q], -1);
            table_ = readCsvTable(text, name, columns.get<int>("t"), column);
        }
        else
            table_ = readOpenFOAMTable(text, name);
        if (table_.time.size() < 2)
            coeffs.fatal("motion table " + name + " needs at least two rows", fileLine);
        for (std::size_t k = 1; k < table_.time.size(); ++k)
            if (!(table_.time[k] > table_.time[k - 1]))
                throw FatalIOError("motion table " + name + ": time " + number(table_.time[k]) +
                                       " (line " + std::to_string(table_.line[k]) +
                                       ") is not after " + number(table_.time[k - 1]) + " (line " +
                                       std::to_string(table_.line[k - 1]) + ")",
                                   name, table_.line[k]);
        name_ = name;
    }

    RigidMotion at(scalar t) const override
    {
        const scalar first = table_.time.front(), last = table_.time.back();
        bool atRest = false;
        if (t < first || t > last)
        {
            if (outOfBounds_ == "error")
                throw FatalError("time " + number(t) + " is outside the motion table " + name_ +
                                 " (" + number(first) + " to " + number(last) +
                                 " s); set outOfBounds clamp or repeat, or extend the table");
            if (outOfBounds_ == "clamp")
            {
                t = t < first ? first : last;
                atRest = true;
            }
            else
                t = first + std::fmod(std::fmod(t - first, last - first) + (last - first), last - first);
        }
        // the interval and the cubic Hermite basis on it
        const auto upper = std::upper_bound(table_.time.begin(), table_.time.end(), t);
        std::size_t k = std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - table_.time.begin(), 1) - 1,
                                              table_.time.size() - 2);
        const scalar h = table_.time[k + 1] - table_.time[k], s = (t - table_.time[k]) / h;
        const scalar h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s,
                     h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
        const scalar d00 = (6 * s * s - 6 * s) / h, d10 = 3 * s * s - 4 * s + 1,
                     d01 = (-6 * s * s + 6 * s) / h, d11 = 3 * s * s - 2 * s;
        const scalar e00 = (12 * s - 6) / (h * h), e10 = (6 * s - 4) / h,
                     e01 = (-12 * s + 6) / (h * h), e11 = (6 * s - 2) / h;
        std::array<scalar, quantities> q{}, rate{}, acceleration{};
        for (int c = 0; c < quantities; ++c)
        {
            const scalar p0 = table_.value[k][c], p1 = table_.value[k + 1][c];
            const scalar m0 = slope(k, c), m1 = slope(k + 1, c);
            q[c] = h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1;
            rate[c] = atRest ? 0 : d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1;
            acceleration[c] = atRest ? 0 : e00 * p0 + e10 * m0 + e01 * p1 + e11 * m1;
        }
        // R = Rx Ry Rz; omega = rx' x + ry' Rx y + rz' Rx Ry z, and its derivative
        const scalar toRad = std::numbers::pi / 180;
        const Eigen::Matrix3d Rx = Eigen::AngleAxisd(q[3] * toRad, Vector::UnitX()).toRotationMatrix();
        const Eigen::Matrix3d Ry = Eigen::AngleAxisd(q[4] * toRad, Vector::UnitY()).toRotationMatrix();
        const Eigen::Matrix3d Rz = Eigen::AngleAxisd(q[5] * toRad, Vector::UnitZ()).toRotationMatrix();
        const Vector ax = Vector::UnitX(), ay = Rx * Vector::UnitY(), az = Rx * Ry * Vector::UnitZ();
        const Vector wx = rate[3] * toRad * ax, wxy = wx + rate[4] * toRad * ay;
        const Vector omega = wxy + rate[5] * toRad * az;
        const Vector alpha = acceleration[3] * toRad * ax + acceleration[4] * toRad * ay +
                             rate[4] * toRad * wx.cross(ay) + acceleration[5] * toRad * az +
                             rate[5] * toRad * wxy.cross(az);
        const RigidMotion turn = RigidMotion::rotatingAbout(centre_, Rx * Ry * Rz, omega, alpha);
        return turn.then(RigidMotion::translating(Vector(q[0], q[1], q[2]),
                                                  Vector(rate[0], rate[1], rate[2]),
                                                  Vector(acceleration[0], acceleration[1], acceleration[2])));
    }

private:
    /// The slope of quantity c at row k: central, one-sided at the ends.
    scalar slope(std::size_t k, int c) const
    {
        const std::size_t n = table_.time.size();
        const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? k : k + 1;
        return (table_.value[b][c] - table_.value[a][c]) / (table_.time[b] - table_.time[a]);
    }

    static std::string number(scalar x)
    {
        std::ostringstream s;
        s << x;
        return s.str();
    }

    Vector centre_;
    word outOfBounds_;
    std::string name_;
    Table table_;
};

const bool added = motionFunctions().add<Tabulated6DoFMotion>("tabulated6DoFMotion");

} // namespace

} // namespace mps::motion
