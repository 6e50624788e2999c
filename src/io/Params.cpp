// Params: checked reading of YAML scene files, command-line overrides, unknown-key detection and
// the record of the parameters actually used.
#include "sph/io/Params.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

namespace sph {
namespace {

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(path);
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool isIndex(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

std::string lineOf(const YAML::Node& n) {
  const auto mark = n.Mark();
  return mark.line >= 0 ? std::to_string(mark.line + 1) : "?";
}

/// The map path with list indices replaced by '*': the entries of a list share their asked keys.
std::string generalPath(const std::string& path) {
  std::string out;
  for (const auto& p : splitPath(path)) {
    if (!out.empty()) out += ".";
    out += isIndex(p) ? std::string("*") : p;
  }
  return out;
}

std::string parentOf(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string lastOf(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

/// Walk (and create, for maps) the nodes along `parts` of `root`; returns the handle of the last.
YAML::Node walkCreate(YAML::Node root, const std::vector<std::string>& parts, const std::string& full) {
  YAML::Node cur;
  cur.reset(root);
  for (const auto& p : parts) {
    YAML::Node next;
    if (cur.IsSequence()) {
      if (!isIndex(p) || std::stoul(p) >= cur.size())
        throw SceneError("--set " + full + ": '" + p + "' is not an index of the list (it has " +
                         std::to_string(cur.size()) + " entries)");
      next.reset(cur[std::stoul(p)]);
    } else {
      if (cur.IsScalar()) throw SceneError("--set " + full + ": '" + p + "' is below a scalar value");
      next.reset(cur[p]);
    }
    cur.reset(next);
  }
  return cur;
}

}  // namespace

std::string ParamTree::overrideOf(const State& s, const std::string& path) {
  // The longest overridden key that is `path` or a map above it.
  std::string found;
  for (const auto& kv : s.overrideArgument)
    if ((path == kv.first || path.rfind(kv.first + ".", 0) == 0) && kv.first.size() >= found.size()) found = kv.first;
  return found.empty() ? std::string() : s.overrideArgument.at(found);
}

ParamTree ParamTree::fromFile(const std::string& path) {
  return fromString(readRegularFile(path, "scene file", kMaxSceneFileBytes), path);
}

ParamTree ParamTree::fromString(const std::string& text, const std::string& sourceName) {
  auto state = std::make_shared<State>();
  state->source = sourceName;
  screenYaml(text, sourceName);  // one document, no anchors or aliases, valid UTF-8, ...
  try {
    state->document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError("YAML syntax error in " + sourceName + " at line " + std::to_string(e.mark.line + 1) +
                     ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!state->document.IsMap())
    throw SceneError("scene file " + sourceName + " must be a YAML map of keys (got " +
                     (state->document.IsNull() ? std::string("an empty file") : std::string("something else")) + ")");
  return ParamTree(state);
}

void ParamTree::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw SceneError("--set expects key.path=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  const std::string valueText = assignment.substr(eq + 1);
  YAML::Node value;
  screenYaml(valueText, "--set " + assignment, true, key);
  try {
    value = YAML::Load(valueText);
  } catch (const YAML::Exception& e) {
    throw SceneError("--set " + key + ": cannot parse value '" + valueText + "': " + e.msg);
  }
  auto parts = splitPath(key);
  const std::string last = parts.back();
  parts.pop_back();
  YAML::Node parent = walkCreate(state_->document, parts, key);
  if (parent.IsScalar())
    throw SceneError("--set " + key + ": '" + last + "' is below the scalar value '" + parent.as<std::string>() + "'");
  if (parent.IsSequence()) {
    if (!isIndex(last) || std::stoul(last) >= parent.size())
      throw SceneError("--set " + key + ": '" + last + "' is not an index of the list");
    parent[std::stoul(last)] = value;
  } else {
    parent[last] = value;
  }
  state_->overridden.insert(key);
  state_->overrideArgument[key] = "--set " + assignment;
}

ParamNode ParamTree::root() {
  if (!state_->usedInitialised) {  // the record starts as the file with its overrides applied
    state_->used = YAML::Clone(state_->document);
    state_->usedInitialised = true;
  }
  return ParamNode(state_, state_->document, "");
}

void ParamTree::checkAllUsed() const {
  std::vector<std::string> unknown;  // dotted paths
  // Depth-first walk over the document: every value must have been read, whole or entry by entry.
  struct Walker {
    const State& st;
    std::vector<std::string>& out;
    void walk(const YAML::Node& n, const std::string& path) {
      if (!path.empty() && st.readPaths.count(path)) return;
      const bool entered = path.empty() || st.structPaths.count(path);
      if (n.IsMap() && n.size() > 0) {
        for (const auto& kv : n) {
          const std::string key = kv.first.as<std::string>();
          walk(kv.second, path.empty() ? key : path + "." + key);
        }
      } else if (n.IsSequence() && n.size() > 0 && entered) {
        for (std::size_t i = 0; i < n.size(); ++i) walk(n[i], path + "." + std::to_string(i));
      } else if (!entered) {
        out.push_back(path);
      }
    }
  } walker{*state_, unknown};
  walker.walk(state_->document, "");
  if (unknown.empty()) return;
  // Where each key came from (file line or --set argument) and the nearest key the solver asked
  // for in the same map: the keys it asked for are the valid ones.
  bool fromFile = false, fromCommandLine = false;
  std::vector<std::string> lines;
  for (const auto& path : unknown) {
    const std::string argument = overrideOf(*state_, path);
    std::string line = path;
    if (argument.empty()) {
      fromFile = true;
      YAML::Node n;
      n.reset(state_->document);
      for (const auto& p : splitPath(path)) {
        YAML::Node next;
        if (n.IsSequence() && isIndex(p)) next.reset(n[std::stoul(p)]);
        else next.reset(n[p]);
        n.reset(next);
      }
      line += " (line " + lineOf(n) + ")";
    } else {
      fromCommandLine = true;
      line += " (from the argument " + argument + ")";
    }
    const auto asked = state_->asked.find(generalPath(parentOf(path)));
    if (asked != state_->asked.end()) {
      // Prefer keys the map does not hold already (a typo is usually for a key left out).
      std::vector<std::string> absent, all(asked->second.begin(), asked->second.end());
      YAML::Node parent;
      parent.reset(state_->document);
      for (const auto& p : splitPath(parentOf(path))) {
        YAML::Node next;
        if (parent.IsSequence() && isIndex(p)) next.reset(parent[std::stoul(p)]);
        else next.reset(parent[p]);
        parent.reset(next);
      }
      for (const auto& k : all) {
        const YAML::Node& constParent = parent;
        if (!constParent.IsMap() || !constParent[k].IsDefined()) absent.push_back(k);
      }
      std::string near = nearestName(lastOf(path), absent);
      if (near.empty()) near = nearestName(lastOf(path), all);
      if (!near.empty()) line += ": did you mean '" + near + "'?";
    }
    lines.push_back(line);
  }
  std::string msg = "unknown or unused key" + std::string(unknown.size() > 1 ? "s" : "");
  if (fromFile) msg += " in " + state_->source;
  if (fromCommandLine) msg += fromFile ? " and on the command line" : " on the command line";
  msg += ":";
  for (const auto& l : lines) msg += "\n  " + l;
  msg +=
      "\n(a key is unused when it is misspelt, or belongs to a physics term the scene does not enable;"
      " see README.md, 'Scene file reference')";
  throw SceneError(msg);
}

std::string ParamTree::usedAsYaml() const {
  YAML::Emitter out;
  out << state_->used;
  return std::string(out.c_str()) + "\n";
}

// ---------------------------------------------------------------- ParamNode

std::string ParamNode::childPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

YAML::Node ParamNode::lookup(const std::string& key) const {
  state_->asked[generalPath(path_)].insert(key);
  const YAML::Node& constNode = node_;
  if (!constNode.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  return constNode[key];
}

bool ParamNode::has(const std::string& key) const {
  const YAML::Node n = lookup(key);
  return n.IsDefined() && !n.IsNull();
}
bool ParamNode::isMap(const std::string& key) const {
  const YAML::Node n = lookup(key);
  return n.IsDefined() && n.IsMap();
}
bool ParamNode::isSequence(const std::string& key) const {
  const YAML::Node n = lookup(key);
  return n.IsDefined() && n.IsSequence();
}
bool ParamNode::isScalar(const std::string& key) const {
  const YAML::Node n = lookup(key);
  return n.IsDefined() && n.IsScalar();
}

std::string ParamNode::where(const std::string& key) const {
  const std::string full = childPath(key);
  const std::string argument = ParamTree::overrideOf(*state_, full);
  if (!argument.empty()) return "key '" + full + "' (set on the command line by the argument " + argument + ")";
  const YAML::Node n = lookup(key);
  if (!n.IsDefined()) return "key '" + full + "' in " + state_->source;
  return "key '" + full + "' in " + state_->source + ":" + lineOf(n);
}

void ParamNode::fail(const std::string& key, const std::string& what) const {
  throw SceneError(where(key) + ": " + what);
}

void ParamNode::failMissing(const std::string& key) const {
  // A key of this map that nothing asked for yet and that lies near the missing one is probably
  // its typo ("spacng" for "spacing").
  std::vector<std::string> unasked;
  const auto asked = state_->asked.find(generalPath(path_));
  for (const auto& k : keys())
    if (asked == state_->asked.end() || !asked->second.count(k)) unasked.push_back(k);
  const std::string near = nearestName(key, unasked);
  if (near.empty()) fail(key, "is required but missing");
  const YAML::Node& constNode = node_;
  const std::string argument = ParamTree::overrideOf(*state_, childPath(near));
  const std::string at = argument.empty() ? state_->source + ":" + lineOf(constNode[near]) : argument;
  fail(key, "is required but missing (the section has an unknown key '" + near + "', " + at + ": a typo?)");
}

void ParamNode::recordUse(const std::string& key, const YAML::Node& value) const {
  const std::string full = childPath(key);
  state_->readPaths.insert(full);
  // Mirror the value into the record of used parameters (adds defaults the file left out).
  YAML::Node cur;
  cur.reset(state_->used);
  for (const auto& p : splitPath(path_)) {
    if (p.empty()) continue;
    YAML::Node next;
    if (cur.IsSequence() && isIndex(p)) next.reset(cur[std::stoul(p)]);
    else next.reset(cur[p]);
    cur.reset(next);
  }
  if (!cur[key].IsDefined() || cur[key].IsNull()) cur[key] = YAML::Clone(value);
}

ParamNode ParamNode::child(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) failMissing(key);
  if (!n.IsMap() && !n.IsSequence()) fail(key, "must be a map or a list, got the scalar '" + n.as<std::string>() + "'");
  state_->structPaths.insert(childPath(key));
  return ParamNode(state_, n, childPath(key));
}

ParamNode ParamNode::section(const std::string& key) const {
  const YAML::Node n = lookup(key);
  state_->structPaths.insert(childPath(key));
  if (!n.IsDefined() || n.IsNull()) return ParamNode(state_, YAML::Node(YAML::NodeType::Map), childPath(key));
  if (!n.IsMap()) fail(key, "must be a map of parameters (or empty)");
  return ParamNode(state_, n, childPath(key));
}

std::size_t ParamNode::sequenceSize() const { return node_.IsSequence() ? node_.size() : 0; }

ParamNode ParamNode::element(std::size_t index) const {
  const YAML::Node& constNode = node_;
  const std::string p = childPath(std::to_string(index));
  state_->structPaths.insert(p);
  return ParamNode(state_, constNode[index], p);
}

std::vector<std::string> ParamNode::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap())
    for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

namespace {
/// The message for a subnormal number: below the smallest normal double, it has lost precision,
/// and its reciprocal (a cell count, a step count) overflows.
std::string subnormal(const std::string& text) {
  return "is " + text + ", a subnormal number (below 2.2e-308, the smallest normal double): give 0 or a normal number";
}

template <class T> const char* typeName() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else return "a string";
}
}  // namespace

template <class T> T ParamNode::get(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) failMissing(key);
  if (!n.IsScalar()) fail(key, std::string("must be ") + typeName<T>() + ", got a map or list");
  if constexpr (!std::is_same_v<T, std::string>) {
    if (n.Tag() == "!")  // yaml-cpp tags a quoted scalar "!", a plain one "?"
      fail(key, std::string("must be ") + typeName<T>() + ", got the quoted string '" + n.as<std::string>() +
                    "' (write numbers and true/false without quotes)");
  }
  T value{};
  try {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      const double asDouble = n.as<double>();
      if (std::floor(asDouble) != asDouble || std::fabs(asDouble) > 9.0e15) throw YAML::BadConversion(n.Mark());
      value = static_cast<T>(asDouble);
    } else {
      value = n.as<T>();
    }
  } catch (const YAML::Exception&) {
    fail(key, std::string("must be ") + typeName<T>() + ", got '" + n.as<std::string>() + "'");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail(key, "must be a finite number, got '" + n.as<std::string>() + "'");
    if (value != 0 && std::fabs(value) < std::numeric_limits<double>::min()) fail(key, subnormal(n.as<std::string>()));
  }
  recordUse(key, n);
  return value;
}

template <class T> T ParamNode::get(const std::string& key, const T& fallback) const {
  if (!has(key)) {
    recordUse(key, YAML::Node(fallback));
    return fallback;
  }
  return get<T>(key);
}

template double ParamNode::get<double>(const std::string&) const;
template int ParamNode::get<int>(const std::string&) const;
template long ParamNode::get<long>(const std::string&) const;
template bool ParamNode::get<bool>(const std::string&) const;
template std::string ParamNode::get<std::string>(const std::string&) const;
template double ParamNode::get<double>(const std::string&, const double&) const;
template int ParamNode::get<int>(const std::string&, const int&) const;
template long ParamNode::get<long>(const std::string&, const long&) const;
template bool ParamNode::get<bool>(const std::string&, const bool&) const;
template std::string ParamNode::get<std::string>(const std::string&, const std::string&) const;

double ParamNode::positive(const std::string& key) const {
  const double v = get<double>(key);
  if (!(v > 0)) fail(key, "must be positive, got " + number(v));
  return v;
}
double ParamNode::positive(const std::string& key, double fallback) const {
  const double v = get<double>(key, fallback);
  if (!(v > 0)) fail(key, "must be positive, got " + number(v));
  return v;
}
double ParamNode::nonNegative(const std::string& key, double fallback) const {
  const double v = get<double>(key, fallback);
  if (v < 0) fail(key, "must not be negative, got " + number(v));
  return v;
}
double ParamNode::inRange(const std::string& key, double fallback, double lo, double hi) const {
  const double v = get<double>(key, fallback);
  if (v < lo || v > hi) fail(key, "must lie in [" + number(lo) + ", " + number(hi) + "], got " + number(v));
  return v;
}

std::string ParamNode::choice(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string v = get<std::string>(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "must be one of " + list + "; got '" + v + "'" + didYouMean(v, allowed));
}
std::string ParamNode::choice(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) const {
  if (!has(key)) {
    recordUse(key, YAML::Node(fallback));
    return fallback;
  }
  return choice(key, allowed);
}

std::vector<double> ParamNode::vector(const std::string& key, std::size_t expected) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) failMissing(key);
  std::vector<double> out;
  if (n.IsScalar() && expected == 1) {
    out.push_back(get<double>(key));
    return out;
  }
  if (!n.IsSequence()) fail(key, "must be a list of " + std::to_string(expected) + " numbers");
  if (n.size() != expected)
    fail(key,
         "must have " + std::to_string(expected) + " entries (one per dimension), got " + std::to_string(n.size()));
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n[i].IsScalar() && n[i].Tag() == "!")
      fail(key, "entry " + std::to_string(i) + " must be a number, got the quoted string '" + n[i].as<std::string>() +
                    "' (write numbers without quotes)");
    try {
      out.push_back(n[i].as<double>());
    } catch (const YAML::Exception&) {
      fail(key, "entry " + std::to_string(i) + " must be a number, got '" + n[i].as<std::string>() + "'");
    }
    if (!std::isfinite(out.back())) fail(key, "entry " + std::to_string(i) + " must be finite");
    if (out.back() != 0 && std::fabs(out.back()) < std::numeric_limits<double>::min())
      fail(key, "entry " + std::to_string(i) + " " + subnormal(n[i].as<std::string>()));
  }
  recordUse(key, n);
  return out;
}

