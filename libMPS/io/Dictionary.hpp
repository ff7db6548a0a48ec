#pragma once
// A dictionary in OpenFOAM syntax: FoamFile header, "keyword value;" entries, nested
// { } dictionaries, ( ) lists, dimensioned entries, comments, #include and $macro expansion.

#include "core/Types.hpp"
#include "io/Token.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace mps::io {

/// An ordered set of keyword entries; each holds either a token stream or a sub-dictionary.
/// Every look-up error names the file, the line and the keyword.
class Dictionary
{
public:
    /// One keyword and what it holds.
    struct Entry
    {
        std::string keyword;
        int line = 0;
        std::vector<Token> tokens;         ///< the value, when a stream
        std::unique_ptr<Dictionary> dict;  ///< the value, when a sub-dictionary

        Entry() = default;
        Entry(const Entry& other);
        Entry& operator=(const Entry& other);
        Entry(Entry&&) noexcept = default;
        Entry& operator=(Entry&&) noexcept = default;
        ~Entry();
        bool isDict() const { return dict != nullptr; }
    };

    /// name is how errors call it, e.g. "system/controlDict"; file is its path.
    Dictionary(std::string name = "", std::string file = "", int line = 0);

    /// Read and parse a file.
    static Dictionary read(const std::filesystem::path& path, const std::string& name);
    /// Parse text as if it were the contents of file (includes resolve relative to file).
    static Dictionary parse(const std::string& text, const std::string& file,
                            const std::string& name);

    const std::string& name() const { return name_; }
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int endLine() const { return endLine_; }

    bool found(const std::string& keyword) const { return findEntry(keyword) != nullptr; }
    bool isDict(const std::string& keyword) const;
    const Entry* findEntry(const std::string& keyword) const;
    /// The entry, or a FatalIOError "keyword X is undefined in dictionary ...".
    const Entry& entry(const std::string& keyword) const;
    const Dictionary* findDict(const std::string& keyword) const;
    const Dictionary& subDict(const std::string& keyword) const;
    /// Sub-dictionary if present, otherwise an empty one with this name.
    Dictionary subDictOrEmpty(const std::string& keyword) const;
    /// Keywords in file order, without the FoamFile header.
    std::vector<std::string> keys() const;

    /// Typed look-up: T is scalar, label, int, bool, word, Vector, or std::vector of
    /// scalar, label, word or Vector. Dimensioned entries ([0 2 -1 0 0 0 0] 1e-06, with or
    /// without a leading name) are read as their value.
    template <class T> T get(const std::string& keyword) const;
    template <class T> T getOrDefault(const std::string& keyword, const T& value) const
    {
        return found(keyword) ? get<T>(keyword) : value;
    }
    /// A word that must be one of allowed; otherwise the error lists the valid ones.
    word getWord(const std::string& keyword, const std::vector<word>& allowed) const;
    word getWordOrDefault(const std::string& keyword, const std::vector<word>& allowed,
                          const word& value) const;
    /// Warn (with file and line) about every keyword not in allowed.
    void checkKeywords(const std::vector<std::string>& allowed) const;

    /// Throw a FatalIOError at a line of this dictionary's file.
    [[noreturn]] void fatal(const std::string& message, int line) const;

    /// Add or replace an entry (sub-dictionaries with the same keyword are merged).
    void add(Entry entry);
    const std::vector<Entry>& entries() const { return entries_; }

private:
    friend class DictionaryParser;
    std::string name_;
    std::string file_;
    int line_ = 0;
    int endLine_ = 0;
    std::vector<Entry> entries_;
};

// The supported types of Dictionary::get, defined in Dictionary.cpp.
template <> scalar Dictionary::get<scalar>(const std::string&) const;
template <> label Dictionary::get<label>(const std::string&) const;
template <> int Dictionary::get<int>(const std::string&) const;
template <> bool Dictionary::get<bool>(const std::string&) const;
template <> word Dictionary::get<word>(const std::string&) const;
template <> Vector Dictionary::get<Vector>(const std::string&) const;
template <> std::vector<scalar> Dictionary::get<std::vector<scalar>>(const std::string&) const;
template <> std::vector<label> Dictionary::get<std::vector<label>>(const std::string&) const;
template <> std::vector<word> Dictionary::get<std::vector<word>>(const std::string&) const;
template <> std::vector<Vector> Dictionary::get<std::vector<Vector>>(const std::string&) const;
/// An axis and an angle, ((x y z) angle), as OpenFOAM's -rotate-angle takes them.
template <> std::pair<Vector, scalar> Dictionary::get<std::pair<Vector, scalar>>(const std::string&) const;

/// "Unknown <what> 'x' ... Valid <what> words are: (...)" as OpenFOAM prints it.
std::string unknownWordMessage(const std::string& what, const std::string& value,
                               const std::string& dictName,
                               const std::vector<std::string>& allowed);

} // namespace mps::io
