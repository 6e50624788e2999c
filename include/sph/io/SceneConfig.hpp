// SceneConfig: the solver-wide settings of a scene (dimension, domain, units, materials, kernel,
// smoothing length, time stepping, output, decomposition, analysis), parsed and checked from YAML.
// Physics terms and initial-condition builders read their own sections themselves.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "sph/core/Units.hpp"
#include "sph/core/Vec3.hpp"
#include "sph/eos/Eos.hpp"
#include "sph/io/Params.hpp"
#include "sph/kernels/Kernels.hpp"

namespace sph {

struct MaterialConfig {
  std::string name;
  EquationOfStateModelPtr eos;  ///< the material's equation of state (include/sph/eos/Eos.hpp)
  double restDensity = 0.0;     ///< rest density rho_0 [mass/length^d] (Tait EOS, boundary particles, buoyancy)
  double viscosity = 0.0;       ///< dynamic viscosity mu [pressure x time]
};

struct SmoothingLengthConfig {
  enum class Mode { Constant, Variable } mode = Mode::Constant;
  double value = 0.0;  ///< constant h [length]; for variable h, the initial h when given (else from eta)
  double eta = 1.2;    ///< variable h: h = eta (m / rho)^(1/d)  (Monaghan 2005, eq. 2.19 form)
};

struct TimeConfig {
  enum class Mode { Fixed, Adaptive } mode = Mode::Adaptive;
  double end = 0.0;               ///< end time [time]
  double dt = 0.0;                ///< fixed step [time] (fixed mode) or first step bound (adaptive, 0 = none)
  double courant = 0.3;           ///< safety factor of the adaptive step on the stability limit
  double dtMin = 0.0;             ///< floor below which the run stops as collapsed [time]
  long maxSteps = 100000000;      ///< hard cap on steps
  double progressSeconds = 10.0;  ///< print progress every this many seconds of wall clock (0: every step)
  long progressEvery = 0;         ///< also print progress every this many steps (0: by wall clock only)
  double steadyTolerance =
      0.0;               ///< stop when the relative change of the velocity field over a window is below this (0: off)
  long steadyEvery = 0;  ///< the window, in steps
  int steadyCells = 20;  ///< the velocity field is the mass-weighted mean velocity on this many cells per axis
  long steadySampleEvery =
      0;  ///< >0: compare window means of the field sampled every this many steps (0: instantaneous fields)
};

struct OutputConfig {
  std::string directory = "output";
  double everyTime = 0.0;     ///< snapshot cadence in time (0: only initial and final)
  long everySteps = 0;        ///< snapshot cadence in steps (0: not by steps)
  bool initial = true;        ///< write the initial state
  bool lastGoodState = true;  ///< keep a copy of the state before each step, written if the step fails
};

struct RiemannAnalysisConfig {
  bool enabled = false;
  double rhoL = 1, uL = 0, pL = 1, rhoR = 0.125, uR = 0, pR = 0.1;
  double x0 = 0.0, gamma = 1.4;
  double windowMin = -0.35, windowMax = 0.35;
};

/// Neighbour lists kept across steps (Verlet lists): built with r < support h_ij + skin and the halo
/// one skin wider, then reused, with the kernel values recomputed each step, until the particles have
/// moved (or h grown) by half the skin. 0: rebuilt every step.
struct NeighbourConfig {
  double skin = 0.0;  ///< [length]
};

struct DecompositionConfig {
  std::string type = "slab";  ///< slab or metis
  int axis = -1;              ///< slab axis (-1: the longest axis of the domain)
  int cells = 32;             ///< metis: coarse cells per axis
  long rebalanceEvery = 50;   ///< check the balance every this many steps (0: never)
  double imbalance = 1.1;     ///< rebalance when the largest rank's work exceeds the mean by this factor
};

struct SceneConfig {
  std::string name;
  std::string file;
  int dimension = 1;
  Vec3 domainMin, domainMax;
  bool periodic[3] = {false, false, false};    ///< periodic axes of the domain
  bool reflective[3] = {false, false, false};  ///< reflective (mirror, free-slip) axes of the domain
  UnitSystem units;
  std::vector<MaterialConfig> materials;
  KernelPair kernel{CubicSplineKernel{}, CubicSplineKernel{}};
  SmoothingLengthConfig smoothing;
  TimeConfig time;
  OutputConfig output;
  DecompositionConfig decomposition;
  NeighbourConfig neighbours;
  RiemannAnalysisConfig riemann;

  /// The scene file's section of each material (empty for scenes built in code), from which
  /// physics terms read their per-material coefficients (materialCoefficient).
  std::vector<ParamNode> materialSections;

  int materialIndex(const std::string& name) const;  ///< -1 when absent
  /// A coefficient that each material may set in its own section (`materials[i].<key>`, >= 0,
  /// `fallback` where absent): one value per material. For physics terms, which declare their
  /// per-material keys this way (an unread key is refused as unknown).
  std::vector<double> materialCoefficient(const std::string& key, double fallback) const;
};

/// Read the solver-wide sections of the scene (not `physics` and `initial_conditions`).
SceneConfig parseSceneConfig(ParamNode root, const std::string& file);

}  // namespace sph
