#include "core/trace/trace_diff.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace inhand {
namespace {

bool Matches(const std::string& pattern, const std::string& name) {
  if (pattern == "*") return true;
  if (!pattern.empty() && pattern.back() == '*')
    return name.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0;
  return pattern == name;
}

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

}  // namespace

std::vector<Tolerance> ParseTolerances(const std::string& text) {
  std::vector<Tolerance> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item.empty()) continue;
    const auto eq = item.rfind('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("tolerance must be column=abs, got '" + item + "'");
    Tolerance t{item.substr(0, eq), 0.0};
    try {
      size_t used = 0;
      t.abs = std::stod(item.substr(eq + 1), &used);
      if (used != item.size() - eq - 1) throw std::invalid_argument("");
    } catch (const std::exception&) {
      throw std::invalid_argument("tolerance for '" + t.pattern + "' is not a number: '" +
                                  item.substr(eq + 1) + "'");
    }
    if (!(t.abs >= 0)) throw std::invalid_argument("tolerance for '" + t.pattern + "' is < 0");
    out.push_back(t);
  }
  return out;
}

DiffReport DiffTraces(const TraceTable& actual, const TraceTable& golden,
                      const std::vector<Tolerance>& tolerances, double default_abs) {
  DiffReport r;
  for (const auto& name : golden.names())
    if (!actual.Has(name)) {
      r.equal = false;
      r.notes.push_back("column '" + name + "' is in the golden trace but missing");
    }
  for (const auto& name : actual.names())
    if (!golden.Has(name)) {
      r.equal = false;
      r.notes.push_back("column '" + name + "' is new (not in the golden trace)");
    }
  if (actual.rows() != golden.rows()) {
    r.equal = false;
    r.notes.push_back("row count differs: " + std::to_string(actual.rows()) + " vs golden " +
                      std::to_string(golden.rows()));
  }
  const size_t rows = std::min(actual.rows(), golden.rows());
  r.rows_compared = rows;
  size_t first_row = std::numeric_limits<size_t>::max();
  for (size_t gc = 0; gc < golden.cols(); ++gc) {
    const std::string& name = golden.names()[gc];
    const auto ac = actual.Find(name);
    if (!ac) continue;
    ++r.columns_compared;
    double tol = default_abs;
    for (const auto& t : tolerances)
      if (Matches(t.pattern, name)) tol = t.abs;
    const auto& a = actual.Column(*ac);
    const auto& g = golden.Column(gc);
    double worst = 0;
    size_t bad = 0;
    for (size_t i = 0; i < rows; ++i) {
      const bool both_nan = std::isnan(a[i]) && std::isnan(g[i]);
      const double err = both_nan ? 0.0 : std::abs(a[i] - g[i]);
      if (!(err <= tol)) {
        ++bad;
        worst = std::isnan(err) ? err : std::max(worst, err);
        if (i < first_row) {
          first_row = i;
          r.summary = "first divergence at t=" + Num(golden.time()[i]) + " s (row " +
                      std::to_string(i + 1) + "), column '" + name + "': " + Num(a[i]) +
                      " vs golden " + Num(g[i]) + " (|diff| " + Num(err) + " > tol " + Num(tol) +
                      ")";
        }
      }
    }
    if (bad) {
      r.equal = false;
      r.notes.push_back("column '" + name + "': " + std::to_string(bad) +
                        " rows out of tolerance " + Num(tol) + ", max |diff| " + Num(worst));
    }
  }
  if (r.equal) {
    r.summary = "traces match: " + std::to_string(r.columns_compared) + " columns, " +
                std::to_string(rows) + " rows";
  } else if (r.summary.empty()) {
    r.summary = r.notes.front();
  }
  return r;
}

}  // namespace inhand
