// SmoothingLength: the variable smoothing length as a term of the Update stage, switched on by
// smoothing_length.mode: variable.
#pragma once
#include "sph/physics/PhysicsTerm.hpp"

namespace sph {

/// h_i = eta (m_i / rho_i)^(1/d) from this step's density, used from the next step on (Monaghan
/// 2005, Rep. Prog. Phys. 68:1703, eq. 2.19; lagged by one step, not iterated). Boundary particles
/// keep their h.
class VariableSmoothingLength final : public PhysicsTerm {
 public:
  explicit VariableSmoothingLength(double eta) : eta_(eta) {}
  std::string name() const override { return "variable_smoothing_length"; }
  Stage stage() const override { return Stage::Update; }
  void declareState(StateDeclaration& state, const SceneConfig&) override { state.defines(Field::SmoothingLength); }
  void compute(PhysicsContext& ctx) override;

 private:
  double eta_;
};

}  // namespace sph
