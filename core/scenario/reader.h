// Typed, validating access to one YAML mapping of a scenario file. Every error names the file,
// the line and the key path ("scenarios/x.yaml:12: object.mass: must be in (0, 10], got -1"),
// and a mapping read through a Reader rejects keys nobody asked for (Finish()).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/common/types.h"

namespace inhand::scenario {

// a scenario problem at a known place: what() is "file:line: key.path: message"
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, int line, const std::string& path,
                const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key_path() const { return path_; }
  const std::string& message() const { return message_; }  // the "what" alone

 private:
  std::string file_;
  int line_;
  std::string path_;
  std::string message_;
};

// closed or open bounds for numeric values; an infinite bound is no bound (values are finite)
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  static Range Positive() { return {0.0, kInf, true, false}; }
  static Range NonNegative() { return {0.0, kInf, false, false}; }
  static Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
  bool Contains(double v) const;
  std::string Describe() const;
};

// where each key path came from (the main file, an included file, or a --set override)
struct Sources {
  std::string main_file;
  std::map<std::string, std::string> by_path;  // key path -> file, longest prefix wins
  std::string FileOf(const std::string& path) const;
};

class Reader {
 public:
  // (the last argument is always null: reads have no side effects; the resolved scenario is
  // written from the structs, core/scenario/archive.h)
  Reader(YAML::Node node, std::string path, std::shared_ptr<const Sources> sources,
         std::nullptr_t = nullptr);

  bool Has(const std::string& key) const;
  // child mapping (must be a mapping); Finish() on it is the caller's job
  Reader Map(const std::string& key) const;
  // child mapping if present, else an empty mapping
  Reader MapOr(const std::string& key) const;
  // a sequence of mappings
  std::vector<Reader> MapList(const std::string& key) const;

  double Double(const std::string& key, double fallback, Range r = {}) const;
  double RequiredDouble(const std::string& key, Range r = {}) const;
  int Int(const std::string& key, int fallback, Range r = {}) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::string RequiredString(const std::string& key) const;
  // one of `allowed`
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;
  Vec3 Vector3(const std::string& key, const Vec3& fallback, Range r = {}) const;
  std::vector<double> Doubles(const std::string& key, const std::vector<double>& fallback,
                              Range r = {}) const;
  std::vector<std::string> Strings(const std::string& key,
                                   const std::vector<std::string>& fallback) const;
  // a mapping {T: [4 angles], F: ..., M: ..., R: ...} [rad]; absent fingers keep `fallback`
  JointVector JointMap(const std::string& key, const JointVector& fallback) const;

  // error at this mapping or at one of its keys
  [[noreturn]] void Fail(const std::string& message) const;
  [[noreturn]] void FailAt(const std::string& key, const std::string& message) const;
  // error at element i of the list under `key` (key path "key[i]", the element's line)
  [[noreturn]] void FailAtElement(const std::string& key, size_t i,
                                  const std::string& message) const;

  // throws on the first key of this mapping that no accessor read
  void Finish() const;

  const std::string& path() const { return path_; }
  std::string file() const { return sources_->FileOf(path_); }
  int line() const;
  const YAML::Node& node() const { return node_; }

 private:
  std::optional<YAML::Node> Get(const std::string& key) const;  // marks the key read
  std::string Join(const std::string& key) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const Sources> sources_;
  std::shared_ptr<std::set<std::string>> read_;
};

}  // namespace inhand::scenario
