// BodyForces: gravity on every fluid particle, and the buoyancy of chosen materials in an ambient
// fluid (a force per unit volume -g (rho_material - rho_ambient)).
#pragma once
#include <vector>

#include "sph/physics/PhysicsTerm.hpp"

namespace sph {

/// Uniform gravity, dv_i/dt += g, on fluid particles.
class Gravity final : public PhysicsTerm {
 public:
  explicit Gravity(Vec3 g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  Stage stage() const override { return Stage::Force; }
  void declareState(StateDeclaration& state, const SceneConfig&) override { state.uses(Field::Acceleration); }
  void compute(PhysicsContext& ctx) override;
  /// Body-force limit dt <= 0.25 sqrt(h / |g|) (Monaghan 1989).
  void voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const override;

 private:
  Vec3 g_;
};

/// Negative (or positive) buoyancy of the named materials in an ambient fluid of density
/// rho_ambient: a force per unit volume f = g (rho_0,material - rho_ambient), so
/// dv_i/dt += g (rho_0,material - rho_ambient) / rho_i (seed, sinking blob; docs/scenes.md section 3).
class Buoyancy final : public PhysicsTerm {
 public:
  Buoyancy(Vec3 g, double ambientDensity, std::vector<int> materials)
      : g_(g), ambient_(ambientDensity), materials_(std::move(materials)) {}
  std::string name() const override { return "buoyancy"; }
  Stage stage() const override { return Stage::Force; }
  void declareState(StateDeclaration& state, const SceneConfig&) override { state.uses(Field::Acceleration); }
  void compute(PhysicsContext& ctx) override;
  /// Body-force limit dt <= 0.25 sqrt(h_i / |a_i|) on this term's acceleration (Monaghan 1989).
  void voteTimeStep(const PhysicsContext& ctx, TimeStepVote& vote) const override;

 private:
  Vec3 g_;
  double ambient_;
  std::vector<int> materials_;
  std::vector<double> accelMagnitude_;
};

}  // namespace sph
