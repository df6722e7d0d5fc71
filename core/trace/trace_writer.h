// Streams a trace to CSV as a run goes, in bounded memory: columns are declared once, then each
// row is filled and written. The file is written as `<name>.partial.csv` and only renamed to
// its final name by Finalize(), so a crashed or failed run never leaves a trace that looks
// complete. Every write is checked (a full disk throws, naming the file and the system's
// message), and only whole rows are handed to the file: a killed run's trace ends in complete
// rows, or in one cut row that lacks its newline (TraceTable::ReadCsv can drop it).
#pragma once

#include <string>
#include <vector>

#include "core/common/types.h"

namespace inhand {

class TraceWriter {
 public:
  // `final_path` must end in ".csv"; throws std::runtime_error if it cannot be created.
  // EndRow, Finalize and ClosePartial throw std::runtime_error("PATH: cannot write: ...").
  explicit TraceWriter(std::string final_path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // declares a column (before the first row) and returns its index; column 0 is "time"
  int Add(const std::string& name);
  // declares name/x, name/y, name/z and returns the first index
  int AddVec3(const std::string& name);
  int AddQuat(const std::string& name);  // name/w, x, y, z

  void Set(int column, double value) { row_[column] = value; }
  void SetVec3(int first, const Vec3& v);
  void SetQuat(int first, const Quat& q);
  // writes the current row (values persist into the next row until set again)
  void EndRow();
  // flush, close and rename to the final name; returns the final path
  std::string Finalize();
  // flush and close, keeping the partial name (an interrupted run); returns its path
  std::string ClosePartial();
  // the same after a failure: flushes what it can, never throws; returns the path the rows
  // are in (the final one if Finalize already ran)
  std::string Abandon() noexcept;

  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& row() const { return row_; }
  size_t rows_written() const { return rows_; }

 private:
  void WriteHeader();
  void Write(const std::string& text);
  void Close();

  std::string final_path_, partial_path_;
  int fd_ = -1;
  size_t bytes_ = 0;  // in the file: whole rows
  std::vector<std::string> names_;
  std::vector<double> row_;
  std::string buffer_;
  size_t rows_ = 0;
  bool header_written_ = false;
  bool finalized_ = false;
};

}  // namespace inhand
