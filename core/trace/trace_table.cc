#include "core/trace/trace_table.h"

#include <charconv>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace inhand {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

TraceTable TraceTable::ReadCsv(const std::string& path, bool drop_cut_last_row) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open trace");
  TraceTable t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ":1: empty trace (no header)");
  t.names_ = SplitCsv(line);
  if (t.names_.empty() || t.names_[0] != "time")
    throw std::runtime_error(path + ":1: the first column must be 'time'");
  t.data_.resize(t.names_.size());
  size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    // getline stops at the end of the file without a newline only on a cut row
    if (drop_cut_last_row && in.eof()) {
      t.cut_last_row_ = true;
      break;
    }
    const auto cells = SplitCsv(line);
    if (cells.size() != t.names_.size())
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " +
                               std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(t.names_.size()));
    for (size_t c = 0; c < cells.size(); ++c) {
      double v = 0.0;
      const char* b = cells[c].data();
      const char* e = b + cells[c].size();
      auto [ptr, ec] = std::from_chars(b, e, v);
      if (ec != std::errc() || ptr != e) {
        if (cells[c] == "nan" || cells[c] == "-nan") {
          v = std::numeric_limits<double>::quiet_NaN();
        } else {
          throw std::runtime_error(path + ":" + std::to_string(lineno) + ": column '" +
                                   t.names_[c] + "': not a number: '" + cells[c] + "'");
        }
      }
      t.data_[c].push_back(v);
    }
    ++t.rows_;
  }
  return t;
}

std::optional<size_t> TraceTable::Find(const std::string& name) const {
  for (size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  return std::nullopt;
}

const std::vector<double>& TraceTable::Column(const std::string& name) const {
  auto i = Find(name);
  if (!i) throw std::out_of_range("trace has no column '" + name + "'");
  return data_[*i];
}

void TraceTable::AddColumn(std::string name, std::vector<double> values) {
  if (!names_.empty() && values.size() != rows_)
    throw std::invalid_argument("column '" + name + "' has a different length");
  rows_ = values.size();
  names_.push_back(std::move(name));
  data_.push_back(std::move(values));
}

}  // namespace inhand
