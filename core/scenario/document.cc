#include "core/scenario/document.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "core/scenario/reader.h"

namespace inhand::scenario {
namespace {

int LineOf(const YAML::Mark& m) { return m.line >= 0 ? m.line + 1 : 1; }

// walks the parser's events (aliases are not expanded there) and throws on the first problem
class Checker : public YAML::EventHandler {
 public:
  Checker(const std::string& text, const std::string& origin) : text_(text), origin_(origin) {}

  int documents() const { return documents_; }
  bool root_is_map() const { return root_kind_ == Kind::kMap; }
  bool root_is_empty() const { return root_kind_ == Kind::kNone || root_kind_ == Kind::kNull; }
  int root_line() const { return root_line_; }

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      Fail(mark, "", "a second YAML document ('---'): a scenario is exactly one document");
  }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const std::string path = Begin(mark, Kind::kNull);
    (void)path;
    Leaf(anchor, 1);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const std::string path = Begin(mark, Kind::kAlias);
    // yaml-cpp registers an anchor when its container opens, so an alias inside that container
    // makes the loaded node contain itself: every walk over it would recurse without end
    for (const Frame& open : stack_)
      if (open.anchor == anchor && anchor != YAML::NullAnchor)
        Fail(mark, path,
             "an alias inside the node it refers to (its anchor is at line " +
                 std::to_string(open.line) + "): the node would contain itself");
    const auto it = sizes_.find(anchor);
    const long size = it == sizes_.end() ? 1 : it->second;
    nodes_ += size - 1;  // Begin counted one
    if (nodes_ > DocumentLimits::kMaxNodes)
      Fail(mark, path,
           "aliases expand to more than " + std::to_string(DocumentLimits::kMaxNodes) +
               " nodes (the limit; a scenario needs a few hundred)");
    Leaf(YAML::NullAnchor, 1);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    CheckQuoteClosed(mark);
    const std::string path = Begin(mark, Kind::kScalar, &value);
    (void)path;
    Leaf(anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    const std::string path = Begin(mark, Kind::kSequence);
    Push(Kind::kSequence, path, anchor, mark);
  }
  void OnSequenceEnd() override { End(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    const std::string path = Begin(mark, Kind::kMap);
    Push(Kind::kMap, path, anchor, mark);
  }
  void OnMapEnd() override { End(); }

 private:
  enum class Kind { kNone, kNull, kAlias, kScalar, kSequence, kMap };
  struct Frame {
    Kind kind;
    std::string path;
    YAML::anchor_t anchor;
    int line;                         // where the container began
    long first_node;                  // nodes_ when the container began
    bool want_key = true;             // a mapping: the next node is a key
    std::string key;                  // a mapping: the current key
    std::map<std::string, int> keys;  // a mapping: key -> line
    int index = 0;                    // a sequence: the next element
  };

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& path,
                         const std::string& what) const {
    throw ScenarioError(origin_, LineOf(mark), path, what);
  }

  // a node starts: as a key (checked: a plain scalar, not seen before in this mapping) or as a
  // value; returns the value's key path
  std::string Begin(const YAML::Mark& mark, Kind kind, const std::string* scalar = nullptr) {
    if (++nodes_ > DocumentLimits::kMaxNodes)
      Fail(mark, "", "more than " + std::to_string(DocumentLimits::kMaxNodes) + " nodes");
    if (stack_.empty()) {
      root_kind_ = kind;
      root_line_ = LineOf(mark);
      return "";
    }
    Frame& f = stack_.back();
    if (f.kind == Kind::kSequence) return f.path + "[" + std::to_string(f.index) + "]";
    if (!f.want_key) return Join(f.path, f.key);
    // a key
    if (kind != Kind::kScalar) {
      const char* what = kind == Kind::kMap        ? "a mapping"
                         : kind == Kind::kSequence ? "a list"
                         : kind == Kind::kAlias    ? "an alias"
                                                   : "empty";
      Fail(mark, f.path, std::string("a key must be a plain name, not ") + what);
    }
    const auto [it, fresh] = f.keys.emplace(*scalar, LineOf(mark));
    if (!fresh)
      Fail(mark, Join(f.path, *scalar),
           "duplicate key (also at line " + std::to_string(it->second) + ")");
    f.key = *scalar;
    return "";
  }

