// A trace read back into memory: named columns of doubles, time first. Used by `inhand diff`,
// the snapshot tests, the figures and `inhand render` (replay). Plain C++, no simulator.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace inhand {

class TraceTable {
 public:
  // reads a trace.csv; throws std::runtime_error("path:line: what") on malformed input.
  // With `drop_cut_last_row` (the trace of a run that did not finish), a last line without its
  // newline is a row cut by the end of the run: it is dropped, not read (cut_last_row()).
  static TraceTable ReadCsv(const std::string& path, bool drop_cut_last_row = false);

  const std::vector<std::string>& names() const { return names_; }
  size_t rows() const { return rows_; }
  size_t cols() const { return names_.size(); }
  // index of a column, or nullopt
  std::optional<size_t> Find(const std::string& name) const;
  bool Has(const std::string& name) const { return Find(name).has_value(); }
  // column by name; throws std::out_of_range naming the column if absent
  const std::vector<double>& Column(const std::string& name) const;
  const std::vector<double>& Column(size_t index) const { return data_[index]; }
  const std::vector<double>& time() const { return data_.at(0); }
  bool cut_last_row() const { return cut_last_row_; }

  // building in memory (tests, synthetic traces)
  void AddColumn(std::string name, std::vector<double> values);

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> data_;
  size_t rows_ = 0;
  bool cut_last_row_ = false;
};

}  // namespace inhand
