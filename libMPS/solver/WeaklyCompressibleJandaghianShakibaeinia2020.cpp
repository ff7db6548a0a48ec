#include "solver/WeaklyCompressibleJandaghianShakibaeinia2020.hpp"

#include "core/Error.hpp"
#include "operators/DensityDiffusionMolteniColagrossi2009.hpp"
#include "operators/Operators.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

namespace mps::solver {

namespace {
const bool added = pressureSchemes().add<WeaklyCompressibleJandaghianShakibaeinia2020>(
    "weaklyCompressible");

/// The line of a keyword of dict, or of dict itself when it is absent.
int lineOf(const io::Dictionary& dict, const std::string& keyword)
{
    return dict.found(keyword) ? dict.entry(keyword).line : dict.line();
}

/// neighbourSkin of weaklyCompressibleCoeffs, in L0 (0: a search every substep).
scalar neighbourSkin(const io::Dictionary& dict)
{
    const scalar skin = dict.getOrDefault<scalar>("neighbourSkin", 0.0);
    if (skin < 0)
        dict.fatal("neighbourSkin must be 0 (a search every substep) or positive (in L0)",
                   lineOf(dict, "neighbourSkin"));
    return skin;
}
} // namespace

scalar WeaklyCompressibleJandaghianShakibaeinia2020::taitPressure(scalar rho, scalar rho0,
                                                                  scalar c0, scalar gamma)
{
    return c0 * c0 * rho0 / gamma * (std::pow(rho / rho0, gamma) - 1);
}

scalar WeaklyCompressibleJandaghianShakibaeinia2020::taitDensity(scalar p, scalar rho0, scalar c0,
                                                                 scalar gamma)
{
    return rho0 * std::pow(1 + gamma * p / (rho0 * c0 * c0), 1 / gamma);
}

WeaklyCompressibleJandaghianShakibaeinia2020::WeaklyCompressibleJandaghianShakibaeinia2020(
    const io::Dictionary& parent, const io::Dictionary& solution, FlowState& flow)
    : flow_(flow), neighbourSearch_(flow.properties.dimension,
                                    neighbourSkin(io::coeffsDict(parent, "weaklyCompressible")) *
                                        flow.properties.L0)
{
    if (flow_.movingWalls.hasBodies())
        throw FatalError("floating bodies (constant/motionProperties) move with pressureScheme "
                         "semiImplicit only so far (system/mpsSolution)");
    const io::Dictionary dict = io::coeffsDict(parent, "weaklyCompressible");
    dict.checkKeywords({"soundSpeed", "gamma", "densityDiffusion", "courant", "clampNegative",
                        "artificialViscosity", "wallParticles", "shiftingInContinuity",
                        "neighbourSkin"});
    if (!dict.found("soundSpeed"))
        dict.fatal("weaklyCompressibleCoeffs needs soundSpeed, the speed of sound c0 in m/s "
                   "(about 10 times the fastest flow speed)",
                   dict.line());
    c0_ = dict.get<scalar>("soundSpeed");
    gamma_ = dict.getOrDefault<scalar>("gamma", 7.0);
    delta_ = dict.getOrDefault<scalar>("densityDiffusion", 0.1);
    courant_ = dict.getOrDefault<scalar>("courant", 0.2);
    clampNegative_ = dict.getOrDefault<bool>("clampNegative", true);
    alpha_ = dict.getOrDefault<scalar>("artificialViscosity", 0.0);
    shiftingInContinuity_ = dict.getOrDefault<bool>("shiftingInContinuity", false);
    extrapolatedWalls_ =
        dict.getWordOrDefault("wallParticles", {"continuity", "extrapolated"}, "continuity") ==
        "extrapolated";
    if (c0_ <= 0) dict.fatal("soundSpeed must be positive (m/s)", lineOf(dict, "soundSpeed"));
    if (gamma_ < 1) dict.fatal("gamma must be at least 1", lineOf(dict, "gamma"));
    if (delta_ < 0)
        dict.fatal("densityDiffusion must be 0 (none) or positive",
                   lineOf(dict, "densityDiffusion"));
    if (courant_ <= 0 || courant_ > 1)
        dict.fatal("courant must be in (0, 1] (the substep is courant L0 / soundSpeed)",
                   lineOf(dict, "courant"));
    std::cout << "    soundSpeed " << c0_ << " m/s, gamma " << gamma_ << ", densityDiffusion "
              << delta_ << ", courant " << courant_ << ", negative pressure "
              << (clampNegative_ ? "set to 0" : "kept") << " in the momentum equation, shifts "
              << (shiftingInContinuity_ ? "in" : "not in") << " the continuity equation\n"
              << "    neighbours: ";
    if (neighbourSearch_.skin() > 0)
        std::cout << "a search each step with a skin of "
                  << neighbourSearch_.skin() / flow_.properties.L0
                  << " L0, filtered in the later substeps\n";
    else
        std::cout << "a search every substep\n";
    std::cout << "    no pressure Poisson equation and no free-surface condition: the "
                 "freeSurface model flags particles for shifting, wall pressure and output only"
              << std::endl;
    reportUnused(name(), solution, {"pressure", "collision", "wallRepulsion"});
    reportUnused(name(), flow_.schemes, {"gradient", "positionUpdate"});
    if (!flow_.wallPressure->dummiesInGradient())
        std::cout << "    wall pressure none: the dummy particles carry no pressure, the walls "
                     "push with their inner layer alone (Adami2012 recommended)"
                  << std::endl;

    initialWallPressure();
    initialDensity();
}

// The start time's rho if it has one (a restart), else the Tait density of the written
// pressure (createParticles: the hydrostatic pressure; a time written by the semi-implicit
// scheme: its PPE pressure); the dummies' density is not used.
void WeaklyCompressibleJandaghianShakibaeinia2020::initialDensity()
{
    ParticleSet& particles = flow_.particles;
    const bool restart = flow_.sumOverRanks(particles.hasDensity() ? 1 : 0) > 0;
    std::cout << "    density " << (restart ? "from the start time's rho" : "from the pressure")
              << std::endl;
    if (restart) return;
    const scalar rho0 = flow_.properties.rho;
    particles.density.assign(particles.size(), rho0);
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.hasPressure(i))
            particles.density[i] =
                taitDensity(std::max(particles.pressure[i], 0.0), rho0, c0_, gamma_);
}

