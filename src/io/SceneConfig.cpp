// SceneConfig: parsing and validation of the solver-wide sections of a scene file.
#include "sph/io/SceneConfig.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sph {

std::vector<double> SceneConfig::materialCoefficient(const std::string& key, double fallback) const {
  std::vector<double> values(materials.size(), fallback);
  for (std::size_t i = 0; i < materials.size() && i < materialSections.size(); ++i)
    values[i] = materialSections[i].nonNegative(key, fallback);
  return values;
}

int SceneConfig::materialIndex(const std::string& materialName) const {
  for (std::size_t i = 0; i < materials.size(); ++i)
    if (materials[i].name == materialName) return static_cast<int>(i);
  return -1;
}

namespace {

Vec3 toVec3(const std::vector<double>& v) {
  Vec3 out;
  for (std::size_t a = 0; a < v.size() && a < 3; ++a) out[static_cast<int>(a)] = v[a];
  return out;
}

AnyKernel parseKernelName(const ParamNode& node, const std::string& key) {
  const std::string name = node.get<std::string>(key);
  try {
    return kernelFromName(name);
  } catch (const std::invalid_argument& e) {
    node.fail(key, e.what() + didYouMean(name, kernelNames()));
  }
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double largestExtent(const SceneConfig& cfg) {
  double extent = 0.0;
  for (int a = 0; a < cfg.dimension; ++a) extent = std::max(extent, cfg.domainMax[a] - cfg.domainMin[a]);
  return extent;
}

/// max > min along every axis, with an extent that is finite and resolved by the coordinates'
/// precision (at least 1e-9 of their magnitude, a million ulps).
void checkDomainExtent(const ParamNode& domain, const SceneConfig& cfg) {
  for (int a = 0; a < cfg.dimension; ++a) {
    const std::string axis = " (axis " + std::to_string(a) + ")";
    const double extent = cfg.domainMax[a] - cfg.domainMin[a];
    if (!(extent > 0)) domain.fail("max", "must exceed domain.min along every axis" + axis);
    if (!std::isfinite(extent)) domain.fail("max", "max - min overflows to infinity" + axis);
    const double magnitude = std::max(std::fabs(cfg.domainMin[a]), std::fabs(cfg.domainMax[a]));
    if (extent < 1e-9 * magnitude)
      domain.fail("max", "max - min = " + number(extent) + " is below 1e-9 of the coordinates' magnitude " +
                             number(magnitude) + axis + ": positions would not be resolved in double precision");
  }
}

/// The smoothing length against the domain: at least 1e-9 of its largest extent (the neighbour
/// grid would need more than 1e9 cells per axis), at most 100 times it (every particle would be
/// a neighbour of every other with nearly the same weight, and h^-d underflows).
void checkSmoothingLength(const ParamNode& h, const std::string& key, const SceneConfig& cfg) {
  const double value = cfg.smoothing.value, extent = largestExtent(cfg);
  if (value < 1e-9 * extent)
    h.fail(key, "= " + number(value) + " is below 1e-9 of the domain's largest extent " + number(extent) +
                    ": the neighbour search would need more than 1e9 cells per axis");
  if (value > 100.0 * extent)
    h.fail(key, "= " + number(value) + " exceeds 100 times the domain's largest extent " + number(extent));
}

/// A fixed step that cannot reach time.end within time.max_steps is refused unless max_steps was
/// set on purpose (to stop early); an adaptive step bound below dt_min, or dt_min at or above the
/// end time, would stop the run at its first step as collapsed.
void checkStepCount(const ParamNode& time, const TimeConfig& t) {
  if (t.mode == TimeConfig::Mode::Fixed) {
    const double steps = t.end / t.dt;
    if (steps > static_cast<double>(t.maxSteps) && !time.has("max_steps"))
      time.fail("dt", "gives time.end / time.dt = " + number(steps) + " steps, more than time.max_steps (" +
                          number(static_cast<double>(t.maxSteps)) +
                          " by default): give a longer step, or set time.max_steps to stop early on purpose");
    return;
  }
  if (!(t.dtMin < t.end)) time.fail("dt_min", "must be below time.end (" + number(t.end) + ")");
  if (t.dt > 0 && t.dt < t.dtMin)
    time.fail("dt", "(the bound on the adaptive step) is below time.dt_min (" + number(t.dtMin) +
                        "): every step would count as collapsed");
}

/// A periodic axis must hold two kernel supports (the minimum-image halo): checked here for a
/// constant h, or the given initial h, so that the run does not fail at its first step.
void checkPeriodicAxes(const ParamNode& root, const SceneConfig& cfg) {
  if (!(cfg.smoothing.value > 0)) return;  // variable h from the particles: checked at the first step
  const double reach = cfg.kernel.support() * cfg.smoothing.value + cfg.neighbours.skin;
  for (int a = 0; a < cfg.dimension; ++a)
    if (cfg.periodic[a] && cfg.domainMax[a] - cfg.domainMin[a] < 2.0 * reach)
      root.child("domain").fail("periodic",
                                "axis " + std::to_string(a) + " is " + number(cfg.domainMax[a] - cfg.domainMin[a]) +
                                    " long, shorter than two kernel supports plus skin (2 x " + number(reach) +
                                    " with h = " + number(cfg.smoothing.value) + "): make the box longer or h smaller");
}

}  // namespace

SceneConfig parseSceneConfig(ParamNode root, const std::string& file) {
  SceneConfig cfg;
  cfg.file = file;
  cfg.name = root.get<std::string>("scene");
  cfg.dimension = root.get<int>("dimension");
  if (cfg.dimension < 1 || cfg.dimension > 3) root.fail("dimension", "must be 1, 2 or 3");
  const std::size_t d = static_cast<std::size_t>(cfg.dimension);

  const ParamNode domain = root.child("domain");
  cfg.domainMin = toVec3(domain.vector("min", d));
  cfg.domainMax = toVec3(domain.vector("max", d));
  checkDomainExtent(domain, cfg);
  if (domain.has("reflective")) {
    const auto flags = domain.flags("reflective", d);
    for (std::size_t a = 0; a < d; ++a) cfg.reflective[a] = flags[a];
  }
  if (domain.has("periodic")) {
    const auto flags = domain.flags("periodic", d);
    for (std::size_t a = 0; a < d; ++a) {
      cfg.periodic[a] = flags[a];
      if (cfg.periodic[a] && cfg.reflective[a]) domain.fail("periodic", "an axis cannot be periodic and reflective");
    }
  }

  if (root.has("units")) {
    const ParamNode units = root.child("units");
    // Known names only (Units.hpp, README 'units'): each has its cgs factor for the snapshots.
    auto names = [](const std::vector<UnitName>& known) {
      std::vector<std::string> out;
      for (const UnitName& u : known) out.push_back(u.name);
      return out;
    };
    cfg.units.length = units.choice("length", "m", names(knownLengthUnits()));
    cfg.units.mass = units.choice("mass", "kg", names(knownMassUnits()));
    cfg.units.time = units.choice("time", "s", names(knownTimeUnits()));
  }

  const ParamNode materials = root.child("materials");
  if (materials.sequenceSize() == 0) root.fail("materials", "must be a non-empty list of materials");
  for (std::size_t i = 0; i < materials.sequenceSize(); ++i) {
    const ParamNode m = materials.element(i);
    MaterialConfig mat;
    mat.name = m.get<std::string>("name");
    if (cfg.materialIndex(mat.name) >= 0) m.fail("name", "material '" + mat.name + "' is defined twice");
    mat.restDensity = m.nonNegative("rest_density", 0.0);
    mat.viscosity = m.nonNegative("viscosity", 0.0);
    mat.eos = makeEquationOfState(m.child("eos"), EosContext{m, mat.restDensity});
    cfg.materials.push_back(mat);
    cfg.materialSections.push_back(m);
  }

  if (root.isMap("kernel")) {
    const ParamNode k = root.child("kernel");
    cfg.kernel = KernelPair{parseKernelName(k, "density"), parseKernelName(k, "gradient")};
  } else {
    const AnyKernel k = parseKernelName(root, "kernel");
    cfg.kernel = KernelPair{k, k};
  }

  const ParamNode h = root.child("smoothing_length");
  const std::string mode = h.choice("mode", "constant", {"constant", "variable"});
  if (mode == "constant") {
    cfg.smoothing.mode = SmoothingLengthConfig::Mode::Constant;
    cfg.smoothing.value = h.positive("value");
  } else {
    cfg.smoothing.mode = SmoothingLengthConfig::Mode::Variable;
    cfg.smoothing.eta = h.positive("eta", 1.2);
    cfg.smoothing.value = h.nonNegative("initial", 0.0);
  }
  if (cfg.smoothing.value > 0)
    checkSmoothingLength(h, cfg.smoothing.mode == SmoothingLengthConfig::Mode::Constant ? "value" : "initial", cfg);

  const ParamNode time = root.child("time");
  const std::string tmode = time.choice("mode", "adaptive", {"fixed", "adaptive"});
  cfg.time.mode = tmode == "fixed" ? TimeConfig::Mode::Fixed : TimeConfig::Mode::Adaptive;
  cfg.time.end = time.positive("end");
  if (cfg.time.mode == TimeConfig::Mode::Fixed) cfg.time.dt = time.positive("dt");
  else cfg.time.dt = time.nonNegative("dt", 0.0);  // adaptive: an upper bound on the step (0: none)
  cfg.time.courant = time.inRange("courant", 0.3, 1e-6, 1.0);
  cfg.time.dtMin = time.nonNegative("dt_min", 1e-12 * cfg.time.end);
  cfg.time.maxSteps = time.get<long>("max_steps", 100000000L);
  if (cfg.time.maxSteps <= 0) time.fail("max_steps", "must be positive");
  checkStepCount(time, cfg.time);
  // Progress lines: every progress_seconds of wall clock (0: every step), and also every
  // progress_every steps when that is set (0, the default: by wall clock only).
  cfg.time.progressSeconds = time.nonNegative("progress_seconds", 10.0);
  cfg.time.progressEvery = time.get<long>("progress_every", 0L);
  if (cfg.time.progressEvery < 0) time.fail("progress_every", "must not be negative (0: by wall clock only)");
  if (time.has("steady_state")) {
    const ParamNode steady = time.child("steady_state");
    cfg.time.steadyTolerance = steady.positive("tolerance");
    cfg.time.steadyEvery = steady.get<long>("every_steps", 100L);
    if (cfg.time.steadyEvery <= 0) steady.fail("every_steps", "must be positive");
    cfg.time.steadyCells = steady.get<int>("cells", 20);
    if (cfg.time.steadyCells < 1 || cfg.time.steadyCells > 1000) steady.fail("cells", "must be between 1 and 1000");
    cfg.time.steadySampleEvery = steady.get<long>("sample_every", 0L);
    if (cfg.time.steadySampleEvery < 0 || cfg.time.steadySampleEvery > cfg.time.steadyEvery)
      steady.fail("sample_every",
                  "must be between 0 (off) and every_steps (" + std::to_string(cfg.time.steadyEvery) + ")");
  }

  if (root.has("output")) {
    const ParamNode out = root.child("output");
    cfg.output.directory = out.get<std::string>("directory", "output/" + cfg.name);
    if (cfg.output.directory.empty())
      out.fail("directory", "must not be empty (leave the key out for output/" + cfg.name + ")");
    cfg.output.everyTime = out.nonNegative("every_time", 0.0);
    cfg.output.everySteps = out.get<long>("every_steps", 0L);
    if (cfg.output.everySteps < 0) out.fail("every_steps", "must not be negative");
    cfg.output.initial = out.get<bool>("initial", true);
    cfg.output.lastGoodState = out.get<bool>("last_good_state", true);
  } else {
    cfg.output.directory = "output/" + cfg.name;
  }

  if (root.has("neighbours")) {
    const ParamNode neighbours = root.child("neighbours");
    cfg.neighbours.skin = neighbours.nonNegative("skin", 0.0);
    if (cfg.neighbours.skin > largestExtent(cfg))
      neighbours.fail("skin", "is longer than the domain (largest extent " + number(largestExtent(cfg)) + ")");
  }
  checkPeriodicAxes(root, cfg);

  if (root.has("decomposition")) {
    const ParamNode dec = root.child("decomposition");
    cfg.decomposition.type = dec.choice("type", "slab", {"slab", "metis"});
    cfg.decomposition.axis = dec.get<int>("axis", -1);
    if (cfg.decomposition.axis < -1 || cfg.decomposition.axis >= cfg.dimension)
      dec.fail("axis", "must be an axis of the scene (0 to dimension-1), or -1 for the longest");
    cfg.decomposition.cells = dec.get<int>("cells", 32);
    if (cfg.decomposition.cells < 1 || cfg.decomposition.cells > 4096) dec.fail("cells", "must be between 1 and 4096");
    cfg.decomposition.rebalanceEvery = dec.get<long>("rebalance_every", 50L);
    if (cfg.decomposition.rebalanceEvery < 0) dec.fail("rebalance_every", "must not be negative");
    cfg.decomposition.imbalance = dec.get<double>("imbalance", 1.1);
    if (!(cfg.decomposition.imbalance >= 1.0))
      dec.fail("imbalance", "must be at least 1 (1.1: rebalance at 10 % above the mean)");
  }

  if (cfg.decomposition.axis < 0) {  // the longest axis of the domain
    cfg.decomposition.axis = 0;
    for (int a = 1; a < cfg.dimension; ++a)
      if (cfg.domainMax[a] - cfg.domainMin[a] >
          cfg.domainMax[cfg.decomposition.axis] - cfg.domainMin[cfg.decomposition.axis])
        cfg.decomposition.axis = a;
  }

  if (root.has("analysis")) {
    const ParamNode analysis = root.child("analysis");
    if (analysis.has("riemann")) {
      const ParamNode r = analysis.child("riemann");
      cfg.riemann.enabled = true;
      const auto left = r.vector("left", 3);
      const auto right = r.vector("right", 3);
      cfg.riemann.rhoL = left[0];
      cfg.riemann.uL = left[1];
      cfg.riemann.pL = left[2];
      cfg.riemann.rhoR = right[0];
      cfg.riemann.uR = right[1];
      cfg.riemann.pR = right[2];
      if (!(left[0] > 0 && left[2] > 0)) r.fail("left", "density and pressure must be positive");
      if (!(right[0] > 0 && right[2] > 0)) r.fail("right", "density and pressure must be positive");
      cfg.riemann.x0 = r.get<double>("x0", 0.0);
      const double firstGamma = cfg.materials.front().eos->gamma();  // 0: the model has none
      cfg.riemann.gamma = r.get<double>("gamma", firstGamma > 0 ? firstGamma : 1.4);
      if (!(cfg.riemann.gamma > 1.0)) r.fail("gamma", "must exceed 1 for the exact ideal-gas solution");
      const auto window = r.vector("window", 2, {-0.35, 0.35});
      if (!(window[1] > window[0])) r.fail("window", "must be [min, max] with max > min");
      if (window[1] <= cfg.domainMin.x || window[0] >= cfg.domainMax.x)
        r.fail("window", "lies outside the domain, so it would hold no particle");
      cfg.riemann.windowMin = window[0];
      cfg.riemann.windowMax = window[1];
      if (cfg.dimension != 1) r.fail("x0", "the Riemann analysis applies to 1D scenes only");
    }
  }
  return cfg;
}

}  // namespace sph