std::vector<double> ParamNode::vector(const std::string& key, std::size_t expected,
                                      const std::vector<double>& fallback) const {
  if (!has(key)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (double v : fallback) seq.push_back(v);
    recordUse(key, seq);
    return fallback;
  }
  return vector(key, expected);
}

std::vector<bool> ParamNode::flags(const std::string& key, std::size_t expected) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) failMissing(key);
  if (!n.IsSequence() || n.size() != expected)
    fail(key, "must be a list of " + std::to_string(expected) + " true/false, one per axis");
  std::vector<bool> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string text = n[i].IsScalar() ? n[i].as<std::string>() : std::string();
    if (!n[i].IsScalar() || n[i].Tag() == "!" || (text != "true" && text != "false"))
      fail(key, "entry " + std::to_string(i) + " must be true or false (without quotes), got '" + text + "'");
    out.push_back(text == "true");
  }
  recordUse(key, n);
  return out;
}

std::vector<std::string> ParamNode::stringList(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined() || n.IsNull()) failMissing(key);
  if (!n.IsSequence()) fail(key, "must be a list of names");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) fail(key, "entry " + std::to_string(i) + " must be a name");
    out.push_back(n[i].as<std::string>());
  }
  recordUse(key, n);
  return out;
}

}  // namespace sph
