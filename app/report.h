// A sweep's summary, read from its finished run folders (DIR/cases/<case>/manifest.json and
// metrics.json), wherever the runs ran: summary.csv (one row per case, every metric any case
// wrote), summary.md (the headline metrics and aggregates per grid value: drop rate, mean and
// worst RMS) and report.html (self-contained: the table coloured by outcome, links to each
// case's figures and storyboard, aggregate plots drawn with render/plot.h and embedded as PNG).
// Nothing in the summary depends on where or when a case ran, so a sweep run by the local pool
// and one run by GNU parallel or Slurm give byte-identical summary.csv and summary.md.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/run_folder.h"  // WriteFileAtomically
#include "app/sweep.h"

namespace inhand::app {

// what one case's folder says
struct CaseResult {
  std::string status;   // manifest status (complete, failed, interrupted), unfinished or missing
  std::string outcome;  // metrics' outcome, else ok/dropped from `dropped`, else the status
  std::map<std::string, double> numbers;       // metrics.json flattened to dotted keys
  std::map<std::string, std::string> strings;  // its string values (e.g. state sequences)
  std::vector<std::string> key_order;          // metrics keys in file order
  double wall_seconds = 0;
  // storyboard.png, video.mp4 and figures/*.png, relative to the case folder
  std::vector<std::string> figures;
};

CaseResult ReadCaseResult(const std::string& case_dir);

// true when the case's manifest says complete (a resumed sweep skips it)
bool CaseComplete(const std::string& case_dir);

// writes summary.csv, summary.md, report.html and report/*.png into dir; returns the number of
// cases that are not complete
int WriteSweepSummary(const SweepPlan& plan, const std::string& dir);

}  // namespace inhand::app