// createParticles gives the wall particles p = 0 (the PPE needs no initial pressure), but here it
// is the initial state: at 0 the walls would give way under the fluid. A fresh start (every
// wall at p = 0) takes the extrapolation from the fluid; a restart keeps the written pressure.
void WeaklyCompressibleJandaghianShakibaeinia2020::initialWallPressure()
{
    ParticleSet& particles = flow_.particles;
    label pressurised = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
        if (particles.type[i] == ParticleType::wall && particles.pressure[i] != 0) ++pressurised;
    if (flow_.sumOverRanks(pressurised) > 0) return;
    // decomposed: the fluid of the neighbouring ranks as ghosts, for the walls beside it
    if (flow_.parallel) flow_.parallel->startStep(particles);
    flow_.findNeighbours();
    extrapolateWallPressure();
    if (flow_.parallel) flow_.parallel->endStep(particles);
}

// p_w = sum_f w_wf [p_f + rho0 (g - a_w).(r_w - r_f)] / sum_f w_wf over the fluid neighbours f
// [Adami et al. 2012, eq. 27, as WallPressureAdami2012.hpp; a_w that of a moving part]
void WeaklyCompressibleJandaghianShakibaeinia2020::extrapolateWallPressure()
{
    ParticleSet& particles = flow_.particles;
    const NeighbourList& list = flow_.neighbours;
    const std::vector<scalar>& w = flow_.weights.gradient;
    const scalar rho0 = flow_.properties.rho;
    const Vector& g = flow_.properties.g;
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (particles.type[i] != ParticleType::wall) continue;
        const Vector apparentGravity = g - flow_.movingWalls.acceleration(particles, i);
        scalar sumW = 0, sumP = 0;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const int j = list.index[k];
            if (!particles.isFluid(j) || w[k] <= 0) continue;
            sumW += w[k];
            sumP += w[k] * (particles.pressure[j] +
                            rho0 * apparentGravity.dot(particles.position[i] -
                                                       particles.position[j]));
        }
        particles.pressure[i] = sumW > 0 ? std::max(sumP / sumW, 0.0) : 0.0;
    }
}

label WeaklyCompressibleJandaghianShakibaeinia2020::substeps(scalar dt) const
{
    const scalar h = courant_ * flow_.properties.L0 / c0_;
    // a step that is a whole number of substeps up to round-off is not given one more
    return std::max<label>(1, static_cast<label>(std::ceil(dt / h * (1 - 1e-12))));
}

void WeaklyCompressibleJandaghianShakibaeinia2020::advance(scalar t, scalar dt)
{
    const label n = substeps(dt);
    const scalar h = dt / static_cast<scalar>(n);
    if (!logged_ || n != lastSubsteps_)
        std::cout << "weaklyCompressible: deltaT " << dt << " s in " << n << " substeps of " << h
                  << " s (courant " << courant_ << " x L0/c0)" << std::endl;
    logged_ = true;
    lastSubsteps_ = n;
    if (flow_.parallel) positionStart_ = flow_.particles.position;
    // the last substep ends at t + dt exactly, where the Solver's time is after the step
    for (label k = 0; k < n; ++k)
        substep(h, k + 1 == n ? t + dt : t + static_cast<scalar>(k + 1) * h, k == 0);
    // the written and probed pressure is that of the final density
    equationOfState();
}

