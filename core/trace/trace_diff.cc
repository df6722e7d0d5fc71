#include "core/trace/trace_diff.h"

#include <algorithm>
#include <cmath>
#include <functional>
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

namespace {

// where the actual trace is at one golden time: a row of its own, or between two rows
struct Sample {
  size_t row = 0;
  double weight = 0.0;  // 0: exactly `row`; else interpolate from row-1 (weight 0) to row (1)
  bool covered = false;
};

std::vector<Sample> AlignByTime(const std::vector<double>& actual,
                                const std::vector<double>& golden) {
  std::vector<Sample> out(golden.size());
  for (size_t i = 0; i < golden.size(); ++i) {
    const double t = golden[i];
    const double eps = 1e-9 * std::max(1.0, std::abs(t));
    const auto it = std::lower_bound(actual.begin(), actual.end(), t - eps);
    const size_t j = static_cast<size_t>(it - actual.begin());
    Sample& s = out[i];
    if (j < actual.size() && std::abs(actual[j] - t) <= eps) {
      s = {j, 0.0, true};
    } else if (j > 0 && j < actual.size()) {
      s = {j, (t - actual[j - 1]) / (actual[j] - actual[j - 1]), true};
    }
  }
  return out;
}

double ValueAt(const std::vector<double>& column, const Sample& s) {
  if (s.weight == 0.0) return column[s.row];
  return column[s.row - 1] + s.weight * (column[s.row] - column[s.row - 1]);
}

bool Ascending(const std::vector<double>& t) {
  return std::adjacent_find(t.begin(), t.end(), std::greater_equal<double>()) == t.end();
}

}  // namespace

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
  if (!Ascending(actual.time()) || !Ascending(golden.time()))
    throw std::invalid_argument("trace times must increase row by row to align two traces");

  // compare at the golden's times: a decimated golden meets the same instants of a full-rate
  // trace; instants between two rows of the trace are interpolated linearly
  const std::vector<Sample> at = AlignByTime(actual.time(), golden.time());
  size_t uncovered = 0;
  for (const auto& s : at) {
    uncovered += !s.covered;
    r.rows_interpolated += s.covered && s.weight != 0.0;
  }
  r.rows_compared = at.size() - uncovered;
  const auto span = [](const TraceTable& t) {
    return t.rows() ? "[" + Num(t.time().front()) + ", " + Num(t.time().back()) + "] s"
                    : std::string("no rows");
  };
  if (uncovered) {
    r.equal = false;
    r.notes.push_back(std::to_string(uncovered) +
                      " golden rows lie outside the trace's time span (trace " + span(actual) +
                      ", golden " + span(golden) + ")");
  } else if (golden.rows() && actual.rows()) {
    // the trace may run on past the golden's last row by less than one golden interval
    const auto& g = golden.time();
    const double interval = g.size() > 1 ? g[g.size() - 1] - g[g.size() - 2] : 0.0;
    const double eps = 1e-9 * std::max(1.0, std::abs(g.back()));
    if (actual.time().back() > g.back() + interval + eps ||
        actual.time().front() < g.front() - interval - eps) {
      r.equal = false;
      r.notes.push_back("the trace covers more time than the golden (trace " + span(actual) +
                        ", golden " + span(golden) + ")");
    }
  }

  size_t first_row = std::numeric_limits<size_t>::max();
  for (size_t gc = 0; gc < golden.cols(); ++gc) {
    const std::string& name = golden.names()[gc];
    const auto ac = actual.Find(name);
    if (!ac) continue;
    ++r.columns_compared;
    double tol = default_abs;
    bool named = false;
    for (const auto& t : tolerances)
      if (Matches(t.pattern, name)) {
        tol = t.abs;
        named = true;
      }
    r.columns_at_default += !named && gc != 0;
    const auto& a = actual.Column(*ac);
    const auto& g = golden.Column(gc);
    double worst = 0;
    size_t bad = 0;
    for (size_t i = 0; i < at.size(); ++i) {
      if (!at[i].covered) continue;
      const double ai = ValueAt(a, at[i]);
      const bool both_nan = std::isnan(ai) && std::isnan(g[i]);
      const double err = both_nan ? 0.0 : std::abs(ai - g[i]);
      if (!(err <= tol)) {
        ++bad;
        worst = std::isnan(err) ? err : std::max(worst, err);
        if (i < first_row) {
          first_row = i;
          r.summary = "first divergence at t=" + Num(golden.time()[i]) + " s (golden row " +
                      std::to_string(i + 1) + "), column '" + name + "': " + Num(ai) +
                      " vs golden " + Num(g[i]) + " (|diff| " + Num(err) + " > tol " + Num(tol) +
                      (named ? "" : ", the default") + ")";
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
    r.summary = "traces match: " + std::to_string(r.columns_compared) + " columns at " +
                std::to_string(r.rows_compared) + " golden times";
  } else if (r.summary.empty()) {
    r.summary = r.notes.front();
  }
  if (r.rows_interpolated)
    r.notes.push_back(std::to_string(r.rows_interpolated) +
                      " golden times fall between two trace rows: compared with the linear "
                      "interpolation");
  if (r.columns_at_default)
    r.notes.push_back(std::to_string(r.columns_at_default) +
                      " columns no --tol entry names were held to the default tolerance " +
                      Num(default_abs));
  return r;
}

}  // namespace inhand
