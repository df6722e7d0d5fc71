// One visitor per scenario struct, after Drake's Serialize(Archive*): a struct's visitor names
// each field once, `a.Visit("key", &field, range)`, and that one line serves both directions.
//   reading (Archive over a Reader): the key's value, checked against the range, replaces the
//     field; an absent key keeps the field's value, so the struct's initialiser is the only
//     default; errors say "file:line: key.path: what"; Finish() refuses keys no visitor named
//   writing (Archive over a YAML node): the field's value is written under the key, which is
//     how scenario.resolved.yaml is made: from the structs, complete, in the visitors' order
// Checks that relate several fields go in the visitor too, after the fields, under reading().
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/types.h"
#include "core/scenario/reader.h"

namespace inhand::scenario {

class Archive {
 public:
  explicit Archive(const Reader& in) : in_(in) {}
  explicit Archive(YAML::Node out) : out_(std::move(out)) {}

  bool reading() const { return in_.has_value(); }
  const Reader& in() const;  // reading only
  // reading: the key is present (and not null); writing: true
  bool Has(const std::string& key) const { return !reading() || in_->Has(key); }

  void Visit(const std::string& key, double* v, Range r = {});
  void Visit(const std::string& key, int* v, Range r = {});
  void Visit(const std::string& key, bool* v);
  void Visit(const std::string& key, std::string* v);
  void Visit(const std::string& key, Vec3* v, Range r = {});
  // a per-axis value written as a scalar (the same on every palm axis) or as [x, y, z]
  void VisitPerAxis(const std::string& key, Vec3* v, Range r = {});
  void Visit(const std::string& key, std::vector<std::string>* v);
  // a mapping {T: [4 angles], F: ..., M: ..., R: ...} [rad]; absent fingers keep their values
  void Visit(const std::string& key, JointVector* v);
  // one of `allowed`
  void Choice(const std::string& key, std::string* v, const std::vector<std::string>& allowed);
  // a value written by name: `names` pairs each name with its value
  template <typename E>
  void Enum(const std::string& key, E* v, const std::vector<std::pair<std::string, E>>& names);

  // reading: the key must be there (`what`: "a number", ...); writing: nothing
  void Require(const std::string& key, const std::string& what) const;

  // a child mapping, visited by f(Archive&); absent when reading: every field keeps its value.
  // `required`: reading fails without it.
  template <typename F>
  void Map(const std::string& key, F&& f, bool required = false);
  // a list of mappings, each visited by f(Archive&, T*) on a value-initialised T. Reading: a
  // present key replaces the list, an absent one keeps it. Writing: an empty list is left out.
  template <typename T, typename F>
  void List(const std::string& key, std::vector<T>* v, F&& f);

  // reading: error at the mapping or at one of its keys; writing: a logic error (the values
  // being written were checked when they were read)
  [[noreturn]] void Fail(const std::string& message) const;
  [[noreturn]] void FailAt(const std::string& key, const std::string& message) const;
  // reading: the first key that no visitor named is an error
  void Finish() const;

 private:
  // a scalar: `read` gets it from the reader, or it is written as it is
  template <typename T, typename Read>
  void Scalar(const std::string& key, T* v, Read&& read) {
    if (reading()) {
      *v = read(*in_);
    } else {
      out_[key] = *v;
    }
  }

  std::optional<Reader> in_;
  YAML::Node out_;
};

template <typename E>
void Archive::Enum(const std::string& key, E* v,
                   const std::vector<std::pair<std::string, E>>& names) {
  std::string name;
  std::vector<std::string> allowed;
  for (const auto& [n, e] : names) {
    allowed.push_back(n);
    if (e == *v && name.empty()) name = n;
  }
  Choice(key, &name, allowed);
  for (const auto& [n, e] : names)
    if (n == name) *v = e;
}

template <typename F>
void Archive::Map(const std::string& key, F&& f, bool required) {
  if (reading()) {
    Archive child(required ? in_->Map(key) : in_->MapOr(key));
    f(child);
    child.Finish();
    return;
  }
  YAML::Node node(YAML::NodeType::Map);
  Archive child(node);
  f(child);
  out_[key] = node;
}

template <typename T, typename F>
void Archive::List(const std::string& key, std::vector<T>* v, F&& f) {
  if (reading()) {
    if (!in_->Has(key)) {
      in_->MapList(key);  // marks the key read; null is an empty list
      return;
    }
    v->clear();
    for (const Reader& r : in_->MapList(key)) {
      Archive child(r);
      T item{};
      f(child, &item);
      child.Finish();
      v->push_back(std::move(item));
    }
    return;
  }
  if (v->empty()) return;
  YAML::Node list(YAML::NodeType::Sequence);
  for (T& item : *v) {
    YAML::Node node(YAML::NodeType::Map);
    Archive child(node);
    f(child, &item);
    list.push_back(node);
  }
  out_[key] = list;
}

}  // namespace inhand::scenario