// One substep, from t - h to t: the verbs of symplectic Euler with the walls' pressure before
// the momentum equation and the shifting after the move
void WeaklyCompressibleJandaghianShakibaeinia2020::substep(scalar h, scalar t, bool first)
{
    findNeighbours(first);
    detectFreeSurface();
    equationOfState();
    assignWallPressure();
    accelerate(h);
    continuity(h);
    move(h);
    flow_.moveWalls(t);
    shiftParticles();
    if (flow_.parallel) flow_.checkHaloMargin(positionStart_);
}

// The step's first substep searches (the Solver may have reordered or, in parallel, migrated
// the particles before it); with a skin the later ones filter its candidates
void WeaklyCompressibleJandaghianShakibaeinia2020::findNeighbours(bool firstSubstep)
{
    PhaseTimer::Scope scope(flow_.timer, "neighbour search");
    neighbourSearch_.build(flow_.particles, flow_.kernel.maxRadius(), flow_.neighbours,
                           firstSubstep);
    flow_.kernel.weigh(flow_.neighbours, flow_.weights);
}

// n and the surface flags: for the shifting model, Adami's extrapolation and the output only
void WeaklyCompressibleJandaghianShakibaeinia2020::detectFreeSurface()
{
    PhaseTimer::Scope scope(flow_.timer, "free surface");
    ParticleSet& particles = flow_.particles;
    operators::numberDensity(particles, flow_.neighbours, flow_.weights.numberDensity,
                             particles.numberDensity);
    flow_.shareWithHalo(particles.numberDensity);
    flow_.freeSurface->detect(particles, flow_.neighbours, particles.numberDensity,
                              particles.freeSurface);
    flow_.shareWithHalo(particles.freeSurface);
}

// The wall particles' own (continuity) pressure or, with wallParticles extrapolated, Adami's;
// then the dummies' (wallPressure model)
void WeaklyCompressibleJandaghianShakibaeinia2020::assignWallPressure()
{
    PhaseTimer::Scope scope(flow_.timer, "wall pressure");
    ParticleSet& particles = flow_.particles;
    if (extrapolatedWalls_)
    {
        extrapolateWallPressure();
        flow_.shareWithHalo(particles.pressure);
        const scalar rho0 = flow_.properties.rho;
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (particles.type[i] == ParticleType::wall)
                particles.density[i] = taitDensity(particles.pressure[i], rho0, c0_, gamma_);
    }
    flow_.wallPressure->assign(particles, flow_.neighbours, flow_.weights.gradient,
                               flow_.movingWalls);
    flow_.shareWithHalo(particles.pressure);
}

void WeaklyCompressibleJandaghianShakibaeinia2020::shiftParticles()
{
    PhaseTimer::Scope scope(flow_.timer, "shifting");
    ParticleSet& particles = flow_.particles;
    flow_.shareWithHalo(particles.position);
    if (shiftingInContinuity_) shift_ = particles.position;
    flow_.shifting->shift(particles, flow_.neighbours, flow_.weights.gradient, flow_.kernel);
    flow_.shareWithHalo(particles.position);
    if (shiftingInContinuity_) continuityOfShifts();
}

// rho_i <- rho_i (1 - <div dr>_i), dr the shifts, <div> the continuity's divergence: a shift
// that spreads the particles lowers their density as a flow that spread them would, so that
// the density keeps following the particles' spacing (without it the shifting of the Zhou
// case spreads the bulk to n = 0.95 n0 at rho = rho0: docs/method.md)
void WeaklyCompressibleJandaghianShakibaeinia2020::continuityOfShifts()
{
    ParticleSet& particles = flow_.particles;
    const std::size_t n = particles.size();
    for (std::size_t i = 0; i < n; ++i) shift_[i] = particles.position[i] - shift_[i];
    operators::divergence(particles, flow_.neighbours, flow_.weights.gradient, shift_,
                          flow_.kernel.n0Gradient(), flow_.kernel.dimension(), divergence_,
                          flow_.wallPressure->dummiesInGradient());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.hasPressure(i)) particles.density[i] *= 1 - divergence_[i];
    flow_.shareWithHalo(particles.density);
}

// p_i = Tait(rho_i) for the fluid and wall particles (negative values set to 0 if clamped)
void WeaklyCompressibleJandaghianShakibaeinia2020::equationOfState()
{
    PhaseTimer::Scope scope(flow_.timer, "equation of state");
    ParticleSet& particles = flow_.particles;
    const scalar rho0 = flow_.properties.rho;
    const scalar floor = clampNegative_ ? 0.0 : -std::numeric_limits<scalar>::max();
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.hasPressure(i))
            particles.pressure[i] =
                std::max(taitPressure(particles.density[i], rho0, c0_, gamma_), floor);
}

