// Watchdog: the run watchdog (what the scene conserves, the checks at a cadence in one reduction,
// the diagnosis naming the first offending particle by id whichever rank owns it).
#include "sph/analysis/Watchdog.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

namespace sph {
namespace {

// Terms whose pair forces are antisymmetric (m_i a_ij = -m_j a_ji) or that leave v alone (density,
// equation of state, XSPH and shifting, which correct the drift only, variable h): a scene of only
// these, without walls, conserves momentum along every axis that is not reflective.
const std::set<std::string>& momentumConservingTerms() {
  static const std::set<std::string> names{
      "summation_density",        "continuity_density",   "equation_of_state",
      "pressure_gradient",        "artificial_viscosity", "artificial_conductivity",
      "energy_equation",          "laminar_viscosity",    "xsph",
      "variable_smoothing_length"};
  return names;
}

// Terms that exchange energy between kinetic and internal energy pair by pair (the energy equation's
// p dV work matching the pressure force, the artificial viscosity's heating matching its drag, the
// artificial conductivity moving e between particles): with the energy equation, a model of e for
// every material and no walls, E = sum m (v^2 / 2 + e) is conserved up to the integrator's error.
// Not here: laminar_viscosity (no viscous heating: it removes kinetic energy), xsph (particles drift
// with a velocity other than v), body forces, wall forces.
const std::set<std::string>& energyConservingTerms() {
  static const std::set<std::string> names{"summation_density", "continuity_density",       "equation_of_state",
                                           "pressure_gradient", "artificial_viscosity",     "artificial_conductivity",
                                           "energy_equation",   "variable_smoothing_length"};
  return names;
}

// The reduction of a check: the first kSums entries are summed over ranks, the rest maximised.
constexpr int kSums = 5;   // mass, momentum x, y, z, energy
constexpr int kSlots = 9;  // + max |v|^2, max c, outside the domain (flag), walls (flag)

void sumThenMax(void* in, void* inout, int* len, MPI_Datatype*) {
  const double* a = static_cast<const double*>(in);
  double* b = static_cast<double*>(inout);
  for (int k = 0; k < *len; ++k) b[k] = (k % kSlots) < kSums ? a[k] + b[k] : std::max(a[k], b[k]);
}

bool outsideDomain(const Vec3& x, const SceneConfig& s, const bool axes[3]) {
  for (int a = 0; a < s.dimension; ++a)
    if (axes[a] && !(x[a] >= s.domainMin[a] && x[a] <= s.domainMax[a])) return true;
  return false;
}

std::string formatNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

WatchdogConfig parseWatchdogConfig(ParamNode root) {
  const ParamNode w = root.section("watchdog");
  WatchdogConfig c;
  c.enabled = w.get<bool>("enabled", c.enabled);
  c.everySteps = w.get<long>("every_steps", c.everySteps);
  if (c.everySteps < 1) w.fail("every_steps", "must be an integer >= 1 (steps between checks)");
  c.massTolerance = w.positive("mass_tolerance", c.massTolerance);
  c.momentumTolerance = w.positive("momentum_tolerance", c.momentumTolerance);
  c.energyTolerance = w.positive("energy_tolerance", c.energyTolerance);
  c.speedFactor = w.positive("speed_factor", c.speedFactor);
  const std::string domain = w.choice("domain", "auto", {"auto", "always", "never"});
  c.domain = domain == "always"  ? WatchdogConfig::Domain::Always
             : domain == "never" ? WatchdogConfig::Domain::Never
                                 : WatchdogConfig::Domain::Auto;
  return c;
}

std::string firstAcrossRanks(MPI_Comm comm, bool have, std::uint64_t key, const std::string& message) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::uint64_t mine = have ? key : std::numeric_limits<std::uint64_t>::max(), smallest = 0;
  MPI_Allreduce(&mine, &smallest, 1, MPI_UINT64_T, MPI_MIN, comm);
  int candidate = have && mine == smallest ? rank : INT_MAX, owner = INT_MAX;
  MPI_Allreduce(&candidate, &owner, 1, MPI_INT, MPI_MIN, comm);
  if (owner == INT_MAX) return "";
  int length = rank == owner ? static_cast<int>(message.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, owner, comm);
  std::string text = rank == owner ? message : std::string(static_cast<std::size_t>(length), ' ');
  MPI_Bcast(text.data(), length, MPI_CHAR, owner, comm);
  return text;
}

std::string describeParticle(const Particles& p, std::size_t i, int rank, const SceneConfig& scene) {
  const UnitSystem& u = scene.units;
  std::ostringstream out;
  out.precision(9);
  const Vec3& x = p.pos[i];
  const Vec3& v = p.vel[i];
  out << "particle id " << p.id[i] << " (rank " << rank << ", " << (p.isBoundary[i] ? "boundary" : "fluid")
      << ") at x = (" << x.x << ", " << x.y << ", " << x.z << ") " << u.length << ": v = (" << v.x << ", " << v.y
      << ", " << v.z << ") " << u.velocity() << " (|v| = " << norm(v) << " " << u.velocity() << "), rho = " << p.rho[i]
      << " " << u.density(scene.dimension) << ", p = " << p.pressure[i] << " " << u.pressure(scene.dimension)
      << ", c = " << p.soundSpeed[i] << " " << u.velocity();
  if (p.has(Field::InternalEnergy)) out << ", e = " << p.u[i] << " " << u.specificEnergy();
  if (p.has(Field::InternalEnergyRate)) out << ", de/dt = " << p.dudt[i] << " " << u.format({2, 0, -3});
  out << ", h = " << p.h[i] << " " << u.length;
  return out.str();
}

RunWatchdog::RunWatchdog(MPI_Comm comm, const WatchdogConfig& config, const SceneConfig& scene,
                         const std::vector<std::unique_ptr<PhysicsTerm>>& terms)
    : comm_(comm), config_(config), scene_(&scene) {
  MPI_Comm_rank(comm_, &rank_);
  termsConserveMomentum_ = termsConserveEnergy_ = true;
  bool hasEnergyEquation = false;
  for (const auto& term : terms) {
    const std::string name = term->name();
    hasEnergyEquation = hasEnergyEquation || name == "energy_equation";
    if (term->integratesImplicitly()) {  // solved to the solver's tolerance only
      if (termsConserveMomentum_) momentumReason_ = name + " is integrated implicitly";
      termsConserveMomentum_ = false;
    } else if (!momentumConservingTerms().count(name)) {
      if (termsConserveMomentum_) momentumReason_ = name + " changes the momentum";
      termsConserveMomentum_ = false;
    }
    if (!energyConservingTerms().count(name)) {
      if (termsConserveEnergy_) energyReason_ = name + " does not conserve the total energy";
      termsConserveEnergy_ = false;
    }
  }
  if (termsConserveEnergy_ && !hasEnergyEquation) {
    termsConserveEnergy_ = false;
    energyReason_ = "no energy_equation";
  }
  for (const auto& material : scene.materials)
    if (termsConserveEnergy_ && material.eos && !material.eos->usesInternalEnergy()) {
      termsConserveEnergy_ = false;
      energyReason_ = "the " + material.eos->name() + " equation of state of material '" + material.name +
                      "' has no internal energy";
    }
}

void RunWatchdog::start(const Particles& p, long step, double time) {
  if (!config_.enabled) return;
  const bool hasEnergy = p.has(Field::InternalEnergy);
  double local[kSlots] = {0.0}, global[kSlots] = {0.0};
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (p.isBoundary[i]) {
      local[8] = 1.0;
      continue;
    }
    local[0] += p.mass[i];
    local[5] = std::max(local[5], norm2(p.vel[i]));
    local[6] = std::max(local[6], p.soundSpeed[i]);
    for (int a = 0; a < 3; ++a) local[1 + a] += p.mass[i] * p.vel[i][a];
    local[4] += p.mass[i] * (0.5 * norm2(p.vel[i]) + (hasEnergy ? p.u[i] : 0.0));
  }
  MPI_Op op;
  MPI_Op_create(sumThenMax, 1, &op);
  MPI_Allreduce(local, global, kSlots, MPI_DOUBLE, op, comm_);
  MPI_Op_free(&op);
  const bool walls = global[8] > 0.0;
  for (int a = 0; a < 3; ++a)
    domainAxes_[a] = a < scene_->dimension && !scene_->periodic[a] &&
                     (config_.domain == WatchdogConfig::Domain::Always ||
                      (config_.domain == WatchdogConfig::Domain::Auto && (walls || scene_->reflective[a])));
  mass0_ = global[0];
  for (int a = 0; a < 3; ++a) {
    momentum0_[a] = global[1 + a];
    momentum_[a] = termsConserveMomentum_ && !walls && a < scene_->dimension && !scene_->reflective[a];
  }
  if (walls && termsConserveMomentum_) momentumReason_ = "the walls (boundary particles) exert forces";
  energy0_ = global[4];
  energy_ = termsConserveEnergy_ && !walls && hasEnergy && energy0_ > 0.0;
  if (walls && termsConserveEnergy_) energyReason_ = "the walls (boundary particles) do work";
  speedRef0_ = std::sqrt(global[5]);
  speedLimit_ = config_.speedFactor * std::max(speedRef0_, global[6]);
  started_ = true;
  lastPassedStep_ = step;
  lastPassedTime_ = time;
}