  void Push(Kind kind, const std::string& path, YAML::anchor_t anchor, const YAML::Mark& mark) {
    Frame f;
    f.kind = kind;
    f.path = path;
    f.anchor = anchor;
    f.line = LineOf(mark);
    f.first_node = nodes_;
    stack_.push_back(std::move(f));
  }

  // a scalar, null or alias ended
  void Leaf(YAML::anchor_t anchor, long size) {
    if (anchor != YAML::NullAnchor) sizes_[anchor] = size;
    Next();
  }

  // a container ended
  void End() {
    const Frame f = stack_.back();
    stack_.pop_back();
    if (f.anchor != YAML::NullAnchor) sizes_[f.anchor] = nodes_ - f.first_node + 1;
    Next();
  }

  // the parent moves on to its next key, value or element
  void Next() {
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (f.kind == Kind::kSequence) {
      ++f.index;
    } else {
      f.want_key = !f.want_key;
    }
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  // yaml-cpp reads an unclosed quote to the end of the input, swallowing every key after it
  void CheckQuoteClosed(const YAML::Mark& mark) const {
    const size_t start = static_cast<size_t>(mark.pos);
    if (mark.pos < 0 || start >= text_.size()) return;
    const char q = text_[start];
    if (q != '"' && q != '\'') return;
    for (size_t i = start + 1; i < text_.size(); ++i) {
      if (q == '"' && text_[i] == '\\') {
        ++i;
      } else if (text_[i] == q) {
        if (q == '\'' && i + 1 < text_.size() && text_[i + 1] == '\'') {
          ++i;  // '' inside single quotes
        } else {
          return;
        }
      }
    }
    Fail(mark, "",
         std::string("unterminated quote: the ") + q +
             " opened here is never closed (it would swallow the rest of the file)");
  }

  const std::string& text_;
  const std::string& origin_;
  int documents_ = 0;
  Kind root_kind_ = Kind::kNone;
  int root_line_ = 1;
  long nodes_ = 0;
  std::map<YAML::anchor_t, long> sizes_;  // expanded node count of each anchored node
  std::vector<Frame> stack_;
};

}  // namespace

YAML::Node ParseDocument(const std::string& text, const std::string& origin, bool need_mapping) {
  if (text.size() > DocumentLimits::kMaxBytes)
    throw ScenarioError(origin, 1, "",
                        "larger than " + std::to_string(DocumentLimits::kMaxBytes >> 20) +
                            " MiB (the limit for a scenario)");
  if (const size_t nul = text.find('\0'); nul != std::string::npos)
    throw ScenarioError(origin,
                        1 + static_cast<int>(std::count(text.begin(), text.begin() + nul, '\n')),
                        "", "contains a NUL byte (not a text file)");
  Checker check(text, origin);
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (parser.HandleNextDocument(check)) {
    }
  } catch (const YAML::DeepRecursion& e) {
    throw ScenarioError(origin, LineOf(e.mark), "",
                        "nested deeper than " + std::to_string(e.depth() - 1) + " levels");
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin, LineOf(e.mark), "", "malformed YAML: " + e.msg);
  }
  if (need_mapping && check.root_is_empty())
    throw ScenarioError(origin, 1, "", "empty (no keys): a scenario is a mapping of keys");
  if (need_mapping && !check.root_is_map())
    throw ScenarioError(origin, check.root_line(), "", "must be a mapping of keys");
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin, LineOf(e.mark), "", "malformed YAML: " + e.msg);
  }
}

}  // namespace inhand::scenario
