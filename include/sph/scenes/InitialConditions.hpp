// InitialConditions: the scene builders that turn the `initial_conditions` section of a scene into
// particles (lattices filling regions, or a named builder), identically on every rank.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sph/core/Vec3.hpp"
#include "sph/io/Params.hpp"
#include "sph/io/SceneConfig.hpp"

namespace sph {

/// Particles of a scene before decomposition; the global id of particle k is k.
struct InitialParticles {
  std::vector<Vec3> pos, vel;
  std::vector<double> mass, rho, u;
  std::vector<double> h;  ///< initial smoothing length; 0 (what add() puts): the scene's rule
  std::vector<std::int32_t> material;
  std::vector<std::uint8_t> isBoundary;
  std::size_t size() const { return pos.size(); }
  void add(const Vec3& x, const Vec3& v, double m, double density, double energy, int mat, bool boundary = false);
};

/// A builder reads its own keys below `initial_conditions` and returns the particles.
using SceneBuilder = std::function<InitialParticles(const ParamNode& section, const SceneConfig& scene)>;

/// Build the particles of `initial_conditions`: the fluid from the builder (key `builder`, default
/// `lattices`), then the boundary particles of the optional `boundaries` list.
InitialParticles buildInitialConditions(const ParamNode& section, const SceneConfig& scene);

/// Names of the registered builders.
std::vector<std::string> sceneBuilderNames();

/// Boundary (virtual) particles along straight lines: each entry places `count` particles from
/// `from` to `to` (both ends included) with the wall's velocity; they are never moved.
void addBoundaryLines(const ParamNode& list, const SceneConfig& scene, InitialParticles& out);

/// Material regions: each entry of `regions` gives the fluid particles inside a circle (sphere) or a
/// box another material, and optionally another density, mass and velocity.
void applyMaterialRegions(const ParamNode& list, const SceneConfig& scene, InitialParticles& particles);

/// The `lattices` builder: a list of regular lattices, each filling a box with one material.
InitialParticles buildLattices(const ParamNode& section, const SceneConfig& scene);

/// The `file` builder (FileInitialConditions.cpp): the particles of a SWIFT/GADGET-layout HDF5 file
/// (/PartType0 fluid, /PartType1 boundary particles), e.g. a relaxed glass or one of our snapshots.
InitialParticles buildFromFile(const ParamNode& section, const SceneConfig& scene);

}  // namespace sph
