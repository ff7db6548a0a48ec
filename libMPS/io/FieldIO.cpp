#include "io/FieldIO.hpp"

#include "core/Error.hpp"
#include "io/Dictionary.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace mps::io {

namespace fs = std::filesystem;

void writeFoamHeader(std::ostream& os, const std::string& className, const std::string& location,
                     const std::string& object, WriteFormat format)
{
    os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
          "| libMPS: Moving Particle Semi-implicit method                                 |\n"
          "\\*---------------------------------------------------------------------------*/\n"
          "FoamFile\n{\n"
       << "    version     2.0;\n"
       << "    format      " << (format == WriteFormat::binary ? "binary" : "ascii") << ";\n"
       << "    class       " << className << ";\n";
    if (!location.empty()) os << "    location    \"" << location << "\";\n";
    os << "    object      " << object << ";\n}\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
}

namespace {

template <class T> struct FieldTraits;
template <> struct FieldTraits<scalar>
{
    static constexpr const char* className = "scalarField";
    static constexpr int components = 1;
    using Component = double;
};
template <> struct FieldTraits<label>
{
    static constexpr const char* className = "labelField";
    static constexpr int components = 1;
    using Component = std::int64_t;
};
template <> struct FieldTraits<Vector>
{
    static constexpr const char* className = "vectorField";
    static constexpr int components = 3;
    using Component = double;
};

template <class T> void writeAny(const fs::path& path, const std::string& location,
                                 const std::vector<T>& field, WriteFormat format, int precision)
{
    std::ofstream os(path, std::ios::binary);
    if (!os) throw FatalError("cannot write file \"" + path.string() + "\"");
    writeFoamHeader(os, FieldTraits<T>::className, location, path.filename().string(), format);
    os << field.size() << "\n(";
    if (format == WriteFormat::binary)
    {
        if constexpr (std::is_same_v<T, Vector>)
            for (const auto& v : field) os.write(reinterpret_cast<const char*>(v.data()), 24);
        else
            os.write(reinterpret_cast<const char*>(field.data()),
                     static_cast<std::streamsize>(field.size() * sizeof(T)));
        os << ")\n";
    }
    else
    {
        os << "\n" << std::setprecision(precision);
        for (const auto& v : field)
        {
            if constexpr (std::is_same_v<T, Vector>)
                os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ")\n";
            else
                os << v << '\n';
        }
        os << ")\n";
    }
    os << "\n// ************************************************************************* //\n";
    if (!os) throw FatalError("error writing file \"" + path.string() + "\"");
}

/// A cursor over a field file's text that keeps the line number for errors.
class FieldScanner
{
public:
    FieldScanner(std::string text, std::string file) : text_(std::move(text)), file_(std::move(file)) {}

    [[noreturn]] void fail(const std::string& message) const
    {
        throw FatalIOError(message, file_, line_);
    }

    void skipSpaceAndComments()
    {
        while (pos_ < text_.size())
        {
            const char c = text_[pos_];
            if (c == '\n')
            {
                ++line_;
                ++pos_;
            }
            else if (std::isspace(static_cast<unsigned char>(c)))
                ++pos_;
            else if (text_.compare(pos_, 2, "//") == 0)
                while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
            else if (text_.compare(pos_, 2, "/*") == 0)
            {
                const auto end = text_.find("*/", pos_ + 2);
                if (end == std::string::npos) fail("unterminated block comment '/*'");
                for (auto k = pos_; k < end; ++k) line_ += text_[k] == '\n';
                pos_ = end + 2;
            }
            else
                break;
        }
    }

    /// Parse the FoamFile { ... } header into a dictionary.
    Dictionary header()
    {
        skipSpaceAndComments();
        if (text_.compare(pos_, 8, "FoamFile") != 0) fail("missing FoamFile header");
        const auto close = text_.find('}', pos_);
        if (close == std::string::npos) fail("unterminated FoamFile header");
        Dictionary d = Dictionary::parse(text_.substr(0, close + 1), file_, "FoamFile");
        for (auto k = pos_; k <= close; ++k) line_ += text_[k] == '\n';
        pos_ = close + 1;
        return d;
    }

    void expect(char c, const std::string& context)
    {
        skipSpaceAndComments();
        if (pos_ >= text_.size())
            fail("unexpected end of file: expected '" + std::string(1, c) + "' " + context);
        if (text_[pos_] != c)
            fail("expected '" + std::string(1, c) + "' " + context + ", found '" +
                 std::string(1, text_[pos_]) + "'");
        ++pos_;
    }

