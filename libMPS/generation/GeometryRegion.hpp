#pragma once
// A region drawn from a Geometry (a surface or a shape) on the lattice, in one of three roles:
//   solid  an obstacle or a body: the sites inside it, those within wallLayers L0 of its
//          surface wall particles, the deeper ones dummy (as solidBox);
//   wall   a container or a bed: the sites on the side away from the fluid within
//          (wallLayers + dummyLayers) L0 of the surface, wall particles within wallLayers L0,
//          dummy particles behind them (as tank);
//   fluid  water filling the inside, or only its part below fillLevel; with
//          hydrostaticPressure, p = rho |g| (top - r) along the vertical, top half a spacing
//          above the highest particle (as fluidBox).
// Walls are not projected onto a curved surface: a wall particle is a lattice site, so the
// wall layer follows the surface within L0/2 (docs/geometry.md measures what that does to
// the number density beside it).

#include "generation/Geometry.hpp"
#include "generation/Region.hpp"

#include <memory>

namespace mps::generation {

enum class Role
{
    solid,
    wall,
    fluid
};

class GeometryRegion : public Region
{
public:
    GeometryRegion(const io::Dictionary& dict, word name, const RegionSetup& setup, Role role);

    void addTo(ParticleGenerator& generator) const override;
    std::optional<RegionBox> container() const override;
    std::optional<RegionBox> fluid() const override;
    /// <directory>/<name>.vtp: the surface or shape as drawn (for paraMPS).
    std::optional<std::filesystem::path> writeSurface(
        const std::filesystem::path& directory) const override;

    /// The keywords every region of this role takes, beside its geometry's.
    static std::vector<word> keywords(Role role);

protected:
    /// The derived class's shape; called from its constructor. Then reads the keywords that
    /// need the shape (insidePoint).
    void setGeometry(std::unique_ptr<Geometry> geometry);
    const Geometry& geometry() const { return *geometry_; }
    Role role() const { return role_; }
    const RegionSetup& setup() const { return setup_; }

private:
    RegionSetup setup_;
    Role role_;
    std::unique_ptr<Geometry> geometry_;
    int wallLayers_ = 1;
    int dummyLayers_ = 2;
    Vector velocity_ = Vector::Zero();
    bool hydrostatic_ = false;
    std::optional<scalar> fillLevel_;
    bool fluidInside_ = true;  ///< wall role: the fluid is inside the surface
};

/// A shape's role keyword: role solid | wall | fluid.
Role readRole(const io::Dictionary& dict);

} // namespace mps::generation
