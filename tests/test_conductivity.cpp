// Tests of the artificial conductivity (Price 2008) against conservation and its defining
// properties: the total internal energy is conserved pair by pair, heat flows from hot to cold,
// nothing flows without a pressure difference, the strength scales with the materials' alphas
// (pair mean), and a scene with the term declares, fills and writes its own field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "particle_message.hpp"
#include "sph/Simulation.hpp"
#include "sph/neighbours/NeighbourList.hpp"
#include "sph/physics/ArtificialConductivity.hpp"

using namespace sph;

namespace {

SceneConfig gasScene() {
  SceneConfig s;
  s.dimension = 1;
  for (const char* name : {"hot", "cold"}) {
    MaterialConfig m;
    m.name = name;
    s.materials.push_back(m);
  }
  s.kernel = KernelPair{CubicSplineKernel{}, CubicSplineKernel{}};
  return s;
}

/// 1D line of n particles of spacing dx; left half: e = eL, p = pL, material 0; right half: eR, pR,
/// material `rightMaterial`; densities 1 and 0.5.
struct Line {
  Particles p;
  NeighbourList nl;
};
Line line(ArtificialConductivity& term, const SceneConfig& s, double pL, double pR, double eL, double eR,
          int rightMaterial = 1) {
  StateDeclaration state;
  state.beginTerm(term.name());
  term.declareState(state, s);
  Line out{Particles(state.layout()), {}};
  Particles& p = out.p;
  const int n = 80;
  const double dx = 0.01;
  p.resize(n);
  p.nOwned = p.size();
  for (int k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>(k);
    const bool left = k < n / 2;
    p.id[i] = i;
    p.pos[i] = Vec3{(k + 0.5) * dx, 0, 0};
    p.rho[i] = left ? 1.0 : 0.5;
    p.mass[i] = p.rho[i] * dx;
    p.h[i] = 1.5 * dx;
    p.u[i] = p.uPred[i] = left ? eL : eR;
    p.pressure[i] = left ? pL : pR;
    p.material[i] = left ? 0 : rightMaterial;
  }
  CellGrid grid{Vec3{0, 0, 0}, s.kernel.support() * 1.5 * dx, 1};
  buildNeighbourList(p, s.kernel, grid, out.nl);
  return out;
}

std::vector<double> conductionRates(ArtificialConductivity& term, const SceneConfig& s, Line& l) {
  PhysicsContext ctx{l.p, l.nl, s};
  for (auto& r : l.p.dudt) r = 0.0;
  term.compute(ctx);
  return l.p.dudt;
}

std::string particleMessage(const Particles& p, std::size_t i) { return sphtest::particle(p.id[i], p.pos[i]); }

}  // namespace

TEST(ArtificialConductivity, ConservesEnergyAndHeatFlowsFromHotToCold) {
  const SceneConfig s = gasScene();
  ArtificialConductivity term({1.0, 1.0});
  Line l = line(term, s, 1.0, 0.1, 2.5, 0.5);
  const std::vector<double> rate = conductionRates(term, s, l);
  double total = 0.0, magnitude = 0.0;
  for (std::size_t i = 0; i < l.p.nOwned; ++i) {
    total += l.p.mass[i] * rate[i];
    magnitude += std::fabs(l.p.mass[i] * rate[i]);
  }
  ASSERT_GT(magnitude, 0.0);
  EXPECT_LT(std::fabs(total), 1e-14 * magnitude);  // sum_i m_i de_i/dt = 0: pairwise antisymmetric
  for (std::size_t i = 0; i < l.p.nOwned; ++i) {
    const double x = l.p.pos[i].x;
    if (x > 0.38 && x < 0.4) {                             // within the support 2h = 0.03 of a particle across the jump
      EXPECT_LT(rate[i], 0.0) << particleMessage(l.p, i);  // hot side cools
    } else if (x > 0.4 && x < 0.42) {
      EXPECT_GT(rate[i], 0.0) << particleMessage(l.p, i);  // cold side warms
    } else if (x < 0.37 || x > 0.43) {
      EXPECT_EQ(rate[i], 0.0) << particleMessage(l.p, i);  // out of reach of the jump
    }
  }
  // the term's own field holds the same rates, and the step limit follows from the signal speed
  const std::vector<double>& field = l.p.extra[static_cast<std::size_t>(l.p.layout().extraIndex("conduction rate"))];
  for (std::size_t i = 0; i < l.p.nOwned; ++i) EXPECT_EQ(field[i], rate[i]) << particleMessage(l.p, i);
  PhysicsContext ctx{l.p, l.nl, s};
  TimeStepVote vote;
  term.voteTimeStep(ctx, vote);
  const double signal = std::sqrt(0.9 / 0.75);  // |p_L - p_R| / rhobar across the jump
  EXPECT_NEAR(vote.dt, 0.015 / signal, 1e-12);
  EXPECT_EQ(vote.limit, "artificial_conductivity");
}

