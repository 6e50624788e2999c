// HydroTerms: the pair loops of summation density, equation of state, pressure gradient,
// Monaghan artificial viscosity and the energy equation (equations cited in HydroTerms.hpp).
#include "sph/physics/HydroTerms.hpp"

#include <algorithm>
#include <cmath>

#include "sph/neighbours/PairView.hpp"

namespace sph {

void SummationDensity::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (p.isBoundary[i] && !includeBoundary_) continue;  // boundary particles keep their (rest) density
    double rho = p.mass[i] * nl.selfW[i];
    for (std::size_t k = nl.offset[i]; k < nl.offset[i + 1]; ++k) rho += p.mass[nl.index[k]] * nl.W[k];
    p.rho[i] = rho;
  }
}

void ContinuityDensity::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  const auto& materials = ctx.scene.materials;
  // The diffusion reads the neighbours' densities, which the halo carries only from the Thermo
  // refresh before the forces: fetch this step's (predicted) densities now.
  if (diffusion_ > 0.0 && ctx.refreshHalo) ctx.refreshHalo(p.rho, 1);
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    double rate = 0.0;
    if (!p.isBoundary[i]) {
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        rate += p.mass[pair.j] * pair.G * dot(p.velPred[i] - p.velPred[pair.j], pair.xij);
      });
      if (diffusion_ > 0.0) {
        // delta-SPH diffusion (Molteni & Colagrossi 2009, eq. 9): (x_ji . grad_i W_ij) / r^2 = -G_ij.
        const double c0 = materials[static_cast<std::size_t>(p.material[i])].eos->referenceSoundSpeed();
        double diffusive = 0.0;
        forEachNeighbour(p, nl, i, [&](const PairView& pair) {
          const std::uint32_t j = pair.j;
          if (p.isBoundary[j]) return;
          diffusive += pair.hij * 2.0 * (p.rho[j] - p.rho[i]) * (-pair.G) * p.mass[j] / p.rho[j];
        });
        rate += diffusion_ * c0 * diffusive;
      }
    }
    p.drhodt[i] = rate;
  }
}

void EquationOfState::declareState(StateDeclaration& state, const SceneConfig& scene) {
  state.uses(Field::Pressure);
  state.uses(Field::SoundSpeed);
  for (const auto& material : scene.materials)
    if (material.eos && material.eos->usesInternalEnergy()) {
      state.uses(Field::InternalEnergy);
      state.uses(Field::PredictedInternalEnergy);
    }
}

void EquationOfState::compute(PhysicsContext& ctx) {
  // One call of the material's model per run of consecutive particles of that material (the
  // models are in src/eos/, their equations cited there); the background pressure is added to
  // barotropic pressures only.
  Particles& p = ctx.fluid;
  const auto& materials = ctx.scene.materials;
  for (std::size_t begin = 0, end = 0; begin < p.nOwned; begin = end) {
    const std::int32_t m = p.material[begin];
    for (end = begin + 1; end < p.nOwned && p.material[end] == m;) ++end;
    const EquationOfStateModel& eos = *materials[static_cast<std::size_t>(m)].eos;
    // the state holds e only when some material's model reads it (declareState)
    const double* energy = p.has(Field::PredictedInternalEnergy) ? p.uPred.data() + begin : nullptr;
    eos.compute(p.rho.data() + begin, energy, p.pressure.data() + begin, p.soundSpeed.data() + begin, end - begin);
    if (eos.barotropic())
      for (std::size_t i = begin; i < end; ++i) p.pressure[i] += background_;
  }
  if (extrapolateBoundary_) extrapolateToBoundary(ctx);
}

void EquationOfState::extrapolateToBoundary(PhysicsContext& ctx) const {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  ctx.refreshHalo(p.pressure, 1);  // the fluid neighbours' pressures of this step
  const auto& materials = ctx.scene.materials;
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (!p.isBoundary[i]) continue;
    const ShepardSum<double> fluid = fluidShepardSum(p, nl, i, p.pressure);
    const double sum = fluid.sum, weight = fluid.weight;
    if (!(weight > 0.0)) continue;  // no fluid in reach: the particle keeps the state of its own density
    // barotropic models only (the others are refused when the term is built)
    const EquationOfStateModel& eos = *materials[static_cast<std::size_t>(p.material[i])].eos;
    p.pressure[i] = sum / weight;                                   // Adami et al. 2012, eq. 27 (no body force)
    p.rho[i] = eos.densityOfPressure(p.pressure[i] - background_);  // their eq. 28
    p.soundSpeed[i] = eos.soundSpeed(p.rho[i], 0.0);                // barotropic: independent of e
  }
}

