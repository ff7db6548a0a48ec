#include "io/TimeDirectory.hpp"

#include "core/Error.hpp"
#include "io/Dictionary.hpp"

#include <fstream>
#include <iomanip>

namespace mps::io {

namespace fs = std::filesystem;

void writeTimeDirectory(const fs::path& root, const std::string& name,
                        const ParticleSet& particles, const TimeState& state, WriteFormat format,
                        int precision, const std::function<void(const fs::path&)>& writeUniform)
{
    const fs::path final = root / name;
    const fs::path tmp = root / ("." + name + ".writing");
    fs::remove_all(tmp);
    fs::create_directories(tmp / "uniform");

    labelField type(particles.size());
    labelField surface(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        type[i] = static_cast<label>(particles.type[i]);
        surface[i] = particles.freeSurface[i];
    }
    // positions must round-trip exactly for restart: full precision for them
    writeField(tmp / "position", name, particles.position, format, 17);
    writeField(tmp / "U", name, particles.velocity, format, 17);
    writeField(tmp / "p", name, particles.pressure, format, 17);
    writeField(tmp / "n", name, particles.numberDensity, format, precision);
    // the weakly compressible scheme's state (its pressure is clamped: not a restart's source)
    if (particles.hasDensity()) writeField(tmp / "rho", name, particles.density, format, 17);
    writeField(tmp / "freeSurface", name, surface, format, precision);
    writeField(tmp / "type", name, type, format, precision);
    writeField(tmp / "id", name, particles.id, format, precision);
    {
        std::ofstream os(tmp / "uniform" / "time");
        writeFoamHeader(os, "dictionary", name + "/uniform", "time");
        os << std::setprecision(17) << "value       " << state.value << ";\n"
           << "name        \"" << name << "\";\n"
           << "index       " << state.index << ";\n"
           << "deltaT      " << state.deltaT << ";\n";
        if (!os) throw FatalError("error writing " + (tmp / "uniform" / "time").string());
    }
    if (writeUniform) writeUniform(tmp / "uniform");
    // replace an existing directory of the same name only once the new one is complete
    if (fs::exists(final))
    {
        const fs::path old = root / ("." + name + ".old");
        fs::remove_all(old);
        fs::rename(final, old);
        fs::rename(tmp, final);
        fs::remove_all(old);
    }
    else
        fs::rename(tmp, final);
}

ParticleSet readTimeDirectory(const fs::path& root, const std::string& name)
{
    const fs::path dir = root / name;
    if (!fs::is_directory(dir))
        throw FatalError("time directory \"" + name + "\" does not exist in case \"" +
                         root.string() + "\"");
    for (const char* f : {"position", "type"})
        if (!fs::exists(dir / f))
            throw FatalError("cannot find field file \"" + name + "/" + f +
                             "\" (run createParticles to make the initial time)");

    ParticleSet particles;
    particles.position = readVectorField(dir / "position");
    const std::size_t n = particles.position.size();
    particles.resize(n);

    auto checkSize = [&](std::size_t size, const char* field) {
        if (size != n)
            throw FatalIOError("field " + std::string(field) + " has " + std::to_string(size) +
                                   " values but position has " + std::to_string(n),
                               (dir / field).string(), 1);
    };
    const labelField type = readLabelField(dir / "type");
    checkSize(type.size(), "type");
    for (std::size_t i = 0; i < n; ++i)
    {
        if (type[i] < 0 || type[i] > 3)
            throw FatalIOError("particle type " + std::to_string(type[i]) + " of particle " +
                                   std::to_string(i) +
                                   " is not one of 0 (fluid), 1 (wall), 2 (dummy), 3 (inactive)",
                               (dir / "type").string(), 1);
        particles.type[i] = static_cast<ParticleType>(type[i]);
    }
    if (fs::exists(dir / "id"))
    {
        particles.id = readLabelField(dir / "id");
        checkSize(particles.id.size(), "id");
    }
    else
        for (std::size_t i = 0; i < n; ++i) particles.id[i] = static_cast<label>(i);
    if (fs::exists(dir / "U"))
    {
        particles.velocity = readVectorField(dir / "U");
        checkSize(particles.velocity.size(), "U");
    }
    if (fs::exists(dir / "p"))
    {
        particles.pressure = readScalarField(dir / "p");
        checkSize(particles.pressure.size(), "p");
    }
    if (fs::exists(dir / "n"))
    {
        particles.numberDensity = readScalarField(dir / "n");
        checkSize(particles.numberDensity.size(), "n");
    }
    if (fs::exists(dir / "rho"))
    {
        particles.density = readScalarField(dir / "rho");
        checkSize(particles.density.size(), "rho");
    }
    if (fs::exists(dir / "freeSurface"))
    {
        const labelField s = readLabelField(dir / "freeSurface");
        checkSize(s.size(), "freeSurface");
        for (std::size_t i = 0; i < n; ++i) particles.freeSurface[i] = s[i] != 0;
    }
    return particles;
}

TimeState readTimeState(const fs::path& root, const std::string& name, scalar value)
{
    TimeState state;
    state.value = value;
    const fs::path file = root / name / "uniform" / "time";
    if (!fs::exists(file)) return state;
    const Dictionary d = Dictionary::read(file, name + "/uniform/time");
    state.value = d.get<scalar>("value");
    state.index = d.get<label>("index");
    state.deltaT = d.get<scalar>("deltaT");
    return state;
}

} // namespace mps::io
