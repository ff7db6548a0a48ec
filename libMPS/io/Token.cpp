#include "io/Token.hpp"

#include "core/Error.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>

namespace mps::io {

std::string Token::describe() const
{
    switch (kind)
    {
    case Kind::word: return "word '" + text + "'";
    case Kind::number: return "number " + text;
    case Kind::string: return "string \"" + text + "\"";
    case Kind::punctuation: return "punctuation '" + text + "'";
    case Kind::directive: return "directive #" + text;
    case Kind::variable: return "variable $" + text;
    }
    return text;
}

bool readNumber(const std::string& s, double& value, bool& integer)
{
    if (s.empty()) return false;
    const char c = s[0];
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.'))
        return false;
    errno = 0;
    char* end = nullptr;
    value = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || errno == ERANGE) return false;
    integer = s.find_first_of(".eE") == std::string::npos;
    return true;
}

namespace {

bool isDelimiter(char c)
{
    return std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '(' ||
           c == ')' || c == '[' || c == ']' || c == ';' || c == '"';
}

} // namespace

std::vector<Token> tokenize(const std::string& text, const std::string& file, int firstLine)
{
    auto filePtr = std::make_shared<const std::string>(file);
    std::vector<Token> tokens;
    int line = firstLine;
    std::size_t i = 0;
    const std::size_t n = text.size();

    auto push = [&](Token::Kind kind, std::string s, int atLine) {
        Token t;
        t.kind = kind;
        t.text = std::move(s);
        t.line = atLine;
        t.file = filePtr;
        if (kind == Token::Kind::word && readNumber(t.text, t.number, t.integer))
            t.kind = Token::Kind::number;
        tokens.push_back(std::move(t));
    };

    while (i < n)
    {
        const char c = text[i];
        if (c == '\n')
        {
            ++line;
            ++i;
        }
        else if (std::isspace(static_cast<unsigned char>(c)))
        {
            ++i;
        }
        else if (c == '/' && i + 1 < n && text[i + 1] == '/')
        {
            while (i < n && text[i] != '\n') ++i;
        }
        else if (c == '/' && i + 1 < n && text[i + 1] == '*')
        {
            const int opened = line;
            i += 2;
            while (i + 1 < n && !(text[i] == '*' && text[i + 1] == '/'))
            {
                if (text[i] == '\n') ++line;
                ++i;
            }
            if (i + 1 >= n)
                throw FatalIOError("unterminated block comment '/*' opened at line " +
                                       std::to_string(opened),
                                   file, opened);
            i += 2;
        }
        else if (c == '"')
        {
            const int opened = line;
            std::string s;
            ++i;
            while (i < n && text[i] != '"')
            {
                if (text[i] == '\\' && i + 1 < n)
                {
                    ++i;
                    s += text[i] == 'n' ? '\n' : text[i];
                }
                else
                {
                    if (text[i] == '\n') ++line;
                    s += text[i];
                }
                ++i;
            }
            if (i >= n)
                throw FatalIOError("unterminated string opened at line " + std::to_string(opened),
                                   file, opened);
            ++i;
            push(Token::Kind::string, std::move(s), opened);
        }
        else if (c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ';')
        {
            push(Token::Kind::punctuation, std::string(1, c), line);
            ++i;
        }
        else
        {
            const std::size_t start = i;
            while (i < n && !isDelimiter(text[i]))
            {
                if (text[i] == '/' && i + 1 < n && (text[i + 1] == '/' || text[i + 1] == '*'))
                    break;
                ++i;
            }
            std::string s = text.substr(start, i - start);
            if (s[0] == '#' && s.size() > 1)
                push(Token::Kind::directive, s.substr(1), line);
            else if (s[0] == '$' && s.size() > 1)
            {
                std::string name = s.substr(1);
                if (name.size() > 2 && name.front() == '{' && name.back() == '}')
                    name = name.substr(1, name.size() - 2);
                push(Token::Kind::variable, std::move(name), line);
            }
            else
                push(Token::Kind::word, std::move(s), line);
        }
    }
    return tokens;
}

} // namespace mps::io
