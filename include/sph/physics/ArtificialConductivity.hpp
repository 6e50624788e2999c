// ArtificialConductivity: Price's artificial thermal conductivity, which smooths the internal
// energy across discontinuities so that contact discontinuities and strong shocks carry no
// spurious pressure blip; per-material strengths.
#pragma once
#include <vector>

#include "sph/physics/PhysicsTerm.hpp"

namespace sph {

/// Artificial conductivity (Price 2008, J. Comput. Phys. 227:10040, the conduction part of its
/// dissipative energy equation):
///   de_i/dt += sum_j m_j alpha_ij v_ij^u (e_i - e_j) / rhobar_ij (xhat_ij . grad_i W_ij),
/// with the signal speed v_ij^u = sqrt(|p_i - p_j| / rhobar_ij), rhobar_ij = (rho_i + rho_j) / 2 and
/// alpha_ij = (alpha_i + alpha_j) / 2 from each material's `conductivity_alpha` (default: the term's
/// `alpha`, 1). Here xhat_ij . grad_i W_ij = G_ij r_ij <= 0, so heat flows from hot to cold, and the
/// pairwise antisymmetry conserves the total internal energy. Fluid pairs only. The term evolves e (it
/// changes it even without an energy equation) and writes its own rate to the snapshots
/// (ConductionRates). Step limit: the explicit diffusion limit dt <= h^2 / (2 d kappa) with the
/// conductivity kappa = alpha v^u h / 2 of this form, i.e. dt <= h_i / (d alpha_i max_j v_ij^u).
class ArtificialConductivity final : public PhysicsTerm {
 public:
  explicit ArtificialConductivity(std::vector<double> alphaPerMaterial) : alpha_(std::move(alphaPerMaterial)) {}
  std::string name() const override { return "artificial_conductivity"; }
  Stage stage() const override { return Stage::Force; }
  void declareState(StateDeclaration& state, const SceneConfig& scene) override;
  void compute(PhysicsContext& ctx) override;
  void voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const override;

 private:
  std::vector<double> alpha_;      ///< per material
  int rateField_ = -1;             ///< the extra field "conduction rate"
  std::vector<double> signalMax_;  ///< per owned particle, max_j alpha_ij v_ij^u of the last compute
  int dimension_ = 1;
};

}  // namespace sph
