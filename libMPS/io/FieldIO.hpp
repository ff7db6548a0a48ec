#pragma once
// Particle field files in time directories: an OpenFOAM-style FoamFile header followed by a
// list "N ( ... )", ASCII or binary (raw doubles or 64-bit labels between the parentheses).

#include "core/Types.hpp"

#include <filesystem>
#include <iosfwd>
#include <string>

namespace mps::io {

enum class WriteFormat
{
    ascii,
    binary
};

/// The FoamFile header every file we write starts with.
void writeFoamHeader(std::ostream& os, const std::string& className, const std::string& location,
                     const std::string& object, WriteFormat format = WriteFormat::ascii);

void writeField(const std::filesystem::path& path, const std::string& location,
                const scalarField& field, WriteFormat format, int precision);
void writeField(const std::filesystem::path& path, const std::string& location,
                const labelField& field, WriteFormat format, int precision);
void writeField(const std::filesystem::path& path, const std::string& location,
                const vectorField& field, WriteFormat format, int precision);

/// Readers check the header's class and throw FatalIOError (file and line) on any defect:
/// truncated data, wrong counts, text where numbers belong.
scalarField readScalarField(const std::filesystem::path& path);
labelField readLabelField(const std::filesystem::path& path);
vectorField readVectorField(const std::filesystem::path& path);

/// The same from a file's text already in memory (file names it in errors).
scalarField parseScalarField(const std::string& text, const std::string& file);
labelField parseLabelField(const std::string& text, const std::string& file);
vectorField parseVectorField(const std::string& text, const std::string& file);

} // namespace mps::io
