// SceneInput: what a scene's text must pass before yaml-cpp builds its node tree (one document, no
// anchors or aliases, no tags, plain-scalar keys each once per map, valid UTF-8 without control
// characters), and the reading of input files that refuses anything but a regular file of bounded
// size.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sph/io/Params.hpp"

namespace sph {
namespace {

/// The offset of the first byte of `s` that does not start a valid UTF-8 sequence (RFC 3629: no
/// overlong forms, no UTF-16 surrogates, nothing above U+10FFFF), or npos when all of it is valid.
std::size_t invalidUtf8At(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t length = 1;
    unsigned codePoint = c;
    if (c < 0x80) {
      ++i;
      continue;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2, codePoint = c & 0x1Fu;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3, codePoint = c & 0x0Fu;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4, codePoint = c & 0x07u;
    } else {
      return i;  // a continuation byte, 0xC0/0xC1 (overlong) or 0xF5 and above
    }
    if (i + length > s.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      const auto next = static_cast<unsigned char>(s[i + k]);
      if ((next & 0xC0u) != 0x80u) return i;
      codePoint = (codePoint << 6) | (next & 0x3Fu);
    }
    if ((length == 3 && codePoint < 0x800) || (length == 4 && (codePoint < 0x10000 || codePoint > 0x10FFFF)) ||
        (codePoint >= 0xD800 && codePoint <= 0xDFFF))
      return i;
    i += length;
  }
  return std::string::npos;
}

/// The offset of the first control character of `s` other than tab, newline and carriage return
/// (C0 controls and DEL, which YAML does not allow in a stream), or npos.
std::size_t controlCharacterAt(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) return i;
  }
  return std::string::npos;
}

std::string hexByte(unsigned char c) {
  const char* digits = "0123456789abcdef";
  return std::string("0x") + digits[c >> 4] + digits[c & 15];
}

/// Notes the first construct of YAML the scene format does not use, as the parser reports the
/// events (which it does before it has seen a syntax error: "[0.1" starts a map with a list as its
/// key), so that a syntax error is reported first and the construct after a complete parse.
class Screen : public YAML::EventHandler {
 public:
  Screen(const std::string& source, bool commandLine, const std::string& prefix)
      : source_(source), commandLine_(commandLine), prefix_(prefix) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      refuse(mark, "", "a second YAML document starts here (after '---'); a scene holds one document");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (atKey()) refuse(mark, parentPath(), "has an empty key");
    checkAnchor(mark, anchor);
    done();
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    refuse(mark, nextPath(), "uses an alias (*name)" + std::string(kNoAnchors));
  }
  void OnAnchor(const YAML::Mark& mark, const std::string& name) override {
    refuse(mark, nextPath(), "defines the anchor '&" + name + "'" + kNoAnchors);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    checkAnchor(mark, anchor);
    checkTag(mark, tag);
    const std::string path = atKey() ? parentPath() : nextPath();
    const char* what = atKey() ? "has a key that" : "has a value that";
    const std::size_t bad = invalidUtf8At(value);
    if (bad != std::string::npos)
      refuse(mark, path,
             std::string(what) + " is not valid UTF-8 (byte " + hexByte(static_cast<unsigned char>(value[bad])) +
                 " at character " + std::to_string(bad + 1) + ")");
    const std::size_t control = controlCharacterAt(value);
    if (control != std::string::npos)
      refuse(mark, path,
             std::string(what) + " holds the control character " + hexByte(static_cast<unsigned char>(value[control])) +
                 " at character " + std::to_string(control + 1));
    if (atKey()) {
      if (value.empty()) refuse(mark, path, "has an empty key");
      // yaml-cpp would keep the first of two equal keys silently
      if (!stack_.back().keys.insert(value).second)
        refuse(mark, join(path, value), "is a duplicate key (each key may appear once in a map)");
      stack_.back().key = value;
    }
    done();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, false, "list");
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, tag, anchor, true, "map");
  }
  void OnMapEnd() override { close(); }

  /// The first construct refused, as the message of a SceneError ("" when there is none).
  const std::string& firstRefusal() const { return first_; }

 private:
  static constexpr const char* kNoAnchors =
      ": YAML anchors (&name) and aliases (*name) are not allowed in a scene (an alias can refer to "
      "itself or expand without bound); write the values out";

  struct Level {
    bool isMap = false;
    std::string path;
    bool atKey = true;           ///< a map: the next node is a key
    std::string key;             ///< a map: the key of the value that follows
    std::set<std::string> keys;  ///< a map: the keys so far
    std::size_t index = 0;
  };

  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }
  bool atKey() const { return !stack_.empty() && stack_.back().isMap && stack_.back().atKey; }
  std::string parentPath() const { return stack_.empty() ? prefix_ : stack_.back().path; }
  /// The dotted path of the node that starts next (a value, or an entry of a list).
  std::string nextPath() const {
    if (stack_.empty()) return prefix_;
    const Level& l = stack_.back();
    if (l.isMap) return l.atKey ? l.path : join(l.path, l.key);
    return join(l.path, std::to_string(l.index));
  }
  /// A node of the innermost map or list is complete.
  void done() {
    if (stack_.empty()) return;
    Level& l = stack_.back();
    if (l.isMap) l.atKey = !l.atKey;
    else ++l.index;
  }
  void open(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, bool isMap, const char* kind) {
    if (atKey()) refuse(mark, parentPath(), std::string("has a ") + kind + " as a key: keys must be plain names");
    checkAnchor(mark, anchor);
    checkTag(mark, tag);
    Level l;
    l.isMap = isMap;
    l.path = nextPath();
    stack_.push_back(l);
  }
  void close() {
    stack_.pop_back();
    done();
  }
  void checkAnchor(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor) refuse(mark, nextPath(), std::string("defines an anchor (&name)") + kNoAnchors);
  }
  /// "?" is a plain node, "!" a quoted scalar; anything else was written as an explicit tag.
  void checkTag(const YAML::Mark& mark, const std::string& tag) {
    if (tag != "?" && tag != "!" && !tag.empty())
      refuse(mark, atKey() ? parentPath() : nextPath(),
             "has the explicit tag '" + tag + "': tags (!!str, !name) are not allowed in a scene");
  }
  void refuse(const YAML::Mark& mark, const std::string& path, const std::string& what) {
    if (!first_.empty()) return;
    const std::string line = mark.line >= 0 ? std::to_string(mark.line + 1) : std::string("?");
    std::string where;
    if (commandLine_) where = "key '" + (path.empty() ? prefix_ : path) + "' (in the argument " + source_ + ")";
    else if (path.empty()) where = source_ + ":" + line;
    else where = "key '" + path + "' in " + source_ + ":" + line;
    first_ = where + ": " + what;
  }

  const std::string& source_;
  bool commandLine_;
  std::string prefix_;
  int documents_ = 0;
  std::vector<Level> stack_;
  std::string first_;
};

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string sizeText(std::uintmax_t bytes) {
  std::ostringstream out;
  out << static_cast<double>(bytes) / (1024.0 * 1024.0) << " MiB";
  return out.str();
}

}  // namespace

