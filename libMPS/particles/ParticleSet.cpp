#include "particles/ParticleSet.hpp"

#include <algorithm>

namespace mps {

std::string typeName(ParticleType type)
{
    switch (type)
    {
    case ParticleType::fluid: return "fluid";
    case ParticleType::wall: return "wall";
    case ParticleType::dummy: return "dummy";
    case ParticleType::inactive: return "inactive";
    }
    return "unknown";
}

void ParticleSet::resize(std::size_t n)
{
    position.resize(n, Vector::Zero());
    velocity.resize(n, Vector::Zero());
    pressure.resize(n, 0.0);
    numberDensity.resize(n, 0.0);
    density.resize(n, 0.0);
    freeSurface.resize(n, 0);
    type.resize(n, ParticleType::fluid);
    id.resize(n, 0);
}

void ParticleSet::add(const Vector& r, ParticleType t, label particleId)
{
    position.push_back(r);
    velocity.push_back(Vector::Zero());
    pressure.push_back(0.0);
    numberDensity.push_back(0.0);
    density.push_back(0.0);
    freeSurface.push_back(0);
    type.push_back(t);
    id.push_back(particleId);
}

label ParticleSet::count(ParticleType t) const
{
    return static_cast<label>(std::count(type.begin(), type.end(), t));
}

bool ParticleSet::hasDensity() const
{
    return std::any_of(density.begin(), density.end(), [](scalar rho) { return rho != 0; });
}

namespace {

template <class Array>
void gather(Array& values, const std::vector<int>& order, Array& scratch)
{
    scratch.resize(values.size());
    for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = values[order[k]];
    values.swap(scratch);
}

} // namespace

void ParticleSet::permute(const std::vector<int>& order, ParticleSet& scratch)
{
    gather(position, order, scratch.position);
    gather(velocity, order, scratch.velocity);
    gather(pressure, order, scratch.pressure);
    gather(numberDensity, order, scratch.numberDensity);
    gather(density, order, scratch.density);
    gather(freeSurface, order, scratch.freeSurface);
    gather(type, order, scratch.type);
    gather(id, order, scratch.id);
}

} // namespace mps
