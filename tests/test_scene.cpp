// Scene input: the corpus of malformed scenes in tests/bad_scenes (each must be refused with a
// SceneError whose message contains the substring on its first line, `# expect: ...`), unit tests
// of ParamTree / ParamNode (overrides, unknown keys, the used-parameters record, typed getters), and
// the valid scenes in cases/ (each must parse and construct).
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "sph/Simulation.hpp"
#include "sph/io/Params.hpp"

namespace fs = std::filesystem;
using sph::ParamTree;
using sph::SceneError;

namespace {

/// Particles owned over all ranks (the tests run on 1 and 2 ranks).
unsigned long long globalCount(const sph::Simulation& sim) {
  unsigned long long mine = sim.fluid().nOwned, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

/// The tiny Sod scene every corpus file varies (160 particles, four steps).
const char* kTinyScene = R"(scene: tiny_sod
dimension: 1
units: {length: m, mass: kg, time: s}
domain: {min: [-0.6], max: [0.6]}
materials:
  - name: gas
    eos: {type: ideal_gas, gamma: 1.4}
initial_conditions:
  builder: lattices
  lattices:
    - {material: gas, min: [-0.6], max: [0.0], spacing: 0.0075, offset: 0.0, density: 1.0, pressure: 1.0}
    - {material: gas, min: [0.0], max: [0.6], spacing: 0.0075, offset: 1.0, include_max: true,
       density: 0.25, pressure: 0.1795}
kernel: cubic_spline
smoothing_length: {mode: constant, value: 0.015}
physics:
  summation_density: {}
  equation_of_state: {}
  pressure_gradient: {}
  artificial_viscosity: {alpha: 1.0, beta: 2.0, eta2_factor: 0.01}
  energy_equation: {}
time: {mode: fixed, dt: 0.0025, end: 0.01, progress_every: 10}
output: {directory: output/tiny_sod, every_time: 0.05}
decomposition: {type: slab, axis: 0}
analysis:
  riemann: {left: [1.0, 0.0, 1.0], right: [0.25, 0.0, 0.1795], x0: 0.0, gamma: 1.4, window: [-0.35, 0.35]}
)";

const sph::RunOptions kNoOutput{"", false, true};

std::vector<std::string> yamlFilesIn(const std::string& dir) {
  std::vector<std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::string badScenesDir() { return std::string(SPH_SOURCE_DIR) + "/tests/bad_scenes"; }
std::string casesDir() { return std::string(SPH_SOURCE_DIR) + "/cases"; }

/// The substring after `# expect: ` on the first line (empty when the header is missing).
std::string expectedSubstring(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  if (first.rfind(tag, 0) != 0) return "";
  std::string s = first.substr(tag.size());
  while (!s.empty() && (s.back() == ' ' || s.back() == '\r' || s.back() == '\t')) s.pop_back();
  return s;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

/// Message of the SceneError that loading and constructing `tree` raises ("" when none is raised;
/// another exception type fails the test).
std::string constructError(ParamTree& tree) {
  try {
    sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

// ------------------------------------------------------------------ the bad-scene corpus

class BadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScene, IsRefusedWithAClearMessage) {
  const std::string path = GetParam();
  const std::string expect = expectedSubstring(path);
  ASSERT_FALSE(expect.empty()) << path << ": the first line must be '# expect: <substring>'";
  const auto start = std::chrono::steady_clock::now();
  std::string message;
  bool refused = false;
  try {
    ParamTree tree = ParamTree::fromFile(path);
    sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  } catch (const SceneError& e) {
    refused = true;
    message = e.what();
  } catch (const std::exception& e) {
    FAIL() << path << ": refused, but with an exception that is not a SceneError (the CLI would abort "
           << "instead of reporting bad input): " << e.what();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(refused) << path << ": the scene was accepted, expected an error containing '" << expect << "'";
  EXPECT_NE(message.find(expect), std::string::npos) << path << ": the message does not contain '" << expect << "':\n"
                                                     << message;
  EXPECT_NE(message.find(fs::path(path).filename().string()), std::string::npos)
      << path << ": the message does not name the scene file:\n"
      << message;
  EXPECT_LT(seconds, 10.0) << path << ": refusing the scene took " << seconds << " s";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(yamlFilesIn(badScenesDir())), testName);

TEST(BadSceneCorpus, HoldsAtLeastFiftyScenes) {
  EXPECT_GE(yamlFilesIn(badScenesDir()).size(), 50u) << "in " << badScenesDir();
}

TEST(BadSceneCorpus, TheSceneTheyVaryIsValid) {
  // Each corpus file is kTinyScene with one thing broken: the unbroken scene must construct.
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  EXPECT_EQ(globalCount(sim), 160u);
  EXPECT_DOUBLE_EQ(sim.scene().time.end, 0.01);
}

// ------------------------------------------------------------------ Params: --set overrides

TEST(ParamsOverride, NestedKey) {
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  tree.applyOverride("time.end=0.02");
  tree.applyOverride("physics.artificial_viscosity.beta=1.0");
  EXPECT_DOUBLE_EQ(tree.root().child("time").get<double>("end"), 0.02);
  sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  EXPECT_DOUBLE_EQ(sim.scene().time.end, 0.02);
  EXPECT_DOUBLE_EQ(YAML::Load(tree.usedAsYaml())["physics"]["artificial_viscosity"]["beta"].as<double>(), 1.0);
}

TEST(ParamsOverride, NewKeyIsCreatedAndChecked) {
  ParamTree ok = ParamTree::fromString(kTinyScene, "tiny.yaml");
  ok.applyOverride("time.courant=0.25");
  ok.applyOverride("time.mode=adaptive");
  sph::Simulation sim(MPI_COMM_WORLD, ok, kNoOutput);
  EXPECT_DOUBLE_EQ(sim.scene().time.courant, 0.25);
  EXPECT_EQ(sim.scene().time.mode, sph::TimeConfig::Mode::Adaptive);

  ParamTree typo = ParamTree::fromString(kTinyScene, "tiny.yaml");
  typo.applyOverride("time.courrant=0.25");
  EXPECT_NE(constructError(typo).find("time.courrant"), std::string::npos);
}

TEST(ParamsOverride, ListIndex) {
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  tree.applyOverride("initial_conditions.lattices.0.spacing=0.00375");
  const auto lattices = tree.root().child("initial_conditions").child("lattices");
  EXPECT_DOUBLE_EQ(lattices.element(0).get<double>("spacing"), 0.00375);
  EXPECT_DOUBLE_EQ(lattices.element(1).get<double>("spacing"), 0.0075);
  ParamTree fresh = ParamTree::fromString(kTinyScene, "tiny.yaml");
  fresh.applyOverride("initial_conditions.lattices.0.spacing=0.00375");
  sph::Simulation sim(MPI_COMM_WORLD, fresh, kNoOutput);
  EXPECT_EQ(globalCount(sim), 160u + 80u);  // the left lattice doubles from 80 to 160 particles
}

TEST(ParamsOverride, ValueParsedAsYamlListAndMap) {
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  tree.applyOverride("analysis.riemann.window=[-0.2, 0.25]");
  tree.applyOverride("kernel={density: cubic_spline, gradient: quartic}");
  tree.applyOverride(
      "initial_conditions.lattices.1={material: gas, min: [0.0], max: [0.6], spacing: 0.0075,"
      " density: 0.25, pressure: 0.1795}");
  const auto root = tree.root();
  EXPECT_TRUE(root.isMap("kernel"));
  EXPECT_EQ(root.child("kernel").get<std::string>("gradient"), "quartic");
  sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  EXPECT_DOUBLE_EQ(sim.scene().riemann.windowMin, -0.2);
  EXPECT_DOUBLE_EQ(sim.scene().riemann.windowMax, 0.25);
  EXPECT_EQ(sim.scene().kernel.describe(), "cubic_spline/quartic");
  EXPECT_EQ(globalCount(sim), 160u);
}

TEST(ParamsOverride, BadAssignmentsAreRefused) {
  auto refuse = [](const std::string& assignment, const std::string& expect) {
    ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
    try {
      tree.applyOverride(assignment);
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << assignment << ": " << e.what();
      return;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "--set " << assignment << " raised an exception that is not a SceneError: " << e.what();
      return;
    }
    ADD_FAILURE() << "--set " << assignment << " was accepted";
  };
  refuse("initial_conditions.lattices.2.spacing=0.001", "'2' is not an index");
  refuse("initial_conditions.lattices.first.spacing=0.001", "'first' is not an index");
  refuse("initial_conditions.lattices.7=[1]", "'7' is not an index");
  refuse("materials.-1.name=air", "is not an index");
  refuse("dimension.x.y=1", "below a scalar");
  refuse("dimension.x=1", "dimension");
  refuse("time.end", "key.path=value");
  refuse("=0.1", "key.path=value");
  refuse("time.end=[0.1", "cannot parse");
}

// ------------------------------------------------------------------ Params: unknown keys

TEST(ParamsUnknownKeys, MessageNamesFileLineAndEveryKey) {
  ParamTree tree = ParamTree::fromString("a: 1\nb:\n  c: 2\n  typo: 3\nextra: [1, 2]\n", "my_scene.yaml");
  auto root = tree.root();
  EXPECT_EQ(root.get<int>("a"), 1);
  EXPECT_EQ(root.child("b").get<int>("c"), 2);
  try {
    tree.checkAllUsed();
    FAIL() << "unknown keys were not reported";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("my_scene.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("b.typo (line 4)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("extra (line 5)"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("b.c"), std::string::npos) << msg;
  }
}

TEST(ParamsUnknownKeys, AllReadMeansNoError) {
  ParamTree tree = ParamTree::fromString("a: 1\nb: {c: 2}\nv: [1, 2]\n", "ok.yaml");
  auto root = tree.root();
  root.get<int>("a");
  root.child("b").get<int>("c");
  root.vector("v", 2);
  EXPECT_NO_THROW(tree.checkAllUsed());
}

TEST(ParamsUnknownKeys, KeysInsideListEntriesAreChecked) {
  ParamTree tree = ParamTree::fromString("items:\n  - {x: 1, y: 2}\n  - {x: 3}\n", "list.yaml");
  auto items = tree.root().child("items");
  ASSERT_EQ(items.sequenceSize(), 2u);
  EXPECT_EQ(items.element(0).get<int>("x"), 1);
  EXPECT_EQ(items.element(1).get<int>("x"), 3);
  try {
    tree.checkAllUsed();
    FAIL() << "the unread key items.0.y was not reported";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("items.0.y (line 2)"), std::string::npos) << e.what();
  }
}

TEST(ParamsUnknownKeys, SceneTypoNamesKeyFileAndLine) {
  const fs::path file = fs::temp_directory_path() / ("sph_test_scene_" + std::to_string(::getpid()) + ".yaml");
  std::string text = kTinyScene;
  text.replace(text.find("end: 0.01"), 9, "end: 0.01, dtt: 0.1");
  std::ofstream(file) << text;
  ParamTree tree = ParamTree::fromFile(file.string());
  const std::string msg = constructError(tree);
  fs::remove(file);
  EXPECT_NE(msg.find("time.dtt (line 22)"), std::string::npos) << msg;
  EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
}

TEST(ParamsFile, MissingFileAndSyntaxErrorsAreSceneErrors) {
  try {
    ParamTree::fromFile("/nonexistent/dir/absent_scene.yaml");
    FAIL() << "a missing file was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("absent_scene.yaml"), std::string::npos) << e.what();
  }
  try {
    ParamTree::fromString("a: 1\nb: [1, 2\n", "broken.yaml");
    FAIL() << "a syntax error was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("line"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------------ Params: used parameters

TEST(ParamsUsed, RecordHoldsDefaultsTheFileOmitted) {
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  tree.applyOverride("time.end=0.02");
  sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  const YAML::Node used = YAML::Load(tree.usedAsYaml());
  EXPECT_DOUBLE_EQ(used["time"]["end"].as<double>(), 0.02);     // the override
  EXPECT_DOUBLE_EQ(used["time"]["dt"].as<double>(), 0.0025);    // from the file
  EXPECT_DOUBLE_EQ(used["time"]["courant"].as<double>(), 0.3);  // defaults
  EXPECT_EQ(used["time"]["max_steps"].as<long>(), 100000000L);
  EXPECT_TRUE(used["output"]["initial"].as<bool>());
  const YAML::Node lattice = used["initial_conditions"]["lattices"][0];
  ASSERT_TRUE(lattice.IsMap());
  ASSERT_TRUE(lattice["velocity"].IsSequence());
  EXPECT_DOUBLE_EQ(lattice["velocity"][0].as<double>(), 0.0);
  EXPECT_DOUBLE_EQ(lattice["mass"].as<double>(), 1.0 * 0.0075);  // density * spacing
  EXPECT_FALSE(lattice["include_max"].as<bool>());
  EXPECT_TRUE(used["initial_conditions"]["lattices"][1]["include_max"].as<bool>());
}

TEST(ParamsUsed, FallbackOfAGetterIsRecorded) {
  ParamTree tree = ParamTree::fromString("a: 1\nsec: {b: 2}\n", "d.yaml");
  auto root = tree.root();
  EXPECT_EQ(root.get<int>("a"), 1);
  EXPECT_DOUBLE_EQ(root.child("sec").get<double>("missing", 2.5), 2.5);
  EXPECT_EQ(root.get<std::string>("name", "fallback"), "fallback");
  const YAML::Node used = YAML::Load(tree.usedAsYaml());
  EXPECT_DOUBLE_EQ(used["sec"]["missing"].as<double>(), 2.5);
  EXPECT_EQ(used["sec"]["b"].as<int>(), 2);  // unread keys of the file stay in the record
  EXPECT_EQ(used["name"].as<std::string>(), "fallback");
}

// ------------------------------------------------------------------ Params: typed getters

std::string getterError(const std::function<void()>& read) {
  try {
    read();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(ParamsGetters, IntegerRefusesAFraction) {
  ParamTree tree = ParamTree::fromString("n: 1.5\nm: 2\nbig: 3.0\n", "g.yaml");
  auto root = tree.root();
  const std::string msg = getterError([&] { root.get<int>("n"); });
  EXPECT_NE(msg.find("'n'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("integer"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("g.yaml:1"), std::string::npos) << msg;
  EXPECT_NE(getterError([&] { root.get<long>("n"); }).find("integer"), std::string::npos);
  EXPECT_NE(getterError([&] { root.get<int>("n", 4); }).find("integer"), std::string::npos);
  EXPECT_EQ(root.get<int>("m"), 2);
  EXPECT_DOUBLE_EQ(root.get<double>("n"), 1.5);
}

TEST(ParamsGetters, WrongTypesMissingKeysAndRanges) {
  ParamTree tree = ParamTree::fromString(
      "flag: 1\nlist: [1, 2]\nword: abc\nneg: -2\nzero: 0\ninf: .inf\nv: [1, x]\ns: 0.5\n", "t.yaml");
  auto root = tree.root();
  EXPECT_NE(getterError([&] { root.get<bool>("flag"); }).find("true or false"), std::string::npos);
  EXPECT_NE(getterError([&] { root.get<double>("list"); }).find("map or list"), std::string::npos);
  EXPECT_NE(getterError([&] { root.get<double>("word"); }).find("'abc'"), std::string::npos);
  EXPECT_NE(getterError([&] { root.get<double>("inf"); }).find("finite"), std::string::npos);
  EXPECT_NE(getterError([&] { root.get<int>("absent"); }).find("required"), std::string::npos);
  EXPECT_NE(getterError([&] { root.positive("neg"); }).find("positive"), std::string::npos);
  EXPECT_NE(getterError([&] { root.positive("zero"); }).find("positive"), std::string::npos);
  EXPECT_NE(getterError([&] { root.nonNegative("neg", 1.0); }).find("negative"), std::string::npos);
  EXPECT_NE(getterError([&] { root.inRange("neg", 0.5, 0.0, 1.0); }).find("'neg'"), std::string::npos);
  EXPECT_NE(getterError([&] { root.vector("list", 3); }).find("3 entries"), std::string::npos);
  EXPECT_NE(getterError([&] { root.vector("v", 2); }).find("entry 1"), std::string::npos);
  EXPECT_NE(getterError([&] { root.choice("word", {"x", "y"}); }).find("one of x, y"), std::string::npos);
  EXPECT_EQ(root.get<int>("absent", 7), 7);
  EXPECT_DOUBLE_EQ(root.inRange("s", 0.1, 0.0, 1.0), 0.5);
  EXPECT_EQ(root.vector("list", 2), (std::vector<double>{1.0, 2.0}));
}

TEST(ParamsGetters, ShapeQueriesOfAnAbsentKeyAnswerFalse) {
  ParamTree tree = ParamTree::fromString("m: {a: 1}\nl: [1]\ns: 2\n", "q.yaml");
  auto root = tree.root();
  EXPECT_TRUE(root.isMap("m"));
  EXPECT_TRUE(root.isSequence("l"));
  EXPECT_TRUE(root.isScalar("s"));
  EXPECT_FALSE(root.has("absent"));
  bool map = true, seq = true, scalar = true;  // an absent key is neither (and is no error)
  EXPECT_NO_THROW(map = root.isMap("absent"); seq = root.isSequence("absent"); scalar = root.isScalar("absent"));
  EXPECT_FALSE(map || seq || scalar);
}

// ------------------------------------------------------------------ Params: did you mean, --set in messages

TEST(ParamsDidYouMean, NearestNameIsAPlausibleTypoOnly) {
  const std::vector<std::string> keys = {"spacing", "density", "pressure", "dt", "dt_min"};
  EXPECT_EQ(sph::nearestName("spacng", keys), "spacing");
  EXPECT_EQ(sph::nearestName("densty", keys), "density");
  EXPECT_EQ(sph::nearestName("presusre", keys), "pressure");  // a swap of neighbours counts once
  EXPECT_EQ(sph::nearestName("dtt", keys), "dt");
  EXPECT_EQ(sph::nearestName("frobnicate", keys), "");
  EXPECT_EQ(sph::nearestName("x", {"y"}), "");  // one letter replaced is no longer the same word
  EXPECT_EQ(sph::didYouMean("spacng", keys), "; did you mean 'spacing'?");
  EXPECT_EQ(sph::didYouMean("frobnicate", keys), "");
}

TEST(ParamsDidYouMean, UnknownKeyNamesTheNearestKeyOfItsSection) {
  ParamTree tree = ParamTree::fromString("lattice:\n  density: 1\n  spacng: 0.1\n", "dym.yaml");
  auto lattice = tree.root().child("lattice");
  EXPECT_DOUBLE_EQ(lattice.get<double>("density"), 1.0);
  EXPECT_DOUBLE_EQ(lattice.get<double>("spacing", 0.5), 0.5);  // optional here: the typo is unknown
  try {
    tree.checkAllUsed();
    FAIL() << "the unknown key lattice.spacng was not reported";
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dym.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("lattice.spacng (line 3): did you mean 'spacing'?"), std::string::npos) << msg;
  }
}

TEST(ParamsDidYouMean, UnknownKeyOfAListEntryIsComparedWithTheKeysOfEveryEntry) {
  ParamTree tree = ParamTree::fromString("items:\n  - {speed: 1}\n  - {sped: 2}\n", "list.yaml");
  auto items = tree.root().child("items");
  EXPECT_EQ(items.element(0).get<int>("speed"), 1);
  EXPECT_EQ(items.element(1).get<int>("speed", 0), 0);
  try {
    tree.checkAllUsed();
    FAIL() << "the unknown key items.1.sped was not reported";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("items.1.sped (line 3): did you mean 'speed'?"), std::string::npos)
        << e.what();
  }
}

TEST(ParamsDidYouMean, MisspeltRequiredKeyNamesTheTypo) {
  ParamTree tree = ParamTree::fromString("lattice:\n  density: 1\n  spacng: 0.1\n", "req.yaml");
  auto lattice = tree.root().child("lattice");
  const std::string msg = getterError([&] { lattice.positive("spacing"); });
  EXPECT_NE(msg.find("key 'lattice.spacing'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("required but missing"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'spacng', req.yaml:3: a typo?"), std::string::npos) << msg;
  // A key the solver already read is no typo of the missing one.
  ParamTree other = ParamTree::fromString("sec: {dt: 1}\n", "o.yaml");
  auto sec = other.root().child("sec");
  sec.get<double>("dt");
  const std::string plain = getterError([&] { sec.get<double>("dtt"); });
  EXPECT_NE(plain.find("required but missing"), std::string::npos) << plain;
  EXPECT_EQ(plain.find("a typo"), std::string::npos) << plain;
}

TEST(ParamsDidYouMean, MisspeltRequiredKeyOfASceneNamesTheTypo) {
  std::string text = kTinyScene;
  const std::string from = "min: [-0.6], max: [0.0], spacing: 0.0075";
  text.replace(text.find(from), from.size(), "min: [-0.6], max: [0.0], spacng: 0.0075");
  ParamTree tree = ParamTree::fromString(text, "typo.yaml");
  const std::string msg = constructError(tree);
  EXPECT_NE(msg.find("initial_conditions.lattices.0.spacing"), std::string::npos) << msg;  // as before
  EXPECT_NE(msg.find("unknown key 'spacng', typo.yaml:11: a typo?"), std::string::npos) << msg;
}

TEST(ParamsDidYouMean, ChoicesAndKernelAndTermNames) {
  ParamTree tree = ParamTree::fromString("mode: adaptve\n", "c.yaml");
  const std::string msg = getterError([&] { tree.root().choice("mode", {"fixed", "adaptive"}); });
  EXPECT_NE(msg.find("must be one of fixed, adaptive; got 'adaptve'; did you mean 'adaptive'?"), std::string::npos)
      << msg;

  ParamTree kernel = ParamTree::fromFile(badScenesDir() + "/misspelt_kernel.yaml");
  const std::string k = constructError(kernel);
  EXPECT_NE(k.find("cubic_splin"), std::string::npos) << k;
  EXPECT_NE(k.find("did you mean 'cubic_spline'?"), std::string::npos) << k;

  ParamTree term = ParamTree::fromFile(badScenesDir() + "/misspelt_physics_term.yaml");
  const std::string t = constructError(term);
  EXPECT_NE(t.find("did you mean 'pressure_gradient'?"), std::string::npos) << t;
}

TEST(ParamsSetArgument, UnknownKeyOfASetArgumentNamesTheArgumentNotTheFile) {
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  tree.applyOverride("time.frobnicate=1");
  const std::string msg = constructError(tree);
  EXPECT_NE(msg.find("time.frobnicate (from the argument --set time.frobnicate=1)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("on the command line"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("line 1"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("tiny.yaml"), std::string::npos) << "no key of the file is unknown: " << msg;

  ParamTree typo = ParamTree::fromString(kTinyScene, "tiny.yaml");
  typo.applyOverride("time.courrant=0.25");
  const std::string t = constructError(typo);
  EXPECT_NE(t.find("time.courrant (from the argument --set time.courrant=0.25): did you mean 'courant'?"),
            std::string::npos)
      << t;

  ParamTree bad = ParamTree::fromString(kTinyScene, "tiny.yaml");
  bad.applyOverride("time.dt=abc");
  const std::string b = constructError(bad);
  EXPECT_NE(b.find("key 'time.dt'"), std::string::npos) << b;
  EXPECT_NE(b.find("argument --set time.dt=abc"), std::string::npos) << b;
}

TEST(ParamsSetArgument, ProgressKeysAreReadAndChecked) {
  ParamTree tree = ParamTree::fromString(kTinyScene, "tiny.yaml");
  tree.applyOverride("time.progress_seconds=2.5");
  sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
  EXPECT_DOUBLE_EQ(sim.scene().time.progressSeconds, 2.5);
  EXPECT_EQ(sim.scene().time.progressEvery, 10);  // from the file
  const YAML::Node used = YAML::Load(tree.usedAsYaml());
  EXPECT_DOUBLE_EQ(used["time"]["progress_seconds"].as<double>(), 2.5);

  ParamTree negative = ParamTree::fromString(kTinyScene, "tiny.yaml");
  negative.applyOverride("time.progress_seconds=-1");
  EXPECT_NE(constructError(negative).find("time.progress_seconds"), std::string::npos);
}

// ------------------------------------------------------------------ the valid scenes

class ValidScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ValidScene, ParsesAndConstructs) {
  const std::string path = GetParam();
  ParamTree tree = ParamTree::fromFile(path);
  try {
    sph::Simulation sim(MPI_COMM_WORLD, tree, kNoOutput);
    EXPECT_GT(globalCount(sim), 0u);
    // a fixed step must be within the limit at the start; in adaptive mode time.dt is only a bound
    if (sim.scene().time.mode == sph::TimeConfig::Mode::Fixed) {
      EXPECT_LE(sim.scene().time.dt, sim.stabilityLimit().dt);
    }
  } catch (const std::exception& e) {
    FAIL() << path << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, ValidScene, ::testing::ValuesIn(yamlFilesIn(casesDir())), testName);

TEST(ValidScenes, CasesDirectoryIsNotEmpty) { EXPECT_FALSE(yamlFilesIn(casesDir()).empty()) << casesDir(); }

}  // namespace
