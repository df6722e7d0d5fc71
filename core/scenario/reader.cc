#include "core/scenario/reader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

namespace inhand::scenario {
namespace {

// 10 significant digits: a limit like 2147483647 reads as itself, not as 2.14748e+09
std::string FormatNumber(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// a value as it appears in a message: at most one line of it
std::string Shown(const YAML::Node& n) {
  std::string s = YAML::Dump(n);
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
}

}  // namespace

ScenarioError::ScenarioError(const std::string& file, int line, const std::string& path,
                             const std::string& message)
    // no line for a value from the command line ("--set k=v" names it) or for a node without
    // a place in a file (a mapping that a --set created)
    : std::runtime_error(
          file +
          (line > 0 && file.rfind("--set ", 0) != 0 ? ":" + std::to_string(line) : std::string()) +
          ": " + (path.empty() ? "" : path + ": ") + message),
      file_(file),
      line_(line),
      path_(path),
      message_(message) {}

bool Range::Contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? v <= lo : v < lo) return false;
  if (hi_open ? v >= hi : v > hi) return false;
  return true;
}

std::string Range::Describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + FormatNumber(hi);
  return "finite";
}

std::string Sources::FileOf(const std::string& path) const {
  std::string best = main_file;
  size_t best_len = 0;
  for (const auto& [p, f] : by_path) {
    const bool prefix = path.compare(0, p.size(), p) == 0 &&
                        (path.size() == p.size() || path[p.size()] == '.' || path[p.size()] == '[');
    if ((prefix || p.empty()) && p.size() >= best_len) {
      best = f;
      best_len = p.size();
    }
  }
  if (best_len > 0) return best;
  // a mapping that only a --set created ("--set video.enabled=1" makes "video")
  for (const auto& [p, f] : by_path) {
    if (p.size() > path.size() && p.compare(0, path.size(), path) == 0 &&
        (p[path.size()] == '.' || p[path.size()] == '['))
      return f;
  }
  return best;
}

Reader::Reader(YAML::Node node, std::string path, std::shared_ptr<const Sources> sources,
               std::nullptr_t)
    : node_(std::move(node)),
      path_(std::move(path)),
      sources_(std::move(sources)),
      read_(std::make_shared<std::set<std::string>>()) {
  if (!node_.IsNull() && !node_.IsMap()) Fail("must be a mapping");
}

std::string Reader::Join(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

int Reader::line() const { return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 1; }

void Reader::Fail(const std::string& message) const {
  throw ScenarioError(file(), line(), path_, message);
}

void Reader::FailAt(const std::string& key, const std::string& message) const {
  const YAML::Node& self = node_;
  const std::string p = Join(key);
  const bool present = self.IsMap() && self[key];
  throw ScenarioError(sources_->FileOf(p), present ? self[key].Mark().line + 1 : line(), p,
                      message);
}

void Reader::FailAtElement(const std::string& key, size_t i, const std::string& message) const {
  const YAML::Node& self = node_;
  const std::string p = Join(key) + "[" + std::to_string(i) + "]";
  const bool present = self.IsMap() && self[key] && self[key].IsSequence() && i < self[key].size();
  const int line = present && self[key][i].Mark().line >= 0 ? self[key][i].Mark().line + 1
                   : present                                ? self[key].Mark().line + 1
                                                            : this->line();
  throw ScenarioError(sources_->FileOf(p), line, p, message);
}

bool Reader::Has(const std::string& key) const {
  const YAML::Node& n = node_;  // const: operator[] must not insert the key
  return n.IsMap() && n[key] && !n[key].IsNull();
}

std::optional<YAML::Node> Reader::Get(const std::string& key) const {
  read_->insert(key);
  if (!Has(key)) return std::nullopt;
  const YAML::Node& n = node_;
  return n[key];
}

Reader Reader::Map(const std::string& key) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  if (!got) FailAt(key, "missing (a mapping is required)");
  if (!n.IsMap()) FailAt(key, "must be a mapping");
  return Reader(n, Join(key), sources_);
}

Reader Reader::MapOr(const std::string& key) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  if (got && !n.IsMap()) FailAt(key, "must be a mapping");
  return Reader(got ? n : YAML::Node(YAML::NodeType::Map), Join(key), sources_);
}

std::vector<Reader> Reader::MapList(const std::string& key) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  std::vector<Reader> out;
  if (!got) return out;
  if (!n.IsSequence()) FailAt(key, "must be a list of mappings");
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = Join(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap())
      throw ScenarioError(sources_->FileOf(p), n[i].Mark().line + 1, p, "must be a mapping");
    out.emplace_back(n[i], p, sources_);
  }
  return out;
}