// u^{k+1} = u^k + h [ -1/rho_i d/n0 sum_j (p_i + p_j) r_ij/|r_ij|^2 w_ij + nu <lap u>_i + g ]
void WeaklyCompressibleJandaghianShakibaeinia2020::accelerate(scalar h)
{
    PhaseTimer::Scope scope(flow_.timer, "momentum");
    ParticleSet& particles = flow_.particles;
    const NeighbourList& list = flow_.neighbours;
    const std::vector<scalar>& w = flow_.weights.gradient;
    const bool withDummies = flow_.wallPressure->dummiesInGradient();
    const scalar factor = flow_.kernel.dimension() / flow_.kernel.n0Gradient();
    const auto& props = flow_.properties;
    // Monaghan's artificial viscosity as a Laplacian viscosity: nu = alpha c0 re / (2 (d + 2))
    const scalar nu = props.nu + alpha_ * c0_ * flow_.kernel.reLaplacian() /
                                     (2 * (flow_.kernel.dimension() + 2));
    flow_.laplacian->laplacian(particles, list, flow_.weights, particles.velocity,
                                 acceleration_);
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!particles.isFluid(i)) continue;
        Vector sum = Vector::Zero();
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            const int j = list.index[k];
            if (w[k] <= 0 || !operators::inGradient(particles, j, withDummies)) continue;
            const Vector rij = particles.position[j] - particles.position[i];
            const scalar r2 = rij.squaredNorm();
            if (r2 > 0) sum += (particles.pressure[i] + particles.pressure[j]) * w[k] / r2 * rij;
        }
        const Vector a = -factor / particles.density[i] * sum + nu * acceleration_[i] + props.g;
        particles.velocity[i] += h * a;
    }
    flow_.shareWithHalo(particles.velocity);
}

// rho^{k+1} = rho^k + h [ -rho_i <div u^{k+1}>_i + delta c0 re D_i(rho^k) ]
void WeaklyCompressibleJandaghianShakibaeinia2020::continuity(scalar h)
{
    PhaseTimer::Scope scope(flow_.timer, "continuity");
    ParticleSet& particles = flow_.particles;
    const NeighbourList& list = flow_.neighbours;
    const std::size_t n = particles.size();
    operators::divergence(particles, list, flow_.weights.gradient, particles.velocity,
                          flow_.kernel.n0Gradient(), flow_.kernel.dimension(), divergence_,
                          flow_.wallPressure->dummiesInGradient());
    const scalar rho0 = flow_.properties.rho;
    const scalar diffusion = delta_ * c0_ * flow_.kernel.reLaplacian();
    if (diffusion > 0)
        operators::densityDiffusion(particles, list,
                                    flow_.laplacian->pairWeights(list, flow_.weights),
                                    flow_.laplacian->coefficient(), particles.density,
                                    rho0 / (c0_ * c0_) * flow_.properties.g, diffusion_);
    else
        diffusion_.assign(n, 0.0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.hasPressure(i))
            particles.density[i] +=
                h * (-particles.density[i] * divergence_[i] + diffusion * diffusion_[i]);
    flow_.shareWithHalo(particles.density);
}

// r^{k+1} = r^k + h u^{k+1}
void WeaklyCompressibleJandaghianShakibaeinia2020::move(scalar h)
{
    ParticleSet& particles = flow_.particles;
    const std::size_t n = particles.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (particles.isFluid(i)) particles.position[i] += h * particles.velocity[i];
}

std::string WeaklyCompressibleJandaghianShakibaeinia2020::summary() const
{
    if (neighbourSearch_.skin() == 0) return {};
    return "Neighbour lists (neighbourSkin): " + std::to_string(neighbourSearch_.searches()) +
           " substeps searched, " + std::to_string(neighbourSearch_.filters()) +
           " filtered the last search's candidates";
}

void WeaklyCompressibleJandaghianShakibaeinia2020::report(std::ostream& os) const
{
    const ParticleSet& particles = flow_.particles;
    const scalar rho0 = flow_.properties.rho;
    scalar lo = std::numeric_limits<scalar>::max(), hi = -lo;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (!particles.isFluid(i)) continue;
        const scalar e = particles.density[i] / rho0 - 1;
        lo = std::min(lo, e);
        hi = std::max(hi, e);
    }
    lo = -flow_.maxOverRanks(-lo);
    hi = flow_.maxOverRanks(hi);
    if (hi < lo) lo = hi = 0; // no fluid particle left
    os << "weaklyCompressible:  " << lastSubsteps_ << " substeps, rho/rho0 - 1 in [" << lo << ", "
       << hi << "]\n";
}

} // namespace mps::solver
