#include "core/scenario/archive.h"

#include <stdexcept>

namespace inhand::scenario {
namespace {

// a short list of numbers in one line ([x, y, z]) in the resolved file
YAML::Node FlowList(const double* v, int n) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < n; ++i) list.push_back(v[i]);
  return list;
}

}  // namespace

const Reader& Archive::in() const {
  if (!in_) throw std::logic_error("scenario archive: reading access while writing");
  return *in_;
}

void Archive::Visit(const std::string& key, double* v, Range r) {
  Scalar(key, v, [&](const Reader& in) { return in.Double(key, *v, r); });
}

void Archive::Visit(const std::string& key, int* v, Range r) {
  Scalar(key, v, [&](const Reader& in) { return in.Int(key, *v, r); });
}

void Archive::Visit(const std::string& key, bool* v) {
  Scalar(key, v, [&](const Reader& in) { return in.Bool(key, *v); });
}

void Archive::Visit(const std::string& key, std::string* v) {
  Scalar(key, v, [&](const Reader& in) { return in.String(key, *v); });
}

void Archive::Visit(const std::string& key, Vec3* v, Range r) {
  if (reading()) {
    *v = in_->Vector3(key, *v, r);
  } else {
    out_[key] = FlowList(v->data(), 3);
  }
}

void Archive::VisitPerAxis(const std::string& key, Vec3* v, Range r) {
  const bool list =
      reading() ? Has(key) && in_->node()[key].IsSequence() : !(v->array() == v->x()).all();
  if (list) {
    Visit(key, v, r);
    return;
  }
  double s = v->x();
  Visit(key, &s, r);
  *v = Vec3::Constant(s);
}

void Archive::Visit(const std::string& key, std::vector<std::string>* v) {
  if (reading()) {
    *v = in_->Strings(key, *v);
    return;
  }
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (const auto& s : *v) list.push_back(s);
  out_[key] = list;
}

void Archive::Visit(const std::string& key, JointVector* v) {
  if (reading()) {
    *v = in_->JointMap(key, *v);
    return;
  }
  YAML::Node fingers(YAML::NodeType::Map);
  for (Finger f : kAllFingers)
    fingers[std::string(1, Letter(f))] =
        FlowList(v->data() + Index(f) * kJointsPerFinger, kJointsPerFinger);
  out_[key] = fingers;
}

void Archive::Choice(const std::string& key, std::string* v,
                     const std::vector<std::string>& allowed) {
  Scalar(key, v, [&](const Reader& in) { return in.Choice(key, *v, allowed); });
}

void Archive::Require(const std::string& key, const std::string& what) const {
  if (reading() && !in_->Has(key)) in_->FailAt(key, "missing (" + what + " is required)");
}

void Archive::Fail(const std::string& message) const { in().Fail(message); }

void Archive::FailAt(const std::string& key, const std::string& message) const {
  in().FailAt(key, message);
}

void Archive::Finish() const {
  if (reading()) in_->Finish();
}

}  // namespace inhand::scenario