// a scalar node as T; false (out untouched) for a non-scalar or an unconvertible one
template <typename T>
static bool ParseScalar(const YAML::Node& n, T* out) {
  if (!n.IsScalar()) return false;
  try {
    *out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

double Reader::Double(const std::string& key, double fallback, Range r) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  double v = fallback;
  if (got && !ParseScalar(n, &v)) FailAt(key, "must be a number, got '" + Shown(n) + "'");
  if (got && !r.Contains(v)) FailAt(key, "must be " + r.Describe() + ", got " + FormatNumber(v));
  return v;
}

double Reader::RequiredDouble(const std::string& key, Range r) const {
  if (!Has(key)) FailAt(key, "missing (a number is required)");
  return Double(key, 0.0, r);
}

int Reader::Int(const std::string& key, int fallback, Range r) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  int v = fallback;
  double whole = 0;  // a whole number past what an int holds is out of the range, not "no integer"
  if (got && !ParseScalar(n, &v) && ParseScalar(n, &whole) && std::isfinite(whole) &&
      whole == std::floor(whole)) {
    const Range held{std::max(r.lo, double{INT_MIN}), std::min(r.hi, double{INT_MAX}),
                     r.lo_open && r.lo >= INT_MIN, r.hi_open && r.hi <= INT_MAX};
    FailAt(key, "must be " + held.Describe() + ", got " + FormatNumber(whole));
  }
  if (got && !ParseScalar(n, &v)) FailAt(key, "must be an integer, got '" + Shown(n) + "'");
  if (got && !r.Contains(v)) FailAt(key, "must be " + r.Describe() + ", got " + std::to_string(v));
  return v;
}

bool Reader::Bool(const std::string& key, bool fallback) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  bool v = fallback;
  if (got && !ParseScalar(n, &v)) FailAt(key, "must be true or false, got '" + Shown(n) + "'");
  return v;
}

std::string Reader::String(const std::string& key, const std::string& fallback) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  std::string v = fallback;
  if (got) {
    if (!n.IsScalar()) FailAt(key, "must be a string");
    v = n.as<std::string>();
  }
  return v;
}

std::string Reader::RequiredString(const std::string& key) const {
  if (!Has(key)) FailAt(key, "missing (a string is required)");
  return String(key, "");
}

std::string Reader::Choice(const std::string& key, const std::string& fallback,
                           const std::vector<std::string>& allowed) const {
  const std::string v = String(key, fallback);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  FailAt(key, "must be one of {" + list + "}, got '" + v + "'");
}

std::vector<double> Reader::Doubles(const std::string& key, const std::vector<double>& fallback,
                                    Range r) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  std::vector<double> v = fallback;
  if (got) {
    if (!n.IsSequence()) FailAt(key, "must be a list of numbers");
    v.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      double x = 0;
      if (!ParseScalar(n[i], &x))
        FailAtElement(key, i, "must be a number, got '" + Shown(n[i]) + "'");
      if (!r.Contains(x))
        FailAtElement(key, i, "must be " + r.Describe() + ", got " + FormatNumber(x));
      v.push_back(x);
    }
  }
  return v;
}

Vec3 Reader::Vector3(const std::string& key, const Vec3& fallback, Range r) const {
  const auto v = Doubles(key, {fallback.x(), fallback.y(), fallback.z()}, r);
  if (v.size() != 3) FailAt(key, "must have 3 elements, got " + std::to_string(v.size()));
  return Vec3(v[0], v[1], v[2]);
}

std::vector<std::string> Reader::Strings(const std::string& key,
                                         const std::vector<std::string>& fallback) const {
  const auto got = Get(key);
  const YAML::Node n = got ? *got : YAML::Node();
  std::vector<std::string> v = fallback;
  if (got) {
    if (!n.IsSequence()) FailAt(key, "must be a list of strings");
    v.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) FailAtElement(key, i, "must be a string");
      v.push_back(n[i].as<std::string>());
    }
  }
  return v;
}

JointVector Reader::JointMap(const std::string& key, const JointVector& fallback) const {
  JointVector q = fallback;
  const Reader m = MapOr(key);
  for (Finger f : kAllFingers) {
    const std::string k(1, Letter(f));
    const auto d = fallback.segment<kJointsPerFinger>(Index(f) * kJointsPerFinger);
    const auto v = m.Doubles(k, {d[0], d[1], d[2], d[3]}, Range::Closed(-3.2, 3.2));
    if (v.size() != kJointsPerFinger) m.FailAt(k, "must have 4 joint angles");
    for (int j = 0; j < kJointsPerFinger; ++j) q[Index(f) * kJointsPerFinger + j] = v[j];
  }
  m.Finish();
  return q;
}

void Reader::Finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string& key = kv.first.Scalar();
    if (!read_->count(key)) {
      const std::string p = Join(key);
      throw ScenarioError(sources_->FileOf(p), kv.first.Mark().line + 1, p, "unknown key");
    }
  }
}

}  // namespace inhand::scenario
