// Params: a checked view of a YAML scene file. Every read names its dotted key path; wrong types,
// out-of-range values and missing keys raise SceneError naming the key, file and line; keys that
// were never read are reported as unknown; the values actually used (defaults included) are
// recorded so they can be written beside the output.
#pragma once
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/core/Errors.hpp"

namespace sph {

/// A user-facing error in a scene file or command line: the message says what and where.
class SceneError : public CollectiveError {
 public:
  using CollectiveError::CollectiveError;
};

class ParamNode;

/// The largest scene file read [bytes]: beyond it a file is refused before it is read.
constexpr std::uintmax_t kMaxSceneFileBytes = 16u << 20;

/// Throw SceneError unless `path` is a regular file (not a directory, device, FIFO or socket) of at
/// most `maxBytes`; `what` names the file in messages ("scene file"). Looks at the path only (stat),
/// so a FIFO or /dev/zero is refused without reading or blocking.
void requireRegularFile(const std::string& path, const std::string& what, std::uintmax_t maxBytes);
/// Throw SceneError when the directory `path` could not be created because it, or a directory above
/// it, exists as something other than a directory (a regular file, a device); `what` names the
/// setting in the message ("--output"). Permissions and full disks are left to the run (exit 3).
void requireDirectoryPath(const std::string& path, const std::string& what);
/// The contents of `path` after requireRegularFile, opened without blocking and read to the limit.
std::string readRegularFile(const std::string& path, const std::string& what, std::uintmax_t maxBytes);
/// Refuse, before yaml-cpp builds a node tree from it, YAML text that is more than one document,
/// has anchors or aliases, explicit tags, keys that are maps or lists or empty or repeated in a map, or scalars that
/// are not valid UTF-8 or hold control characters; and syntax errors. The message names `source`, the line and the key
/// path (below `keyPrefix`); for `commandLine` text, `source` is the argument.
void screenYaml(const std::string& text, const std::string& source, bool commandLine = false,
                const std::string& keyPrefix = "");

/// The entry of `valid` nearest to `word` by edit distance (insertions, deletions, substitutions
/// and swaps of neighbours, case-insensitive), or "" when none is close enough to be a likely typo
/// (distance at most a third of the longer name, at least 1, and less than the word's length).
std::string nearestName(const std::string& word, const std::vector<std::string>& valid);
/// "; did you mean 'x'?" for the nearest valid name (nearestName), or "" when there is none.
std::string didYouMean(const std::string& word, const std::vector<std::string>& valid);

/// A loaded scene file plus its command-line overrides, with bookkeeping of which keys were used.
class ParamTree {
 public:
  /// Load a YAML file; throws SceneError for a missing file or a YAML syntax error (with line).
  static ParamTree fromFile(const std::string& path);
  /// Parse YAML text (for tests); `sourceName` stands for the file name in messages.
  static ParamTree fromString(const std::string& text, const std::string& sourceName = "<string>");

  /// Apply `key.path=value` (value parsed as YAML, so lists `[1,2]` work; list entries by index).
  /// Messages about the key, or a key below it, then name the argument `--set key.path=value`.
  void applyOverride(const std::string& assignment);

  ParamNode root();
  /// Throw SceneError listing every key of the file (or of a --set argument) that no part of the
  /// solver read, each with the nearest key the solver asked for in the same map (did you mean).
  void checkAllUsed() const;
  /// The parameters actually used, defaults included, as YAML text.
  std::string usedAsYaml() const;
  const std::string& source() const { return state_->source; }

 private:
  struct State {
    std::string source;
    YAML::Node document;
    YAML::Node used;
    bool usedInitialised = false;
    std::set<std::string> readPaths;    ///< values read whole (scalars, lists of numbers or names)
    std::set<std::string> structPaths;  ///< maps and lists entered (child, section, element)
    std::set<std::string> overridden;
    std::map<std::string, std::string> overrideArgument;  ///< key path -> "--set key=value" as given
    /// The keys the solver asked for (read, tested or looked up), per map; list indices in the map
    /// path are replaced by '*', so the entries of a list share one set. These are the valid keys
    /// the did-you-mean suggestions are drawn from.
    std::map<std::string, std::set<std::string>> asked;
  };
  /// The --set argument that set `path` or a map above it ("" when the file set it).
  static std::string overrideOf(const State& s, const std::string& path);
  explicit ParamTree(std::shared_ptr<State> s) : state_(std::move(s)) {}
  std::shared_ptr<State> state_;
  friend class ParamNode;
};

/// One map or sequence node of the scene, addressed by its dotted path.
class ParamNode {
 public:
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;
  bool isMap(const std::string& key) const;
  bool isSequence(const std::string& key) const;
  bool isScalar(const std::string& key) const;

  ParamNode child(const std::string& key) const;  ///< a required map or sequence
  /// An optional map: the child map, or an empty one when the key is absent or has no value.
  ParamNode section(const std::string& key) const;
  std::size_t sequenceSize() const;            ///< for a sequence node
  ParamNode element(std::size_t index) const;  ///< entry of a sequence node
  std::vector<std::string> keys() const;       ///< keys of a map node

  template <class T> T get(const std::string& key) const;  ///< required scalar
  template <class T> T get(const std::string& key, const T& fallback) const;

  double positive(const std::string& key) const;
  double positive(const std::string& key, double fallback) const;
  double nonNegative(const std::string& key, double fallback) const;
  double inRange(const std::string& key, double fallback, double lo, double hi) const;
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  std::vector<double> vector(const std::string& key, std::size_t expected) const;
  std::vector<double> vector(const std::string& key, std::size_t expected, const std::vector<double>& fallback) const;
  std::vector<std::string> stringList(const std::string& key) const;
  /// A list of `expected` true/false (plain, unquoted), one per axis.
  std::vector<bool> flags(const std::string& key, std::size_t expected) const;

  /// Raise a SceneError about `key` of this node with the file and line.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string where(const std::string& key) const;  ///< "key 'a.b' in file:line"

 private:
  ParamNode(std::shared_ptr<ParamTree::State> s, YAML::Node node, std::string path)
      : state_(std::move(s)), node_(std::move(node)), path_(std::move(path)) {}
  std::string childPath(const std::string& key) const;
  YAML::Node lookup(const std::string& key) const;
  void recordUse(const std::string& key, const YAML::Node& value) const;
  /// Raise "is required but missing", naming an unused key of this map that is probably its typo.
  [[noreturn]] void failMissing(const std::string& key) const;
  std::shared_ptr<ParamTree::State> state_;
  YAML::Node node_;
  std::string path_;
  friend class ParamTree;
};

}  // namespace sph
