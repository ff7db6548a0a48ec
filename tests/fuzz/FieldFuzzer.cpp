// libFuzzer target: the field-file reader (ASCII and binary, every field class).

#include "core/Error.hpp"
#include "io/FieldIO.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    for (int kind = 0; kind < 3; ++kind)
    {
        try
        {
            if (kind == 0) mps::io::parseScalarField(text, "fuzz");
            if (kind == 1) mps::io::parseLabelField(text, "fuzz");
            if (kind == 2) mps::io::parseVectorField(text, "fuzz");
        }
        catch (const mps::FatalError&)
        {
        }
    }
    return 0;
}
