// PhysicsTerm: the interface of every physics term a scene can switch on (density, equation of
// state, pressure gradient, artificial viscosity, energy equation, ...): the stage it runs in, the
// per-particle state it declares (fields it uses, defines, evolves or drifts with), its computation
// over the neighbour lists, and its time-step vote. The integrator and the run loop know terms only
// through this interface (docs/ARCHITECTURE.md).
#pragma once
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sph/core/Particles.hpp"
#include "sph/io/Params.hpp"
#include "sph/io/SceneConfig.hpp"
#include "sph/neighbours/NeighbourList.hpp"

namespace sph {

/// What a term sees when it computes: the particles (owned first, then halo), their neighbour
/// lists, and the scene. Terms loop over owned particles i and their neighbours j.
struct PhysicsContext {
  Particles& fluid;
  const NeighbourList& neighbours;
  const SceneConfig& scene;
  double gradientLength = 1.0;  ///< kernel gradient length in units of h (time-step control)
  /// Fill the halo entries of a per-particle array (`components` values each, owned entries first)
  /// from the owning ranks: for terms that need a derived field of their neighbours.
  std::function<void(std::vector<double>& values, int components)> refreshHalo{};
  /// Sum of a value over all ranks (collective; unset: one rank, the value itself).
  std::function<double(double)> sumOverRanks{};
  /// The same for a vector field whose mirror images reverse the mirrored components (ImageRule::Vector).
  std::function<void(std::vector<Vec3>& values)> refreshHaloVectors{};
  /// Elementwise sum of integer arrays over all ranks (collective; unset: one rank): ExactSum's limbs.
  std::function<void(std::vector<std::int64_t>& values)> sumIntegersOverRanks{};
};

/// A limit on the time step and the name of what sets it.
struct TimeStepVote {
  double dt = std::numeric_limits<double>::infinity();
  std::string limit = "none";
  void offer(double candidate, const std::string& what) {
    if (candidate < dt) {
      dt = candidate;
      limit = what;
    }
  }
};

class PhysicsTerm {
 public:
  /// Stages run in this order each step; the halo's Thermo fields (rho, p, c) are refreshed before
  /// Force. Update runs after the forces (e.g. the smoothing lengths for the next step).
  enum class Stage { Density, EquationOfState, Force, Update };
  virtual ~PhysicsTerm() = default;
  virtual std::string name() const = 0;
  virtual Stage stage() const = 0;
  /// The per-particle state the term needs (ParticleState.hpp): the fields it uses (allocated),
  /// defines (set from scratch; one term per field), evolves (advanced by the integrator) or
  /// drifts with, and new fields of its own. Called once, before the particles are built.
  virtual void declareState(StateDeclaration& state, const SceneConfig& scene) = 0;
  virtual void compute(PhysicsContext& ctx) = 0;
  /// Called once every term has computed (the step's accelerations are complete; collective).
  virtual void afterForces(PhysicsContext&) {}
  /// What the term reads of the kernel values W_ij: none, only the density sums m_i W_ii + sum_j m_j W_ij
  /// that the neighbour build takes (NeighbourList::densitySum), or W_ij of every pair
  /// (NeighbourList::W, fluidShepardSum). A run's lists keep what its terms read, decided once at
  /// set-up (W costs 8 bytes a pair, a third of the lists).
  enum class KernelValues { None, DensitySums, PerPair };
  virtual KernelValues kernelValuesRead() const { return KernelValues::None; }
  /// The stability limit this term puts on the step (Courant number 1; the integrator applies
  /// the scene's safety factor in adaptive mode). Collective reductions are done by the caller.
  virtual void voteTimeStep(const PhysicsContext&, TimeStepVote&) const {}
  /// Whether the term also (or only) advances the velocities implicitly after the explicit
  /// kick-drift-kick step, through implicitStep (collective).
  virtual bool integratesImplicitly() const { return false; }
  virtual void implicitStep(PhysicsContext&, double /*dt*/) {}
  /// A line for the end-of-run summary (e.g. solver iteration counts); empty: none.
  virtual std::string runReport() const { return ""; }
};

/// The body-force limit dt <= 0.25 sqrt(h_i / |a_i|) (Monaghan 1989, J. Comput. Phys. 82:1) over
/// the owned particles, on the accelerations `magnitude` a term produced (0: none), named `what`.
void voteBodyForceLimit(const Particles& p, const std::vector<double>& magnitude, const std::string& what,
                        TimeStepVote& vote);

/// Create the term called `name`, reading its parameters from `params` (its own section).
std::unique_ptr<PhysicsTerm> makePhysicsTerm(const std::string& name, const ParamNode& params,
                                             const SceneConfig& scene);
std::vector<std::string> physicsTermNames();

}  // namespace sph
