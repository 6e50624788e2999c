// ArtificialConductivity: the pair loop and the step limit of Price's artificial conductivity
// (equations in ArtificialConductivity.hpp).
#include "sph/physics/ArtificialConductivity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/neighbours/PairView.hpp"

namespace sph {

void ArtificialConductivity::declareState(StateDeclaration& state, const SceneConfig& scene) {
  if (alpha_.size() != scene.materials.size()) throw std::invalid_argument("needs one conductivity alpha per material");
  dimension_ = scene.dimension;
  state.uses(Field::Pressure);
  state.evolves(Field::InternalEnergy, Field::PredictedInternalEnergy, Field::InternalEnergyRate);
  FieldSpec rate;
  rate.name = "conduction rate";
  rate.components = 1;
  rate.quantity = Quantity::SpecificEnergyRate;
  rate.dataset = "ConductionRates";
  rateField_ = state.addField(rate);
}

void ArtificialConductivity::compute(PhysicsContext& ctx) {
  Particles& p = ctx.fluid;
  const NeighbourList& nl = ctx.neighbours;
  const int field = p.layout().extraIndex("conduction rate");
  if (field < 0 || !p.has(Field::InternalEnergyRate))
    throw std::logic_error("artificial_conductivity: the particles lack the state the term declared");
  std::vector<double>& conduction = p.extra[static_cast<std::size_t>(field)];
  signalMax_.assign(p.nOwned, 0.0);
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    double rate = 0.0, signalMax = 0.0;
    if (!p.isBoundary[i]) {
      const double alphaI = alpha_[static_cast<std::size_t>(p.material[i])];
      forEachNeighbour(p, nl, i, [&](const PairView& pair) {
        const std::uint32_t j = pair.j;
        if (p.isBoundary[j]) return;
        const double alphaIJ = 0.5 * (alphaI + alpha_[static_cast<std::size_t>(p.material[j])]);
        const double rhobar = 0.5 * (p.rho[i] + p.rho[j]);
        const double signal = std::sqrt(std::fabs(p.pressure[i] - p.pressure[j]) / rhobar);
        // xhat . grad_i W = G r
        rate += p.mass[j] * alphaIJ * signal * (p.uPred[i] - p.uPred[j]) / rhobar * pair.G * std::sqrt(pair.r2);
        signalMax = std::max(signalMax, alphaIJ * signal);
      });
    }
    conduction[i] = rate;
    p.dudt[i] += rate;
    signalMax_[i] = signalMax;
  }
}

void ArtificialConductivity::voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const {
  const Particles& p = ctx.fluid;
  double best = vote.dt;
  for (std::size_t i = 0; i < p.nOwned && i < signalMax_.size(); ++i)
    if (signalMax_[i] > 0) best = std::min(best, p.h[i] / (dimension_ * signalMax_[i]));
  vote.offer(best, "artificial_conductivity");
}

}  // namespace sph
