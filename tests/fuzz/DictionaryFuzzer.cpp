// libFuzzer target: the dictionary parser and its typed look-ups. A FatalError is the
// expected answer to bad input; anything else (crash, hang, other exception) is a defect.

#include "core/Error.hpp"
#include "io/Dictionary.hpp"

#include <cstdint>
#include <string>

namespace {

void lookUpEverything(const mps::io::Dictionary& d, int depth)
{
    if (depth > 8) return;
    for (const auto& key : d.keys())
    {
        if (const auto* sub = d.findDict(key))
        {
            lookUpEverything(*sub, depth + 1);
            continue;
        }
        auto attempt = [&](auto get) {
            try
            {
                get();
            }
            catch (const mps::FatalError&)
            {
            }
        };
        attempt([&] { d.get<mps::scalar>(key); });
        attempt([&] { d.get<mps::label>(key); });
        attempt([&] { d.get<bool>(key); });
        attempt([&] { d.get<mps::word>(key); });
        attempt([&] { d.get<mps::Vector>(key); });
        attempt([&] { d.get<std::vector<mps::scalar>>(key); });
        attempt([&] { d.get<std::vector<mps::Vector>>(key); });
        attempt([&] { d.getWord(key, {"a", "b"}); });
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    try
    {
        const auto d = mps::io::Dictionary::parse(text, "/nonexistent/fuzz/dict", "fuzz");
        lookUpEverything(d, 0);
    }
    catch (const mps::FatalError&)
    {
    }
    return 0;
}
