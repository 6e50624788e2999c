// fuzz_scene_loader: libFuzzer target for the scene loader: bytes -> ParamTree (YAML text) ->
// parseSceneConfig -> physics terms and their declared state -> initial conditions (when small) ->
// the unknown-key check and the used-parameters YAML, i.e. what `sph SCENE` does before its first
// step. Refusals (SceneError) are expected; a crash, a sanitizer report, a hang (-timeout) or an
// out-of-memory is a finding; with SPH_FUZZ_STRICT=1 so is a refusal by another exception type
// (the CLI would report bad input as a failed run, exit 3 instead of 2). Run by tools/fuzz.sh.
#include <mpi.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "sph/core/ParticleState.hpp"
#include "sph/io/Params.hpp"
#include "sph/io/SceneConfig.hpp"
#include "sph/physics/PhysicsTerm.hpp"
#include "sph/scenes/InitialConditions.hpp"

namespace {

/// Initial conditions above this many particles are not built (valid scenes, but each build would
/// take the fuzzer seconds and gigabytes; their counting is what the corpus tests check).
constexpr double kMaxFuzzParticles = 2e5;

/// A generous estimate of the particles `initial_conditions` would create (lattices and boundary
/// lines), from the raw YAML; entries it cannot read count 0, since the builder refuses them
/// before it creates their particles. Infinity when the builder would read an external file.
double estimatedParticles(const std::string& text, int dimension) {
  double total = 0;
  try {
    const YAML::Node ic = YAML::Load(text)["initial_conditions"];
    if (!ic.IsMap()) return 0;
    if (ic["builder"] && !(ic["builder"].IsScalar() && ic["builder"].Scalar() == "lattices"))
      return INFINITY;  // the file builder reads a path from the scene: not the loader's input
    const YAML::Node lattices = ic["lattices"];
    for (std::size_t i = 0; lattices.IsSequence() && i < lattices.size(); ++i) {
      const YAML::Node lat = lattices[i];
      try {
        double n = 1;
        for (int a = 0; a < dimension; ++a) {
          const double lo = lat["min"][a].as<double>(), hi = lat["max"][a].as<double>();
          const double dx = lat["spacing"].IsSequence() ? lat["spacing"][a].as<double>() : lat["spacing"].as<double>();
          n *= std::fabs((hi - lo) / dx) + 2;
        }
        total += std::isnan(n) ? INFINITY : n;
      } catch (const YAML::Exception&) {
      }
    }
    const YAML::Node lines = ic["boundaries"];
    for (std::size_t i = 0; lines.IsSequence() && i < lines.size(); ++i) {
      try {
        total += std::fabs(lines[i]["count"].as<double>());
      } catch (const YAML::Exception&) {
      }
    }
  } catch (const YAML::Exception&) {
  }
  return total;
}

void loadScene(const std::string& text) {
  sph::ParamTree tree = sph::ParamTree::fromString(text, "fuzz.yaml");
  sph::ParamNode root = tree.root();
  sph::SceneConfig scene = sph::parseSceneConfig(root, tree.source());
  const sph::ParamNode physics = root.child("physics");
  sph::StateDeclaration state;
  for (const std::string& name : physics.keys()) {
    std::unique_ptr<sph::PhysicsTerm> term;
    try {  // as the Simulation constructor does: a term's refusal is a SceneError about its key
      term = sph::makePhysicsTerm(name, physics.section(name), scene);
      state.beginTerm(term->name());
      term->declareState(state, scene);
    } catch (const std::invalid_argument& e) {
      physics.fail(name, e.what());
    }
  }
  (void)state.layout();
  if (!(estimatedParticles(text, scene.dimension) <= kMaxFuzzParticles)) return;
  const sph::InitialParticles particles = sph::buildInitialConditions(root.child("initial_conditions"), scene);
  tree.checkAllUsed();
  (void)tree.usedAsYaml();
  (void)particles;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  MPI_Init(argc, argv);  // one rank; the loader's errors are collective over MPI_COMM_WORLD
  std::atexit([] { MPI_Finalize(); });
  setenv("SPH_NO_CRASH_PROBE", "1", 1);  // read initial-condition files here, not in a probe child
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const bool strict = std::getenv("SPH_FUZZ_STRICT") && std::string(std::getenv("SPH_FUZZ_STRICT")) == "1";
  try {
    loadScene(text);
  } catch (const sph::SceneError&) {
    // A refusal: what the fuzzer looks for is a crash, a hang or a sanitizer report instead.
  } catch (const std::exception& e) {
    if (strict) {
      std::fprintf(stderr, "bad input refused by an exception that is not a SceneError: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