bool RunWatchdog::localAlarm(const Particles& p) const {
  if (!config_.enabled || !started_) return false;
  const double limit2 = speedLimit_ * speedLimit_;
  for (std::size_t i = 0; i < p.nOwned; ++i)
    if (!p.isBoundary[i] && (!(norm2(p.vel[i]) <= limit2) || outsideDomain(p.pos[i], *scene_, domainAxes_)))
      return true;
  return false;
}

void RunWatchdog::check(const Particles& p, long step, double time) {
  if (!config_.enabled || !started_) return;
  const SceneConfig& s = *scene_;
  const bool hasEnergy = p.has(Field::InternalEnergy);
  double local[kSlots] = {0.0}, global[kSlots] = {0.0};
  for (std::size_t i = 0; i < p.nOwned; ++i) {
    if (p.isBoundary[i]) continue;
    const double v2 = norm2(p.vel[i]);
    local[0] += p.mass[i];
    for (int a = 0; a < 3; ++a) local[1 + a] += p.mass[i] * p.vel[i][a];
    local[4] += p.mass[i] * (0.5 * v2 + (hasEnergy ? p.u[i] : 0.0));
    local[5] = std::max(local[5], v2);
    local[6] = std::max(local[6], p.soundSpeed[i]);
    if (outsideDomain(p.pos[i], s, domainAxes_)) local[7] = 1.0;
  }
  MPI_Op op;
  MPI_Op_create(sumThenMax, 1, &op);
  MPI_Allreduce(local, global, kSlots, MPI_DOUBLE, op, comm_);
  MPI_Op_free(&op);
  ++checks_;

  // The totals the physics conserves, against the start of this run segment.
  std::vector<std::string> failed;
  const double massDrift = std::fabs(global[0] - mass0_) / mass0_;
  largestMassDrift_ = std::max(largestMassDrift_, massDrift);
  if (!(massDrift <= config_.massTolerance))
    failed.push_back("the total mass drifted by " + formatNumber(massDrift) + " (relative; from " +
                     formatNumber(mass0_) + " to " + formatNumber(global[0]) + " " + s.units.mass +
                     ", watchdog.mass_tolerance " + formatNumber(config_.massTolerance) + ")");
  const double speedRef = std::max(speedRef0_, global[6]);  // v_ref: the momentum scale and the speed limit
  for (int a = 0; a < 3; ++a) {
    if (!momentum_[a]) continue;
    const double drift = std::fabs(global[1 + a] - momentum0_[a]) / (mass0_ * speedRef);
    largestMomentumDrift_ = std::max(largestMomentumDrift_, drift);
    if (!(drift <= config_.momentumTolerance))
      failed.push_back("the total momentum along axis " + std::to_string(a) + " drifted from " +
                       formatNumber(momentum0_[a]) + " to " + formatNumber(global[1 + a]) + " " + s.units.mass + " " +
                       s.units.velocity() + ", " + formatNumber(drift) + " of M v_ref (watchdog.momentum_tolerance " +
                       formatNumber(config_.momentumTolerance) + ")");
  }
  if (energy_) {
    const double drift = std::fabs(global[4] - energy0_) / energy0_;
    largestEnergyDrift_ = std::max(largestEnergyDrift_, drift);
    if (!(drift <= config_.energyTolerance))
      failed.push_back("the total energy sum m (v^2/2 + e) drifted from " + formatNumber(energy0_) + " to " +
                       formatNumber(global[4]) + " " + s.units.mass + " " + s.units.specificEnergy() + ", " +
                       formatNumber(drift) + " relative (watchdog.energy_tolerance " +
                       formatNumber(config_.energyTolerance) + ")");
  }
  // Particle checks: the fastest fluid particle (ties: the smallest id), or else the first by id
  // outside the domain, is named whichever rank owns it.
  const double speedLimit = config_.speedFactor * speedRef;
  const double maxSpeed = std::sqrt(global[5]);
  if (speedRef > 0) largestMach_ = std::max(largestMach_, maxSpeed / speedRef);
  const bool tooFast = !(maxSpeed <= speedLimit), outside = global[7] > 0.0;
  if (failed.empty() && !tooFast && !outside) {
    speedLimit_ = speedLimit;  // the alarm's limit until the next check
    alarm_ = false;
    lastPassedStep_ = step;
    lastPassedTime_ = time;
    return;
  }
  if (tooFast || outside) {
    std::size_t first = p.nOwned;
    for (std::size_t i = 0; i < p.nOwned; ++i) {
      if (p.isBoundary[i]) continue;
      const bool bad = tooFast ? norm2(p.vel[i]) == global[5] : outsideDomain(p.pos[i], s, domainAxes_);
      if (bad && (first == p.nOwned || p.id[i] < p.id[first])) first = i;
    }
    const bool have = first < p.nOwned;
    std::string mine;
    if (have && tooFast)
      mine = "the fastest fluid particle is faster than watchdog.speed_factor " + formatNumber(config_.speedFactor) +
             " x v_ref = " + formatNumber(speedLimit) + " " + s.units.velocity() +
             " (v_ref = max(largest sound speed " + formatNumber(global[6]) + ", largest fluid speed at the start " +
             formatNumber(speedRef0_) + ") " + s.units.velocity() + ")" +
             (outsideDomain(p.pos[first], s, domainAxes_) ? " and outside the domain" : "") + ": " +
             describeParticle(p, first, rank_, s);
    else if (have)
      mine = "a fluid particle left the domain [" + formatNumber(s.domainMin.x) + ", " + formatNumber(s.domainMax.x) +
             "]" +
             (s.dimension > 1 ? " x [" + formatNumber(s.domainMin.y) + ", " + formatNumber(s.domainMax.y) + "]" : "") +
             (s.dimension > 2 ? " x [" + formatNumber(s.domainMin.z) + ", " + formatNumber(s.domainMax.z) + "]" : "") +
             " " + s.units.length + " (the first by id): " + describeParticle(p, first, rank_, s);
    failed.insert(failed.begin(), firstAcrossRanks(comm_, have, have ? p.id[first] : 0, mine));
    if (tooFast && outside) failed.push_back("fluid particles outside the domain");
  }
  std::ostringstream msg;
  msg << "the watchdog stopped the run at step " << step << ", t = " << time << " " << s.units.time << ": ";
  for (std::size_t k = 0; k < failed.size(); ++k) msg << (k ? "; also " : "") << failed[k];
  msg << " (the last check passed at step " << lastPassedStep_ << ", t = " << lastPassedTime_ << " " << s.units.time
      << "; a run that is right as it is can relax the watchdog section or set watchdog.enabled: false)";
  throw WatchdogError(msg.str());
}

