// Compares two traces column by column within per-column absolute tolerances: the snapshot
// check behind `inhand diff` and the project's own snapshot tests. Rows are aligned by time,
// not by number: each golden row is compared with the trace at the golden's time (its own row
// there, or the linear interpolation between the two rows around it), so a golden decimated
// 25x checks a full-rate run. The two must span the same time (within one golden interval).
#pragma once

#include <string>
#include <vector>

#include "core/trace/trace_table.h"

namespace inhand {

struct Tolerance {
  std::string pattern;  // a column name, or a prefix ending in '*' ("finger/*" is not a glob:
                        // '*' only at the end), or "*" for every column
  double abs = 0.0;
};

// "col=1e-3,finger/T/*=0.05" -> tolerances; throws std::invalid_argument
std::vector<Tolerance> ParseTolerances(const std::string& text);

struct DiffReport {
  bool equal = true;
  // the first divergence, by row (time), then by column order
  std::string summary;             // one readable line
  std::vector<std::string> notes;  // missing columns, length mismatch, per-column max errors
  size_t columns_compared = 0;
  size_t rows_compared = 0;       // golden rows inside the trace's time span
  size_t rows_interpolated = 0;   // of those, the ones that fell between two trace rows
  size_t columns_at_default = 0;  // compared columns no tolerance pattern named (time aside)
};

// `actual` against `golden`; the last matching tolerance wins; unmatched columns use
// `default_abs`. Throws std::invalid_argument if a trace's times do not increase.
DiffReport DiffTraces(const TraceTable& actual, const TraceTable& golden,
                      const std::vector<Tolerance>& tolerances, double default_abs = 1e-9);

}  // namespace inhand
