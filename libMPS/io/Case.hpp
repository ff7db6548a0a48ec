#pragma once
// A case directory: constant/, system/, time directories; reads its dictionaries by name.

#include "io/Dictionary.hpp"

#include <filesystem>
#include <string>

namespace mps::io {

/// Locates a case's files and reads its dictionaries with names relative to the case
/// ("system/controlDict"), which is how errors refer to them.
class Case
{
public:
    /// Checks that the directory exists and sets FOAM_CASE for #include "$FOAM_CASE/...".
    explicit Case(const std::filesystem::path& root);

    /// The absolute path, without a trailing separator ("-case ." is the current directory).
    const std::filesystem::path& root() const { return root_; }
    /// The directory's own name: the last component of its canonical path (through symbolic
    /// links), as the VTK series is named.
    std::string name() const;
    std::filesystem::path path(const std::string& relative) const { return root_ / relative; }

    /// Read "system/<name>" or "constant/<name>": a missing file is a FatalError naming it.
    Dictionary readDict(const std::string& relative) const;
    bool exists(const std::string& relative) const;

private:
    std::filesystem::path root_;
};

/// A case directory's own name: the last component of its canonical path, so that "-case ."
/// and "-case dir/" name the directory and a symbolic link the directory it points to.
std::string directoryName(const std::filesystem::path& root);

} // namespace mps::io