std::string RunWatchdog::describe() const {
  if (!config_.enabled) return "watchdog: off (watchdog.enabled: false)";
  std::ostringstream out;
  out << "watchdog: every " << config_.everySteps << " steps, at progress lines and outputs: mass (tolerance "
      << config_.massTolerance << ")";
  std::string axes;
  for (int a = 0; a < 3; ++a)
    if (momentum_[a]) axes += (axes.empty() ? "" : ", ") + std::string(1, "xyz"[a]);
  if (!axes.empty()) out << ", momentum along " << axes << " (" << config_.momentumTolerance << ")";
  if (energy_) out << ", energy (" << config_.energyTolerance << ")";
  out << ", speed <= " << config_.speedFactor << " v_ref";
  std::string inside;
  for (int a = 0; a < 3; ++a)
    if (domainAxes_[a]) inside += (inside.empty() ? "" : ", ") + std::string(1, "xyz"[a]);
  if (!inside.empty()) out << ", fluid inside the domain along " << inside;
  std::string notWatched;
  if (axes.empty()) notWatched = "momentum (" + momentumReason_ + ")";
  else
    for (int a = 0; a < scene_->dimension; ++a)
      if (scene_->reflective[a]) notWatched = "momentum along reflective axes";
  if (!energy_)
    notWatched += (notWatched.empty() ? "" : ", ") + std::string("energy (") +
                  (energyReason_.empty() ? "no internal energy" : energyReason_) + ")";
  if (!notWatched.empty()) out << "; not conserved here, not watched: " << notWatched;
  return out.str();
}

std::string RunWatchdog::report() const {
  if (!config_.enabled) return "";
  std::ostringstream out;
  out.precision(3);
  out << "watchdog: " << checks_ << (checks_ == 1 ? " check" : " checks") << " passed; largest drift: mass "
      << largestMassDrift_;
  if (momentum_[0] || momentum_[1] || momentum_[2]) out << ", momentum " << largestMomentumDrift_ << " of M v_ref";
  if (energy_) out << ", energy " << largestEnergyDrift_;
  out << "; largest speed " << largestMach_ << " v_ref";
  return out.str();
}

}  // namespace sph
