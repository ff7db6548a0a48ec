#pragma once
// One lexical token of an OpenFOAM-syntax file, and the tokenizer that makes them.

#include <memory>
#include <string>
#include <vector>

namespace mps::io {

/// A token with the file and line it came from, so that every error can point at it.
struct Token
{
    enum class Kind
    {
        word,        ///< keyword or word value: endTime, PCG, yes
        number,      ///< 1, -2.5, 1e-06
        string,      ///< "quoted text" (text holds it without quotes)
        punctuation, ///< one of { } ( ) [ ] ;
        directive,   ///< #include and friends (text holds the name without '#')
        variable     ///< $name (text holds the name without '$')
    };

    Kind kind = Kind::word;
    std::string text;
    double number = 0;
    bool integer = false;
    int line = 0;
    std::shared_ptr<const std::string> file;

    bool isPunctuation(char c) const { return kind == Kind::punctuation && text[0] == c; }
    /// "word 'abc'", "number 1.5", "punctuation ';'": for error messages.
    std::string describe() const;
};

/// Split text into tokens; comments are dropped. Throws FatalIOError on an unterminated
/// string or block comment.
std::vector<Token> tokenize(const std::string& text, const std::string& file, int firstLine = 1);

/// True if the whole of s reads as a number; stores it in value.
bool readNumber(const std::string& s, double& value, bool& integer);

} // namespace mps::io