    std::size_t count()
    {
        skipSpaceAndComments();
        const char* begin = text_.c_str() + pos_;
        char* end = nullptr;
        const long long n = std::strtoll(begin, &end, 10);
        if (end == begin || n < 0) fail("expected the number of list elements");
        pos_ += static_cast<std::size_t>(end - begin);
        return static_cast<std::size_t>(n);
    }

    double number(std::size_t index, std::size_t size)
    {
        skipSpaceAndComments();
        if (pos_ >= text_.size())
            fail("truncated field: end of file after " + std::to_string(index) + " of " +
                 std::to_string(size) + " values");
        const char* begin = text_.c_str() + pos_;
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (end == begin)
            fail("expected a number for element " + std::to_string(index) + " of " +
                 std::to_string(size) + ", found '" + std::string(1, text_[pos_]) + "'");
        pos_ += static_cast<std::size_t>(end - begin);
        return v;
    }

    std::size_t remaining() const { return text_.size() - pos_; }

    void rawBytes(void* out, std::size_t bytes, std::size_t size)
    {
        if (pos_ + bytes > text_.size())
            fail("truncated binary field: expected " + std::to_string(size) +
                 " values, the file ends early");
        if (bytes == 0) return; // an empty list: out may be null
        std::memcpy(out, text_.data() + pos_, bytes);
        pos_ += bytes;
    }

private:
    std::string text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
};

template <class T> std::vector<T> parseAny(const std::string& text, const std::string& file)
{
    FieldScanner scan(text, file);

    const Dictionary header = scan.header().subDict("FoamFile");
    const word className = header.get<word>("class");
    if (className != FieldTraits<T>::className)
        header.fatal("field file has class " + className + ", expected " +
                         FieldTraits<T>::className,
                     header.entry("class").line);
    const word format = header.getWordOrDefault("format", {"ascii", "binary"}, "ascii");

    const std::size_t n = scan.count();
    // every value takes at least one byte: a larger count is a corrupt header, not a field
    if (n > scan.remaining())
        scan.fail("the list of " + std::to_string(n) + " values is longer than the file");
    std::vector<T> field(n);
    scan.expect('(', "opening the list");
    constexpr int nc = FieldTraits<T>::components;
    if (format == "binary")
    {
        using C = typename FieldTraits<T>::Component;
        std::vector<C> raw(n * nc);
        scan.rawBytes(raw.data(), raw.size() * sizeof(C), n);
        for (std::size_t i = 0; i < n; ++i)
        {
            if constexpr (nc == 3)
                field[i] = Vector(raw[3 * i], raw[3 * i + 1], raw[3 * i + 2]);
            else
                field[i] = static_cast<T>(raw[i]);
        }
    }
    else
    {
        for (std::size_t i = 0; i < n; ++i)
        {
            if constexpr (nc == 3)
            {
                scan.expect('(', "opening vector " + std::to_string(i));
                for (int k = 0; k < 3; ++k) field[i][k] = scan.number(i, n);
                scan.expect(')', "closing vector " + std::to_string(i));
            }
            else if constexpr (std::is_same_v<T, label>)
            {
                const double v = scan.number(i, n);
                if (!(std::abs(v) <= 9007199254740992.0) || v != std::floor(v))
                    scan.fail("expected an integer label for element " + std::to_string(i));
                field[i] = static_cast<label>(v);
            }
            else
                field[i] = scan.number(i, n);
        }
    }
    scan.expect(')', "closing the list of " + std::to_string(n) + " values (too many values?)");
    return field;
}

template <class T> std::vector<T> readAny(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw FatalError("cannot open field file \"" + path.string() + "\"");
    std::ostringstream s;
    s << in.rdbuf();
    return parseAny<T>(s.str(), path.string());
}

} // namespace

void writeField(const fs::path& path, const std::string& location, const scalarField& field,
                WriteFormat format, int precision)
{
    writeAny(path, location, field, format, precision);
}

void writeField(const fs::path& path, const std::string& location, const labelField& field,
                WriteFormat format, int precision)
{
    writeAny(path, location, field, format, precision);
}

void writeField(const fs::path& path, const std::string& location, const vectorField& field,
                WriteFormat format, int precision)
{
    writeAny(path, location, field, format, precision);
}

scalarField readScalarField(const fs::path& path) { return readAny<scalar>(path); }
labelField readLabelField(const fs::path& path) { return readAny<label>(path); }
vectorField readVectorField(const fs::path& path) { return readAny<Vector>(path); }

scalarField parseScalarField(const std::string& text, const std::string& file)
{
    return parseAny<scalar>(text, file);
}
labelField parseLabelField(const std::string& text, const std::string& file)
{
    return parseAny<label>(text, file);
}
vectorField parseVectorField(const std::string& text, const std::string& file)
{
    return parseAny<Vector>(text, file);
}

} // namespace mps::io
