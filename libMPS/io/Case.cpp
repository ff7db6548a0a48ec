#include "io/Case.hpp"

#include "core/Error.hpp"

#include <cstdlib>

namespace mps::io {

namespace fs = std::filesystem;

namespace {

/// The absolute, normal path without the trailing separator that "." and "dir/" leave.
fs::path withoutTrailingSeparator(const fs::path& root)
{
    fs::path p = fs::absolute(root).lexically_normal();
    if (!p.has_filename() && p != p.root_path()) p = p.parent_path();
    return p;
}

} // namespace

Case::Case(const fs::path& root) : root_(withoutTrailingSeparator(root))
{
    if (!fs::is_directory(root_))
        throw FatalError("case directory \"" + root_.string() + "\" does not exist");
    setenv("FOAM_CASE", root_.c_str(), 1);
}

Dictionary Case::readDict(const std::string& relative) const
{
    const fs::path p = path(relative);
    if (!fs::is_regular_file(p))
        throw FatalError("cannot find file \"" + relative + "\" in case \"" + root_.string() +
                         "\"");
    return Dictionary::read(p, relative);
}

std::string Case::name() const { return directoryName(root_); }

std::string directoryName(const fs::path& root)
{
    return fs::canonical(root).filename().string();
}

bool Case::exists(const std::string& relative) const { return fs::exists(path(relative)); }

} // namespace mps::io
