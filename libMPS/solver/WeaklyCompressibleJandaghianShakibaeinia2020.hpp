#pragma once
// A weakly compressible explicit MPS: the pressure from an equation of state instead of the
// pressure Poisson equation, after the enhanced weakly compressible MPS of Jandaghian &
// Shakibaeinia 2020 (Comput. Methods Appl. Mech. Eng. 360:112771; explicit MPS: Oochi et al.
// 2010, Shakibaeinia & Jin 2010). Selected by pressureScheme { model weaklyCompressible; }.
//   Drho_i/Dt = -rho_i <div u>_i + delta c0 re D_i                 continuity + density diffusion
//     <div u>_i = d/n0 sum_j (u_j - u_i).r_ij/|r_ij|^2 w_ij      (the divergence of eq. 9's pair
//                 vector, over fluid, wall and, with a wall-pressure model, dummy neighbours)
//     D_i       the delta-MPS diffusion, operators/DensityDiffusionMolteniColagrossi2009.hpp
//   p_i = c0^2 rho0/gamma [(rho_i/rho0)^gamma - 1]       Tait (Monaghan 1994, J. Comput. Phys.
//                                                        110:399)
//   Du_i/Dt = -1/rho_i d/n0 sum_j (p_i + p_j) r_ij/|r_ij|^2 w_ij + nu <lap u>_i + g
//             (the pairwise, momentum-conserving pressure gradient: equal and opposite pair
//             forces; exact for a linear field inside a lattice)
// with r_ij = r_j - r_i, the gradient's radius and weights, n0 its reference value. Wall
// particles evolve a density too (their continuity sees the fluid moving towards them, with
// their own velocity where they move); dummy particles take the wall-pressure model's pressure
// (Adami2012: the fluid pressure extrapolated with rho (g - a_wall) . r). Negative pressure is
// set to 0 in the momentum equation (clampNegative yes): the pair term (p_i + p_j) of two
// particles at negative pressure pulls them together, the tensile instability, which nothing
// here corrects; the density is kept.
// Time integration: symplectic Euler in ceil(dt / (courant L0/c0)) substeps of each step dt of
// controlDict: u^{k+1} = u^k + h a(r^k, rho^k, u^k); rho^{k+1} = rho^k + h Drho/Dt(r^k, u^{k+1});
// r^{k+1} = r^k + h u^{k+1}, the walls of moving parts to t^{k+1} (MovingWalls.hpp); then the
// shifting model, every substep. No PPE, no free-surface boundary condition (at the surface rho
// stays near rho0, so p near 0): the freeSurface detector only flags particles for the shifting
// model, the wall-pressure model (Adami2012 skips flagged sources) and the output. Not read:
// system/mpsSolution's pressure, collision and wallRepulsion, system/mpsSchemes' gradient and
// positionUpdate (named once in the log when present).
// weaklyCompressibleCoeffs { soundSpeed c0 [m/s]; gamma 7; densityDiffusion 0.1; courant 0.2;
// clampNegative yes; artificialViscosity 0; wallParticles continuity; shiftingInContinuity no;
// neighbourSkin 0; }:
// artificialViscosity is Monaghan's alpha as a Laplacian viscosity nu = alpha c0 re / (2 (d + 2));
// wallParticles extrapolated gives the wall particles the fluid pressure extrapolated as the
// dummies' (Adami et al. 2012, eq. 27) instead of their own density's; shiftingInContinuity yes
// takes the shifts dr into the density, rho_i <- rho_i (1 - <div dr>_i); neighbourSkin s > 0
// (in L0) searches once a step for the candidates within re + s L0 and filters them in the
// later substeps (neighbours/VerletList.hpp; s = 0: a search every substep). docs/method.md has the choices and their
// measured results.
// The density is the particles' field rho (ParticleSet::density): written with each time and
// read back on a restart, so that a restarted run continues bit for bit; a start time without
// it (createParticles) takes it from the pressure. In a parallel run each substep refreshes
// the ghosts of the halo built at the start of the step (velocity after the momentum
// equation, density after the continuity equation, positions after the move and the
// shifting, pressure after the walls', n and the surface flags after their detection).

#include "neighbours/VerletList.hpp"
#include "solver/PressureScheme.hpp"

namespace mps::solver {

/// The weakly compressible MPS: equation of state, continuity, explicit substeps.
class WeaklyCompressibleJandaghianShakibaeinia2020 : public PressureScheme
{
public:
    /// From weaklyCompressibleCoeffs; the density of the fluid and wall particles from the
    /// start time's rho, or from their pressure by the inverse of the Tait equation.
    /// solution: system/mpsSolution (its entries of the semi-implicit scheme are named in the
    /// log as unused).
    WeaklyCompressibleJandaghianShakibaeinia2020(const io::Dictionary& dict,
                                                 const io::Dictionary& solution, FlowState& flow);
    word name() const override { return "weaklyCompressible"; }
    void advance(scalar t, scalar dt) override;
    /// The number of substeps and the range of rho/rho0 - 1 over the fluid.
    void report(std::ostream& os) const override;
    /// With a neighbour skin: how many substeps searched and how many filtered.
    std::string summary() const override;

    /// p = c0^2 rho0/gamma ((rho/rho0)^gamma - 1)  [Tait; Monaghan 1994]
    static scalar taitPressure(scalar rho, scalar rho0, scalar c0, scalar gamma);
    /// The inverse: rho = rho0 (1 + gamma p/(rho0 c0^2))^(1/gamma).
    static scalar taitDensity(scalar p, scalar rho0, scalar c0, scalar gamma);

    /// ceil(dt / (courant L0 / c0)): the substeps of a step dt.
    label substeps(scalar dt) const;
    scalar soundSpeed() const { return c0_; }

private:
    void initialWallPressure();
    void initialDensity();
    void extrapolateWallPressure();
    /// From t - h to t (first: the step's first substep).
    void substep(scalar h, scalar t, bool first);
    void findNeighbours(bool firstSubstep);
    void detectFreeSurface();
    void equationOfState();
    void assignWallPressure();
    void accelerate(scalar h);
    void continuity(scalar h);
    void move(scalar h);
    void shiftParticles();
    void continuityOfShifts();

    FlowState& flow_;
    scalar c0_ = 0, gamma_ = 7, delta_ = 0.1, courant_ = 0.2;
    bool clampNegative_ = true;
    scalar alpha_ = 0; ///< artificial viscosity
    bool extrapolatedWalls_ = false; ///< wall particles: extrapolated pressure, not continuity
    bool shiftingInContinuity_ = false; ///< the shifts' divergence changes the density
    vectorField shift_; ///< positions before the shifting, then the shifts
    VerletList neighbourSearch_; ///< a search every substep, or with neighbourSkin one a step
    vectorField positionStart_; ///< parallel: where the step started (the halo's margin)
    scalarField divergence_, diffusion_;
    vectorField acceleration_;
    label lastSubsteps_ = 0;
    bool logged_ = false;
};

} // namespace mps::solver
