#include "io/Dictionary.hpp"

#include "core/Error.hpp"
#include "io/DictionaryParser.hpp"

#include <algorithm>
#include <cmath>

namespace mps::io {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Entry

Dictionary::Entry::Entry(const Entry& other)
    : keyword(other.keyword), line(other.line), tokens(other.tokens),
      dict(other.dict ? std::make_unique<Dictionary>(*other.dict) : nullptr)
{
}

Dictionary::Entry& Dictionary::Entry::operator=(const Entry& other)
{
    if (this != &other)
    {
        Entry copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Dictionary::Entry::~Entry() = default;

// ---------------------------------------------------------------------------------------------
// Dictionary

Dictionary::Dictionary(std::string name, std::string file, int line)
    : name_(std::move(name)), file_(std::move(file)), line_(line), endLine_(line)
{
}

Dictionary Dictionary::read(const fs::path& path, const std::string& name)
{
    Dictionary dict(name, path.string(), 1);
    DictionaryParser parser;
    parser.parseFile(path, dict, nullptr);
    return dict;
}

Dictionary Dictionary::parse(const std::string& text, const std::string& file,
                             const std::string& name)
{
    Dictionary dict(name, file, 1);
    DictionaryParser parser;
    parser.parseText(text, file, dict);
    return dict;
}

void Dictionary::add(Entry entry)
{
    for (auto& existing : entries_)
    {
        if (existing.keyword != entry.keyword) continue;
        if (existing.isDict() && entry.isDict())
        {
            for (auto& e : entry.dict->entries_) existing.dict->add(std::move(e));
            existing.dict->endLine_ = entry.dict->endLine_;
        }
        else
            existing = std::move(entry);
        return;
    }
    entries_.push_back(std::move(entry));
}

bool Dictionary::isDict(const std::string& keyword) const
{
    const Entry* e = findEntry(keyword);
    return e && e->isDict();
}

const Dictionary::Entry* Dictionary::findEntry(const std::string& keyword) const
{
    for (const auto& e : entries_)
        if (e.keyword == keyword) return &e;
    return nullptr;
}

void Dictionary::fatal(const std::string& message, int line) const
{
    throw FatalIOError(message, file_, line);
}

const Dictionary::Entry& Dictionary::entry(const std::string& keyword) const
{
    const Entry* e = findEntry(keyword);
    if (!e)
        fatal("keyword " + keyword + " is undefined in dictionary \"" + name_ + "\"", endLine_);
    return *e;
}

const Dictionary* Dictionary::findDict(const std::string& keyword) const
{
    const Entry* e = findEntry(keyword);
    return e && e->isDict() ? e->dict.get() : nullptr;
}

const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    const Entry& e = entry(keyword);
    if (!e.isDict())
        fatal("keyword " + keyword + " in dictionary \"" + name_ +
                  "\" is not a sub-dictionary (expected '{')",
              e.line);
    return *e.dict;
}

Dictionary Dictionary::subDictOrEmpty(const std::string& keyword) const
{
    if (const Dictionary* d = findDict(keyword)) return *d;
    return Dictionary(name_.empty() ? keyword : name_ + "/" + keyword, file_, endLine_);
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> k;
    for (const auto& e : entries_)
        if (e.keyword != "FoamFile") k.push_back(e.keyword);
    return k;
}

std::string unknownWordMessage(const std::string& what, const std::string& value,
                               const std::string& dictName,
                               const std::vector<std::string>& allowed)
{
    std::string m = "Unknown " + what + " '" + value + "' in dictionary \"" + dictName +
                    "\"\n\nValid " + what + " words are :\n" + std::to_string(allowed.size()) +
                    "\n(\n";
    for (const auto& a : allowed) m += "    " + a + "\n";
    return m + ")\n";
}

word Dictionary::getWord(const std::string& keyword, const std::vector<word>& allowed) const
{
    const word value = get<word>(keyword);
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
        fatal(unknownWordMessage(keyword, value, name_, allowed), entry(keyword).line);
    return value;
}

word Dictionary::getWordOrDefault(const std::string& keyword, const std::vector<word>& allowed,
                                  const word& value) const
{
    return found(keyword) ? getWord(keyword, allowed) : value;
}

void Dictionary::checkKeywords(const std::vector<std::string>& allowed) const
{
    for (const auto& e : entries_)
    {
        if (e.keyword == "FoamFile") continue;
        if (std::find(allowed.begin(), allowed.end(), e.keyword) != allowed.end()) continue;
        std::string valid;
        for (const auto& a : allowed) valid += " " + a;
        ioWarning("unknown keyword " + e.keyword + " in dictionary \"" + name_ +
                      "\" is ignored; valid keywords:" + valid,
                  file_, e.line);
    }
}

// ---------------------------------------------------------------------------------------------
// Typed reading of a token stream

namespace {

/// An integer a label holds exactly (|n| <= 2^53: beyond that a double skips integers).
bool isLabel(double n) { return std::abs(n) <= 9007199254740992.0; }

/// Reads typed values from one entry's tokens; errors name the keyword and dictionary.
class ValueReader
{
public:
    ValueReader(const Dictionary& dict, const Dictionary::Entry& entry)
        : dict_(dict), entry_(entry)
    {
        if (entry.isDict())
            dict.fatal("keyword " + entry.keyword + " in dictionary \"" + dict.name() +
                           "\" is a sub-dictionary; expected a value",
                       entry.line);
    }

    const Token* peek() const
    {
        return pos_ < entry_.tokens.size() ? &entry_.tokens[pos_] : nullptr;
    }

    const Token& next(const std::string& expected)
    {
        if (pos_ >= entry_.tokens.size())
            dict_.fatal("missing value for keyword " + entry_.keyword + " in dictionary \"" +
                            dict_.name() + "\": expected " + expected,
                        entry_.line);
        return entry_.tokens[pos_++];
    }

    [[noreturn]] void wrongType(const Token& t, const std::string& expected) const
    {
        throw FatalIOError("wrong token type for keyword " + entry_.keyword +
                               " in dictionary \"" + dict_.name() + "\": expected " + expected +
                               ", found " + t.describe(),
                           *t.file, t.line);
    }

    /// Skip "name [0 2 -1 0 0 0 0]" or "[0 2 -1 0 0 0 0]" in front of a dimensioned value.
    void skipDimensions()
    {
        const std::size_t n = entry_.tokens.size();
        if (pos_ + 1 < n && entry_.tokens[pos_].kind == Token::Kind::word &&
            entry_.tokens[pos_ + 1].isPunctuation('['))
            ++pos_;
        if (pos_ < n && entry_.tokens[pos_].isPunctuation('['))
        {
            while (pos_ < n && !entry_.tokens[pos_].isPunctuation(']')) ++pos_;
            if (pos_ < n) ++pos_;
        }
    }

    scalar readScalar()
    {
        const Token& t = next("scalar");
        if (t.kind != Token::Kind::number) wrongType(t, "scalar");
        return t.number;
    }

    label readLabel()
    {
        const Token& t = next("label (integer)");
        if (t.kind != Token::Kind::number || !t.integer || !isLabel(t.number))
            wrongType(t, "label (integer)");
        return static_cast<label>(t.number);
    }

    word readWord()
    {
        const Token& t = next("word");
        if (t.kind != Token::Kind::word && t.kind != Token::Kind::string) wrongType(t, "word");
        return t.text;
    }

    bool readSwitch()
    {
        const Token& t = next("switch (yes/no)");
        static const std::vector<std::string> yes{"yes", "on", "true", "y"};
        static const std::vector<std::string> no{"no", "off", "false", "n", "none"};
        if (t.kind == Token::Kind::word)
        {
            if (std::find(yes.begin(), yes.end(), t.text) != yes.end()) return true;
            if (std::find(no.begin(), no.end(), t.text) != no.end()) return false;
        }
        if (t.kind == Token::Kind::number && t.integer && (t.number == 0 || t.number == 1))
            return t.number == 1;
        wrongType(t, "switch (yes/no/on/off/true/false)");
    }

    void expect(char c, const std::string& what)
    {
        const char quoted[] = {'\'', c, '\'', '\0'};
        const Token& t = next(quoted);
        if (!t.isPunctuation(c)) wrongType(t, what);
    }

    Vector readVector()
    {
        expect('(', "vector (x y z)");
        Vector v;
        for (int k = 0; k < 3; ++k)
        {
            const Token& t = next("vector component");
            if (t.kind != Token::Kind::number) wrongType(t, "vector (x y z)");
            v[k] = t.number;
        }
        expect(')', "')' closing a vector of three components");
        return v;
    }

    template <class Item> std::vector<Item> readList(Item (ValueReader::*readItem)())
    {
        long declared = -1;
        const Token* t = peek();
        if (t && t->kind == Token::Kind::number && t->integer && isLabel(t->number))
        {
            declared = static_cast<long>(t->number);
            ++pos_;
        }
        expect('(', "list ( ... )");
        std::vector<Item> items;
        while (true)
        {
            const Token* p = peek();
            if (!p) next("')' closing the list");
            if (p->isPunctuation(')'))
            {
                ++pos_;
                break;
            }
            items.push_back((this->*readItem)());
        }
        if (declared >= 0 && declared != static_cast<long>(items.size()))
            dict_.fatal("list size " + std::to_string(declared) + " of keyword " +
                            entry_.keyword + " in dictionary \"" + dict_.name() +
                            "\" does not match its " + std::to_string(items.size()) +
                            " elements",
                        entry_.line);
        return items;
    }

    void expectEnd() const
    {
        if (const Token* t = peek())
            throw FatalIOError("excess tokens in the value of keyword " + entry_.keyword +
                                   " in dictionary \"" + dict_.name() + "\": found " +
                                   t->describe(),
                               *t->file, t->line);
    }

private:
    const Dictionary& dict_;
    const Dictionary::Entry& entry_;
    std::size_t pos_ = 0;
};

} // namespace

template <> scalar Dictionary::get<scalar>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    r.skipDimensions();
    const scalar v = r.readScalar();
    r.expectEnd();
    return v;
}

template <> label Dictionary::get<label>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    const label v = r.readLabel();
    r.expectEnd();
    return v;
}

