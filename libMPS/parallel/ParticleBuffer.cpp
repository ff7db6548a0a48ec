#include "parallel/ParticleBuffer.hpp"

#include <cstring>

namespace mps::parallel {

namespace {

/// One particle as sent: every field of ParticleSet.
struct ParticleRecord
{
    double position[3];
    double velocity[3];
    double pressure;
    double numberDensity;
    double density;
    label id;
    std::int8_t type;
    std::uint8_t freeSurface;
};

} // namespace

void packParticle(const ParticleSet& p, std::size_t i, std::vector<char>& bytes)
{
    ParticleRecord record{};
    for (int a = 0; a < 3; ++a)
    {
        record.position[a] = p.position[i][a];
        record.velocity[a] = p.velocity[i][a];
    }
    record.pressure = p.pressure[i];
    record.numberDensity = p.numberDensity[i];
    record.density = p.density[i];
    record.id = p.id[i];
    record.type = static_cast<std::int8_t>(p.type[i]);
    record.freeSurface = p.freeSurface[i];
    const std::size_t at = bytes.size();
    bytes.resize(at + sizeof(ParticleRecord));
    std::memcpy(bytes.data() + at, &record, sizeof(ParticleRecord));
}

void unpackParticles(const std::vector<std::vector<char>>& received, ParticleSet& p)
{
    for (const auto& bytes : received)
        for (std::size_t at = 0; at + sizeof(ParticleRecord) <= bytes.size();
             at += sizeof(ParticleRecord))
        {
            ParticleRecord record;
            std::memcpy(&record, bytes.data() + at, sizeof(ParticleRecord));
            p.position.emplace_back(record.position[0], record.position[1], record.position[2]);
            p.velocity.emplace_back(record.velocity[0], record.velocity[1], record.velocity[2]);
            p.pressure.push_back(record.pressure);
            p.numberDensity.push_back(record.numberDensity);
            p.density.push_back(record.density);
            p.freeSurface.push_back(record.freeSurface);
            p.type.push_back(static_cast<ParticleType>(record.type));
            p.id.push_back(record.id);
        }
}

} // namespace mps::parallel