void EquationOfState::voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const {
  const Particles& p = ctx.fluid;
  double best = vote.dt;
  for (std::size_t i = 0; i < p.nOwned; ++i)
    if (p.soundSpeed[i] > 0) best = std::min(best, ctx.gradientLength * p.h[i] / p.soundSpeed[i]);
  vote.offer(best, "cfl_sound");
}

void PressureGradient::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    const double pi = p.pressure[i] / (p.rho[i] * p.rho[i]);
    Vec3 a;
    forEachNeighbour(p, nl, i, [&](const PairView& pair) {
      const std::uint32_t j = pair.j;
      const double pj = p.pressure[j] / (p.rho[j] * p.rho[j]);
      const double s = p.mass[j] * (pi + pj) * pair.G;
      a -= s * pair.xij;
    });
    p.accel[i] += a;
  }
}

void ArtificialViscosity::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  const bool hasEnergyRate = p.has(Field::InternalEnergyRate);
  muMax_.assign(p.nOwned, 0.0);
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    Vec3 a;
    double dudt = 0.0, muMax = 0.0;
    forEachNeighbour(p, nl, i, [&](const PairView& pair) {
      const std::uint32_t j = pair.j;
      const Vec3& xij = pair.xij;
      const Vec3 vij = p.velPred[i] - p.velPred[j];
      const double vx = dot(vij, xij);
      if (vx >= 0.0) return;
      const double hij = pair.hij;
      const double mu = hij * vx / (pair.r2 + eta2Factor_ * hij * hij);
      const double cbar = 0.5 * (p.soundSpeed[i] + p.soundSpeed[j]);
      const double rhobar = 0.5 * (p.rho[i] + p.rho[j]);
      const double piij = (-alpha_ * cbar * mu + beta_ * mu * mu) / rhobar;
      const double s = p.mass[j] * piij * pair.G;  // m_j Pi_ij G_ij; grad_i W_ij = G_ij x_ij
      a -= s * xij;
      dudt += 0.5 * s * vx;
      muMax = std::max(muMax, -mu);
    });
    p.accel[i] += a;
    if (hasEnergyRate) p.dudt[i] += dudt;
    muMax_[i] = muMax;
  }
}

void ArtificialViscosity::voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const {
  const Particles& p = ctx.fluid;
  double best = vote.dt;
  for (std::size_t i = 0; i < p.nOwned && i < muMax_.size(); ++i) {
    const double signal = p.soundSpeed[i] + 0.6 * (alpha_ * p.soundSpeed[i] + beta_ * muMax_[i]);
    if (signal > 0) best = std::min(best, ctx.gradientLength * p.h[i] / signal);
  }
  vote.offer(best, "cfl_artificial_viscosity");
}

void EnergyEquation::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  const bool lagrangian = form_ == Form::Lagrangian;
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    const double pi = p.pressure[i] / (p.rho[i] * p.rho[i]);
    double dudt = 0.0;
    if (lagrangian) {
      // (p_i/rho_i^2) sum_j m_j v_ij . grad_i W_ij (Price 2012, eq. 35 with Omega = 1)
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        dudt += p.mass[pair.j] * pair.G * dot(p.velPred[i] - p.velPred[pair.j], pair.xij);
      });
      dudt *= pi;
    } else {
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        const std::uint32_t j = pair.j;
        const double pj = p.pressure[j] / (p.rho[j] * p.rho[j]);
        const Vec3 vij = p.velPred[i] - p.velPred[j];
        dudt += 0.5 * p.mass[j] * (pi + pj) * pair.G * dot(vij, pair.xij);
      });
    }
    p.dudt[i] += dudt;
  }
}

void EnergyEquation::voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const {
  if (!energyRateLimit_) return;
  const Particles& p = ctx.fluid;
  double best = vote.dt;
  for (std::size_t i = 0; i < p.nOwned; ++i)
    if (!p.isBoundary[i] && p.dudt[i] < 0.0 && p.u[i] > 0.0) best = std::min(best, p.u[i] / -p.dudt[i]);
  vote.offer(best, "energy_rate");
}

}  // namespace sph