template <> int Dictionary::get<int>(const std::string& keyword) const
{
    return static_cast<int>(get<label>(keyword));
}

template <> bool Dictionary::get<bool>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    const bool v = r.readSwitch();
    r.expectEnd();
    return v;
}

template <> word Dictionary::get<word>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    const word v = r.readWord();
    r.expectEnd();
    return v;
}

template <> Vector Dictionary::get<Vector>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    r.skipDimensions();
    const Vector v = r.readVector();
    r.expectEnd();
    return v;
}

template <> std::vector<scalar> Dictionary::get<std::vector<scalar>>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    auto v = r.readList(&ValueReader::readScalar);
    r.expectEnd();
    return v;
}

template <> std::vector<label> Dictionary::get<std::vector<label>>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    auto v = r.readList(&ValueReader::readLabel);
    r.expectEnd();
    return v;
}

template <> std::vector<word> Dictionary::get<std::vector<word>>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    auto v = r.readList(&ValueReader::readWord);
    r.expectEnd();
    return v;
}

template <> std::vector<Vector> Dictionary::get<std::vector<Vector>>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    auto v = r.readList(&ValueReader::readVector);
    r.expectEnd();
    return v;
}

template <>
std::pair<Vector, scalar> Dictionary::get<std::pair<Vector, scalar>>(const std::string& keyword) const
{
    ValueReader r(*this, entry(keyword));
    r.expect('(', "((axis) angle)");
    const Vector axis = r.readVector();
    const scalar angle = r.readScalar();
    r.expect(')', "')' closing ((axis) angle)");
    r.expectEnd();
    return {axis, angle};
}

} // namespace mps::io
