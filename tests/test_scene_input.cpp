// Scene input refused by class before or while it is parsed: anchors and aliases, a second YAML
// document, complex keys, tags, invalid UTF-8 and control characters (screenYaml); quoted strings
// where a number or true/false is meant and subnormal numbers (ParamNode); files that are not
// regular or too large (requireRegularFile, readRegularFile). Each message names the key and line.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "sph/io/Params.hpp"

namespace fs = std::filesystem;
using sph::ParamTree;
using sph::SceneError;

namespace {

/// The message of the SceneError `action` raises ("" when it raises none).
std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

double secondsOf(const std::function<void()>& action) {
  const auto start = std::chrono::steady_clock::now();
  action();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A fresh directory under the system temporary directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "sph_scene_input_XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// ------------------------------------------------------------------ YAML constructs

TEST(SceneInput, SelfReferencingAliasIsRefusedBeforeTheTreeIsBuilt) {
  const std::string e = errorOf([] { ParamTree::fromString("scene: x\nmaterials: &m [blob, *m]\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "key 'materials' in s.yaml:2")) << e;
  EXPECT_TRUE(contains(e, "anchor '&m'")) << e;
  EXPECT_TRUE(contains(e, "aliases")) << e;
}

TEST(SceneInput, AliasBombIsRefusedAtOnce) {
  std::string bomb = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int i = 1; i < 12; ++i) {
    bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) bomb += (k ? ", *a" : "*a") + std::to_string(i - 1);
    bomb += "]\n";
  }
  std::string e;
  const double seconds = secondsOf([&] { e = errorOf([&] { ParamTree::fromString(bomb, "bomb.yaml"); }); });
  EXPECT_TRUE(contains(e, "key 'a0' in bomb.yaml:1")) << e;
  EXPECT_LT(seconds, 1.0);
}

TEST(SceneInput, AliasWithoutAnchorIsRefused) {
  const std::string e = errorOf([] { ParamTree::fromString("a: 1\nb: *nowhere\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "s.yaml")) << e;
  EXPECT_TRUE(contains(e, "2")) << "the line: " << e;
}

TEST(SceneInput, SecondDocumentIsRefusedWithItsLine) {
  std::string e = errorOf([] { ParamTree::fromString("a: 1\nb: 2\n---\nc: 3\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "s.yaml:3")) << "the line of the --- : " << e;
  EXPECT_TRUE(contains(e, "second YAML document")) << e;
  e = errorOf([] { ParamTree::fromString("a: 1\n---\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "second YAML document")) << "an empty second document: " << e;
  // One document with its explicit markers is fine.
  EXPECT_EQ(errorOf([] { ParamTree::fromString("---\na: 1\n...\n", "s.yaml"); }), "");
}

TEST(SceneInput, ComplexAndEmptyKeysAndTagsAreRefused) {
  std::string e = errorOf([] { ParamTree::fromString("a: 1\n? [x, y]\n: 2\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "s.yaml:2")) << e;
  EXPECT_TRUE(contains(e, "list as a key")) << e;
  e = errorOf([] { ParamTree::fromString("physics:\n  {x: 1}: {}\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "key 'physics' in s.yaml:2")) << e;
  EXPECT_TRUE(contains(e, "map as a key")) << e;
  e = errorOf([] { ParamTree::fromString("a: 1\n~: 2\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "empty key")) << e;
  e = errorOf([] { ParamTree::fromString("time:\n  end: !!str 0.1\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "key 'time.end' in s.yaml:2")) << e;
  EXPECT_TRUE(contains(e, "tag")) << e;
}

TEST(SceneInput, DeepNestingIsRefused) {
  const std::string deep = "a: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  const std::string e = errorOf([&] { ParamTree::fromString(deep, "s.yaml"); });
  EXPECT_TRUE(contains(e, "s.yaml")) << e;
  EXPECT_TRUE(contains(e, "nested more than")) << e;
}

TEST(SceneInput, InvalidUtf8AndControlCharactersAreRefusedWithTheKey) {
  std::string e = errorOf([] {
    ParamTree::fromString(
        "materials:\n  - name: g\xff\xfe"
        "as\n",
        "s.yaml");
  });
  EXPECT_TRUE(contains(e, "key 'materials.0.name' in s.yaml:2")) << e;
  EXPECT_TRUE(contains(e, "not valid UTF-8 (byte 0xff")) << e;
  e = errorOf([] {
    ParamTree::fromString(
        "scene: a\xc0\xaf"
        "b\n",
        "s.yaml");
  });
  EXPECT_TRUE(contains(e, "not valid UTF-8 (byte 0xc0")) << "an overlong '/': " << e;
  e = errorOf([] {
    ParamTree::fromString(
        "scene: a\xed\xa0\x80"
        "b\n",
        "s.yaml");
  });
  EXPECT_TRUE(contains(e, "not valid UTF-8 (byte 0xed")) << "a UTF-16 surrogate: " << e;
  e = errorOf([] {
    ParamTree::fromString(
        "scene: a\xe6\xb0"
        "\n",
        "s.yaml");
  });
  EXPECT_TRUE(contains(e, "not valid UTF-8")) << "a truncated sequence: " << e;
  e = errorOf([] { ParamTree::fromString("# comment \xff\nscene: a\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "s.yaml:1")) << "in a comment: " << e;
  e = errorOf([] { ParamTree::fromString("scene: \"a\\x01b\"\n", "s.yaml"); });
  EXPECT_TRUE(contains(e, "key 'scene' in s.yaml:1")) << e;
  EXPECT_TRUE(contains(e, "control character 0x01")) << e;
  // Valid UTF-8 of two, three and four bytes is accepted.
  ParamTree tree = ParamTree::fromString("scene: \"g\xc3\xa5s \xe6\xb0\xb4 \xf0\x9f\x8c\x8a\"\n", "s.yaml");
  EXPECT_EQ(tree.root().get<std::string>("scene"), "g\xc3\xa5s \xe6\xb0\xb4 \xf0\x9f\x8c\x8a");
}

TEST(SceneInput, OverridesPassTheSameScreen) {
  ParamTree tree = ParamTree::fromString("time: {end: 1.0}\n", "s.yaml");
  std::string e = errorOf([&] { tree.applyOverride("time.end=&a 0.5"); });
  EXPECT_TRUE(contains(e, "--set time.end=&a 0.5")) << e;
  EXPECT_TRUE(contains(e, "anchor")) << e;
  e = errorOf([&] { tree.applyOverride("materials=[x, *a]"); });
  EXPECT_TRUE(contains(e, "--set materials=[x, *a]")) << e;
  e = errorOf([&] { tree.applyOverride("time.end=0.5\n---\nx: 1"); });
  EXPECT_TRUE(contains(e, "second YAML document")) << e;
  e = errorOf([&] { tree.applyOverride("scene=a\xff"); });
  EXPECT_TRUE(contains(e, "key 'scene'")) << e;
  EXPECT_TRUE(contains(e, "not valid UTF-8")) << e;
  tree.applyOverride("time.end=\"0.5\"");
  e = errorOf([&] { tree.root().child("time").get<double>("end"); });
  EXPECT_TRUE(contains(e, "--set time.end=\"0.5\"")) << e;
  EXPECT_TRUE(contains(e, "quoted string")) << e;
}

// ------------------------------------------------------------------ strict scalars

TEST(SceneInput, QuotedStringIsNotANumberNorABoolean) {
  ParamTree tree = ParamTree::fromString(
      "a: \"0.3\"\nb: '2'\nc: \"yes\"\nd: 0.3\ne: true\nname: \"0.3\"\nv: [1, \"2\"]\nf: [true, \"false\"]\n",
      "s.yaml");
  const sph::ParamNode root = tree.root();
  std::string e = errorOf([&] { root.get<double>("a"); });
  EXPECT_TRUE(contains(e, "key 'a' in s.yaml:1")) << e;
  EXPECT_TRUE(contains(e, "quoted string '0.3'")) << e;
  EXPECT_TRUE(contains(errorOf([&] { root.get<int>("b"); }), "quoted string '2'"));
  EXPECT_TRUE(contains(errorOf([&] { root.get<bool>("c"); }), "quoted string 'yes'"));
  EXPECT_DOUBLE_EQ(root.get<double>("d"), 0.3);
  EXPECT_TRUE(root.get<bool>("e"));
  EXPECT_EQ(root.get<std::string>("name"), "0.3");  // a string may be quoted
  e = errorOf([&] { root.vector("v", 2); });
  EXPECT_TRUE(contains(e, "entry 1 must be a number, got the quoted string '2'")) << e;
  e = errorOf([&] { root.flags("f", 2); });
  EXPECT_TRUE(contains(e, "entry 1 must be true or false (without quotes)")) << e;
}

TEST(SceneInput, SubnormalNumbersAreRefused) {
  ParamTree tree = ParamTree::fromString("h: 4.9e-324\ng: -1e-310\nn: 2.3e-308\nz: 0\nv: [0.1, 1e-320]\n", "s.yaml");
  const sph::ParamNode root = tree.root();
  std::string e = errorOf([&] { root.positive("h"); });
  EXPECT_TRUE(contains(e, "key 'h' in s.yaml:1")) << e;
  EXPECT_TRUE(contains(e, "subnormal")) << e;
  EXPECT_TRUE(contains(errorOf([&] { root.get<double>("g"); }), "subnormal"));
  EXPECT_DOUBLE_EQ(root.get<double>("n"), 2.3e-308);  // the smallest normal doubles are fine
  EXPECT_DOUBLE_EQ(root.get<double>("z"), 0.0);
  EXPECT_TRUE(contains(errorOf([&] { root.vector("v", 2); }), "entry 1 is 1e-320, a subnormal"));
}

// ------------------------------------------------------------------ files

TEST(SceneInput, NonRegularFilesAreRefusedWithoutReading) {
  TempDir dir;
  const std::string fifo = (dir.path / "scene.fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  struct Case {
    std::string path, expect;
  };
  for (const Case& c : {Case{"/dev/zero", "is a character device"}, Case{"/dev/urandom", "is a character device"},
                        Case{fifo, "is a FIFO"}, Case{dir.path.string(), "is a directory"},
                        Case{(dir.path / "missing.yaml").string(), "No such file"}}) {
    std::string e;
    const double seconds = secondsOf([&] { e = errorOf([&] { ParamTree::fromFile(c.path); }); });
    EXPECT_TRUE(contains(e, "scene file '" + c.path + "'")) << c.path << ": " << e;
    EXPECT_TRUE(contains(e, c.expect)) << c.path << ": " << e;
    EXPECT_LT(seconds, 1.0) << c.path;
  }
}

TEST(SceneInput, FileAboveTheSizeLimitIsRefusedBeforeReading) {
  TempDir dir;
  const fs::path big = dir.path / "big.yaml";
  { std::ofstream(big) << "scene: x\n"; }
  fs::resize_file(big, sph::kMaxSceneFileBytes + 1);  // sparse: no 16 MiB written
  const std::string e = errorOf([&] { ParamTree::fromFile(big.string()); });
  EXPECT_TRUE(contains(e, "big.yaml")) << e;
  EXPECT_TRUE(contains(e, "beyond the limit of 16 MiB")) << e;
  { std::ofstream(big, std::ios::trunc) << "scene: x\n"; }
  EXPECT_EQ(ParamTree::fromFile(big.string()).root().get<std::string>("scene"), "x");
}

}  // namespace