void screenYaml(const std::string& text, const std::string& source, bool commandLine, const std::string& keyPrefix) {
  // Where the text as a whole breaks the rules (a comment, between values), by line.
  auto lineAt = [&](std::size_t offset) {
    return std::to_string(1 + std::count(text.begin(), text.begin() + static_cast<long>(offset), '\n'));
  };
  auto place = [&](std::size_t offset) {
    return commandLine ? "the argument " + source : source + ":" + lineAt(offset);
  };
  std::istringstream in(text);
  YAML::Parser parser(in);
  Screen screen(source, commandLine, keyPrefix);
  try {
    // Stop at the first refusal: yaml-cpp 0.7 reads a stray ',' as one more empty document at every
    // call, without end (found by fuzz/fuzz_scene_loader; tests/bad_scenes/stray_comma_documents.yaml).
    while (screen.firstRefusal().empty() && parser.HandleNextDocument(screen)) {
    }
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError((commandLine ? source : source + ":" + std::to_string(e.mark.line + 1)) +
                     ": maps and lists are nested more than " + std::to_string(e.depth()) + " levels deep");
  } catch (const YAML::Exception& e) {
    if (commandLine) throw SceneError(source + ": cannot parse the value: " + e.msg);
    throw SceneError("YAML syntax error in " + source + " at line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!screen.firstRefusal().empty()) throw SceneError(screen.firstRefusal());
  const std::size_t bad = invalidUtf8At(text);
  if (bad != std::string::npos)
    throw SceneError(place(bad) + ": the text is not valid UTF-8 (byte " +
                     hexByte(static_cast<unsigned char>(text[bad])) + ")");
  const std::size_t control = controlCharacterAt(text);
  if (control != std::string::npos)
    throw SceneError(place(control) + ": the text holds the control character " +
                     hexByte(static_cast<unsigned char>(text[control])));
}

void requireRegularFile(const std::string& path, const std::string& what, std::uintmax_t maxBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw SceneError("cannot open " + what + " '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    throw SceneError(what + " '" + path + "' is " + kindOf(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > maxBytes)
    throw SceneError(what + " '" + path + "' holds " + sizeText(static_cast<std::uintmax_t>(st.st_size)) +
                     ", beyond the limit of " + sizeText(maxBytes));
}

void requireDirectoryPath(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  for (fs::path p = fs::path(path).lexically_normal(); !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    const fs::file_status st = fs::status(p, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st))
        throw SceneError(what + " '" + path + "': '" + p.string() + "' exists and is not a directory");
      return;
    }
    if (p == p.parent_path()) return;
  }
}

std::string readRegularFile(const std::string& path, const std::string& what, std::uintmax_t maxBytes) {
  requireRegularFile(path, what, maxBytes);
  // O_NONBLOCK: should the path have been replaced by a FIFO since the check, open() returns at
  // once instead of waiting for a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw SceneError("cannot open " + what + " '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw SceneError(what + " '" + path + "' is " + kindOf(st.st_mode) + ", not a regular file");
  }
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      const int error = errno;
      ::close(fd);
      throw SceneError("cannot read " + what + " '" + path + "': " + std::strerror(error));
    }
    if (got == 0) break;
    text.append(buffer, static_cast<std::size_t>(got));
    if (text.size() > maxBytes) {  // the file grew since the check
      ::close(fd);
      throw SceneError(what + " '" + path + "' holds more than " + sizeText(maxBytes) + ", the limit");
    }
  }
  ::close(fd);
  return text;
}

}  // namespace sph