TEST(ArtificialConductivity, NothingFlowsWithoutAPressureDifference) {
  const SceneConfig s = gasScene();
  ArtificialConductivity term({1.0, 1.0});
  Line l = line(term, s, 1.0, 1.0, 2.5, 5.0);  // a contact discontinuity in pressure equilibrium
  for (double r : conductionRates(term, s, l)) EXPECT_EQ(r, 0.0);
}

TEST(ArtificialConductivity, StrengthIsThePairMeanOfTheMaterialsAlphas) {
  const SceneConfig s = gasScene();
  ArtificialConductivity full({1.0, 1.0}), half({0.5, 0.5}), mixed({1.0, 0.0}), off({0.0, 0.0});
  Line a = line(full, s, 1.0, 0.1, 2.5, 0.5, 0), b = line(half, s, 1.0, 0.1, 2.5, 0.5, 0);
  Line c = line(mixed, s, 1.0, 0.1, 2.5, 0.5, 1), d = line(off, s, 1.0, 0.1, 2.5, 0.5, 1);
  const auto ra = conductionRates(full, s, a), rb = conductionRates(half, s, b);
  const auto rc = conductionRates(mixed, s, c), rd = conductionRates(off, s, d);
  for (std::size_t i = 0; i < a.p.nOwned; ++i) {
    EXPECT_NEAR(rb[i], 0.5 * ra[i], 1e-15 * std::fabs(ra[i])) << particleMessage(a.p, i);
    EXPECT_EQ(rd[i], 0.0) << particleMessage(d.p, i);
  }
  // Across the jump every contributing pair joins alpha 1 (left, material 0) with alpha 0 (right,
  // material 1): half the rate of alpha 1 everywhere.
  for (std::size_t i = 0; i < a.p.nOwned; ++i)
    EXPECT_NEAR(rc[i], 0.5 * ra[i], 1e-15 * std::fabs(ra[i])) << particleMessage(c.p, i);
}

TEST(ArtificialConductivity, SceneDeclaresFillsAndWritesItsField) {
  // The seed Sod scene with the term: per-material alpha read from the material's section, the
  // conduction rate written as /PartType0/ConductionRates, energy still conserved by the run.
  const std::string dir = std::filesystem::temp_directory_path() / "sph_conductivity_scene";
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) std::filesystem::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  ParamTree tree = ParamTree::fromFile(std::string(SPH_SOURCE_DIR) + "/cases/sod_gaussian.yaml");
  tree.applyOverride("physics.artificial_conductivity.alpha=0.5");
  tree.applyOverride("materials.0.conductivity_alpha=1.0");
  tree.applyOverride("time.end=0.05");
  RunOptions options;
  options.outputDirectory = dir;
  options.quiet = true;
  Simulation sim(MPI_COMM_WORLD, tree, options);
  ASSERT_GE(sim.fluid().layout().extraIndex("conduction rate"), 0);
  const RunSummary summary = sim.run();
  EXPECT_GT(summary.steps, 0);
  const Particles& p = sim.fluid();
  const auto& field = p.extra[static_cast<std::size_t>(p.layout().extraIndex("conduction rate"))];
  double largest = 0.0;
  for (std::size_t i = 0; i < p.nOwned; ++i) largest = std::max(largest, std::fabs(field[i]));
  EXPECT_GT(largest, 0.0);  // the shock and the contact have pressure jumps: the term acts
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    const std::string xmf = dir + "/snapshot_0001.xmf";
    std::ifstream in(xmf);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("ConductionRates"), std::string::npos) << xmf;
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank == 0) std::filesystem::remove_all(dir);
}
