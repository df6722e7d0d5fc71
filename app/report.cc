#include "app/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/run_folder.h"
#include "core/common/markup.h"
#include "render/plot.h"

namespace inhand::app {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const char* const kWorstGrip = "fingers.worst.grip_force_rms_error_rel";

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void Flatten(const nlohmann::ordered_json& j, const std::string& prefix, CaseResult* r) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    const auto& v = it.value();
    if (v.is_object()) {
      Flatten(v, key, r);
      continue;
    }
    if (v.is_number() || v.is_boolean()) {
      r->numbers[key] = v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.get<double>();
    } else if (v.is_string()) {
      r->strings[key] = v.get<std::string>();
    } else {
      r->strings[key] = v.dump();
    }
    r->key_order.push_back(key);
  }
}

std::string Num(double v, const char* fmt) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string MdCell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string Html(const std::string& s) { return EscapeMarkup(s); }

// a column header that may wrap after its dots and underscores
std::string HtmlHeader(const std::string& s) {
  std::string out;
  for (char c : Html(s)) {
    out += c;
    if (c == '.' || c == '_') out += "<wbr>";
  }
  return out;
}

// a relative link, each path segment percent-encoded where needed
std::string Href(const std::string& rel) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : rel) {
    if (std::isalnum(c) || std::strchr("/._-~", c)) {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

std::string Base64(const std::string& data) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < data.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(data[i]) << 16) |
                       (static_cast<unsigned char>(data[i + 1]) << 8) |
                       static_cast<unsigned char>(data[i + 2]);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == data.size()) {
    const unsigned v = static_cast<unsigned char>(data[i]) << 16;
    out += {t[v >> 18], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == data.size()) {
    const unsigned v = (static_cast<unsigned char>(data[i]) << 16) |
                       (static_cast<unsigned char>(data[i + 1]) << 8);
    out += {t[v >> 18], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

// the value a label stands for on a plot axis: the number, or a list's first number
std::optional<double> LabelValue(const std::string& label) {
  std::string s = label;
  if (!s.empty() && s.front() == '[') s = s.substr(1);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end == s.c_str()) return std::nullopt;
  while (*end == ' ') ++end;
  if (*end != '\0' && *end != ',' && *end != ']') return std::nullopt;
  return v;
}

std::string Label(const SweepCase& c, const std::string& axis) {
  for (const auto& [a, l] : c.axes)
    if (a == axis) return l;
  return "";
}

// what a group of cases (one grid value) came to
struct Aggregate {
  std::string label;
  int cases = 0, complete = 0, ok = 0, dropped = 0, other = 0;
  double rms_sum = 0, rms_worst = kNaN;
  int rms_n = 0;
  double DropRate() const { return complete ? static_cast<double>(dropped) / complete : kNaN; }
  double NotOkRate() const {
    return complete ? static_cast<double>(complete - ok) / complete : kNaN;
  }
  double RmsMean() const { return rms_n ? rms_sum / rms_n : kNaN; }
};

std::vector<Aggregate> AggregateAxis(const SweepPlan& plan, const std::vector<CaseResult>& results,
                                     const std::string& axis) {
  std::vector<Aggregate> out;
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    const std::string label = Label(plan.cases[i], axis);
    if (label.empty()) continue;
    auto it =
        std::find_if(out.begin(), out.end(), [&](const Aggregate& g) { return g.label == label; });
    if (it == out.end()) {
      out.push_back({});
      out.back().label = label;
      it = out.end() - 1;
    }
    const CaseResult& r = results[i];
    ++it->cases;
    if (r.status != "complete") continue;
    ++it->complete;
    if (r.outcome == "ok")
      ++it->ok;
    else if (r.outcome == "dropped")
      ++it->dropped;
    else
      ++it->other;
    const auto m = r.numbers.find(plan.rms_metric);
    if (m != r.numbers.end() && std::isfinite(m->second)) {
      it->rms_sum += m->second;
      ++it->rms_n;
      it->rms_worst = std::isnan(it->rms_worst) ? m->second : std::max(it->rms_worst, m->second);
    }
  }
  // numeric grid values in ascending order, as a table over mass or noise reads
  const bool numeric = std::all_of(
      out.begin(), out.end(), [](const Aggregate& g) { return LabelValue(g.label).has_value(); });
  if (numeric)
    std::stable_sort(out.begin(), out.end(), [](const Aggregate& a, const Aggregate& b) {
      return *LabelValue(a.label) < *LabelValue(b.label);
    });
  return out;
}

// a series with "+" markers at its points (the figure module draws lines only)
void AddMarked(plot::Axes* ax, const std::string& label, const std::vector<double>& x,
               const std::vector<double>& y, plot::Color color, double dx, double dy) {
  ax->series.push_back({label, x, y, color, 1.5, false});
  plot::Series m{"", {}, {}, color, 1.5, false};
  for (size_t i = 0; i < x.size(); ++i) {
    if (std::isnan(y[i])) continue;
    m.x.insert(m.x.end(), {x[i] - dx, x[i] + dx, kNaN, x[i], x[i], kNaN});
    m.y.insert(m.y.end(), {y[i], y[i], kNaN, y[i] - dy, y[i] + dy, kNaN});
  }
  ax->series.push_back(m);
}

// outcome rates and RMS against one axis' values; returns the PNG path
std::string AxisFigure(const SweepPlan& plan, const std::string& axis,
                       const std::vector<Aggregate>& groups, const fs::path& out) {
  const bool numeric = std::all_of(groups.begin(), groups.end(), [](const Aggregate& g) {
    return LabelValue(g.label).has_value();
  });
  std::vector<double> x, drop, notok, mean, worst;
  for (size_t i = 0; i < groups.size(); ++i) {
    x.push_back(numeric ? *LabelValue(groups[i].label) : static_cast<double>(i));
    drop.push_back(groups[i].DropRate());
    notok.push_back(groups[i].NotOkRate());
    mean.push_back(groups[i].RmsMean());
    worst.push_back(groups[i].rms_worst);
  }
  double x0 = *std::min_element(x.begin(), x.end()), x1 = *std::max_element(x.begin(), x.end());
  const double xpad = x1 > x0 ? 0.08 * (x1 - x0) : std::max(std::abs(x0) * 0.1, 0.5);
  x0 -= xpad;
  x1 += xpad;
  double ymax = 0;
  for (double v : worst)
    if (std::isfinite(v)) ymax = std::max(ymax, v);
  ymax = ymax > 0 ? ymax * 1.5 : 1.0;  // headroom for the legend
  const std::string xlabel = numeric ? axis : axis + " (value index)";

  plot::Figure f;
  f.title = plan.name + ": outcome and " + plan.rms_metric + " vs " + axis;
  f.rows = 1;
  f.cols = 2;
  f.width = 820;
  f.height = 320;
  plot::Axes rates;
  rates.title = "outcome rate";
  rates.xlabel = xlabel;
  rates.ylabel = "fraction of complete cases";
  rates.xlim = {{x0, x1}};
  rates.ylim = {{-0.05, 1.45}};  // headroom for the legend
  const double dx = 0.015 * (x1 - x0);
  AddMarked(&rates, "not ok (any outcome)", x, notok, plot::PaletteColor(1), dx, 0.02);
  rates.series[rates.series.size() - 2].dashed = true;
  AddMarked(&rates, "dropped", x, drop, plot::PaletteColor(3), dx, 0.02);
  plot::Axes rms;
  rms.title = plan.rms_metric;
  rms.xlabel = xlabel;
  rms.ylabel = plan.rms_metric;
  rms.xlim = {{x0, x1}};
  rms.ylim = {{0.0, ymax}};
  AddMarked(&rms, "mean", x, mean, plot::PaletteColor(0), dx, 0.02 * ymax);
  AddMarked(&rms, "worst", x, worst, plot::PaletteColor(3), dx, 0.02 * ymax);
  const bool any_rms =
      std::any_of(mean.begin(), mean.end(), [](double v) { return std::isfinite(v); });
  f.axes = {rates};
  if (any_rms)
    f.axes.push_back(rms);
  else
    f.cols = 1, f.width = 420;
  const fs::path path = out / ("axis_" + [&] {
                          std::string s;
                          for (char c : axis)
                            s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                          return s;
                        }() + ".png");
  plot::WriteFigure(f, path.string(), plot::Format::kPng, 1.5);
  return path.string();
}

// the last two segments of a path (where the scenario sits in its tree), for display only
std::string ShortPath(const std::string& p) {
  const fs::path path(p);
  return (path.parent_path().filename() / path.filename()).string();
}

std::string CaseValue(const CaseResult& r, const std::string& key, const char* fmt) {
  if (const auto it = r.strings.find(key); it != r.strings.end()) return it->second;
  if (const auto it = r.numbers.find(key); it != r.numbers.end()) return Num(it->second, fmt);
  return "";
}

const char* OutcomeClass(const CaseResult& r) {
  if (r.status != "complete") return "incomplete";
  if (r.outcome == "ok") return "ok";
  if (r.outcome == "dropped") return "dropped";
  return "other";
}

}  // namespace

CaseResult ReadCaseResult(const std::string& case_dir) {
  CaseResult r;
  const fs::path dir(case_dir);
  r.status = "missing";
  try {
    if (fs::exists(dir / "manifest.json")) {
      const auto m = nlohmann::json::parse(ReadFile(dir / "manifest.json"));
      r.status = m.value("status", std::string("unknown"));
      r.wall_seconds = m.value("wall_seconds", 0.0);
    } else if (fs::exists(dir)) {
      r.status = "unfinished";  // started and never finished, or still running
    }
  } catch (const nlohmann::json::exception&) {
    r.status = "unreadable";
  }
  if (r.status == "complete") {
    try {
      Flatten(nlohmann::ordered_json::parse(ReadFile(dir / "metrics.json")), "", &r);
    } catch (const nlohmann::json::exception&) {
      r.status = "unreadable";
    }
  }
  // the worst finger's relative grip-force error: the robustness tables' headline
  double worst = kNaN;
  for (const char* f : {"T", "F", "M", "R"}) {
    const auto it = r.numbers.find(std::string("fingers.") + f + ".grip_force_rms_error_rel");
    if (it != r.numbers.end() && std::isfinite(it->second))
      worst = std::isnan(worst) ? it->second : std::max(worst, it->second);
  }
  if (!std::isnan(worst)) {
    r.numbers[kWorstGrip] = worst;
    r.key_order.push_back(kWorstGrip);
  }
  if (r.status != "complete")
    r.outcome = r.status;
  else if (r.strings.count("outcome.status"))  // metrics.json's outcome: {status, time_s, reason}
    r.outcome = r.strings["outcome.status"];
  else if (r.strings.count("outcome"))
    r.outcome = r.strings["outcome"];
  else
    r.outcome = r.numbers.count("dropped") && r.numbers["dropped"] > 0.5 ? "dropped" : "ok";
  // the storyboard (run folder or figures/) first, then the video, then the figures
  if (fs::exists(dir / "storyboard.png")) r.figures.push_back("storyboard.png");
  if (fs::exists(dir / "video.mp4")) r.figures.push_back("video.mp4");
  if (fs::is_directory(dir / "figures")) {
    const size_t first = r.figures.size();
    for (const auto& e : fs::directory_iterator(dir / "figures"))
      if (e.path().extension() == ".png")
        r.figures.push_back("figures/" + e.path().filename().string());
    std::sort(r.figures.begin() + first, r.figures.end(),
              [](const std::string& a, const std::string& b) {
                const bool sa = a.find("storyboard") != std::string::npos;
                const bool sb = b.find("storyboard") != std::string::npos;
                return sa != sb ? sa : a < b;
              });
  }
  return r;
}

bool CaseComplete(const std::string& case_dir) {
  return ReadCaseResult(case_dir).status == "complete";
}

int WriteSweepSummary(const SweepPlan& plan, const std::string& dir_text) {
  const fs::path dir(dir_text);
  std::vector<CaseResult> results;
  int unfinished = 0;
  for (const SweepCase& c : plan.cases) {
    results.push_back(ReadCaseResult((dir / "cases" / c.name).string()));
    if (results.back().status != "complete") ++unfinished;
  }
  // every metric key any case wrote, in first-seen order
  std::vector<std::string> keys;
  std::set<std::string> seen = {"outcome"};
  for (const CaseResult& r : results)
    for (const auto& k : r.key_order)
      if (seen.insert(k).second) keys.push_back(k);
  std::vector<std::string> headline;
  for (const auto& k : plan.metrics)
    if (seen.count(k)) headline.push_back(k);

  // summary.csv: every case, every metric
  {
    std::ostringstream csv;
    csv << "case";
    for (const auto& a : plan.axes) csv << "," << CsvField(a);
    csv << ",status,outcome";
    for (const auto& k : keys) csv << "," << CsvField(k);
    csv << "\n";
    for (size_t i = 0; i < plan.cases.size(); ++i) {
      csv << CsvField(plan.cases[i].name);
      for (const auto& a : plan.axes) csv << "," << CsvField(Label(plan.cases[i], a));
      csv << "," << results[i].status << "," << CsvField(results[i].outcome);
      for (const auto& k : keys) csv << "," << CsvField(CaseValue(results[i], k, "%.9g"));
      csv << "\n";
    }
    WriteFileAtomically((dir / "summary.csv").string(), csv.str());
  }

  // the axes worth aggregating: those with more than one value
  std::vector<std::pair<std::string, std::vector<Aggregate>>> aggregates;
  for (const auto& a : plan.axes) {
    auto groups = AggregateAxis(plan, results, a);
    if (groups.size() > 1) aggregates.emplace_back(a, std::move(groups));
  }
  auto aggregate_md = [&](const std::string& axis, const std::vector<Aggregate>& groups) {
    std::ostringstream md;
    md << "| " << MdCell(axis)
       << " | cases | ok | dropped | other | not complete | drop rate | mean "
       << MdCell(plan.rms_metric) << " | worst |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const Aggregate& g : groups)
      md << "| " << MdCell(g.label) << " | " << g.cases << " | " << g.ok << " | " << g.dropped
         << " | " << g.other << " | " << g.cases - g.complete << " | " << Num(g.DropRate(), "%.2f")
         << " | " << Num(g.RmsMean(), "%.4g") << " | " << Num(g.rms_worst, "%.4g") << " |\n";
    return md.str();
  };

  // summary.md: the headline table and the aggregates
  std::ostringstream md;
  md << "# " << plan.name << "\n\n"
     << "`" << ShortPath(plan.scenario) << "`, " << plan.cases.size() << " cases, "
     << plan.cases.size() - unfinished << " complete. Metrics from ground truth (each case's "
     << "metrics.json).\n\n";
  md << "| case |";
  for (const auto& a : plan.axes) md << " " << MdCell(a) << " |";
  md << " outcome |";
  for (const auto& k : headline) md << " " << MdCell(k) << " |";
  md << "\n|---|";
  for (size_t i = 0; i < plan.axes.size() + 1 + headline.size(); ++i) md << "---|";
  md << "\n";
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    md << "| " << MdCell(plan.cases[i].name) << " |";
    for (const auto& a : plan.axes) md << " " << MdCell(Label(plan.cases[i], a)) << " |";
    md << " " << results[i].outcome << " |";
    for (const auto& k : headline) md << " " << MdCell(CaseValue(results[i], k, "%.4g")) << " |";
    md << "\n";
  }
  for (const auto& [axis, groups] : aggregates)
    md << "\n## by " << axis << "\n\n" << aggregate_md(axis, groups);
  WriteFileAtomically((dir / "summary.md").string(), md.str());

  // report.html: the same, coloured, with the aggregate plots embedded and the runs linked
  fs::create_directories(dir / "report");
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
    << Html(plan.name) << " - inhand sweep</title>\n<style>\n"
    << "body{font-family:DejaVu Sans,sans-serif;margin:1.5em;color:#222}"
    << "table{border-collapse:collapse;margin:0.8em 0;font-size:13px}"
    << "th,td{border:1px solid #bbb;padding:3px 7px;text-align:right}"
    << "th{background:#eee;max-width:11em}td.l,th.l{text-align:left}td{white-space:nowrap}td.files{"
       "white-space:normal;min-width:18em}"
    << "tr.ok td{background:#dff5df}tr.dropped td{background:#f8d4d4}"
    << "tr.other td{background:#fbe8c8}tr.incomplete td{background:#ddd;color:#555}"
    << "img.plot{max-width:min(100%,900px);border:1px solid #ccc;margin:0.4em 0}"
    << ".legend span{padding:2px 8px;margin-right:6px;border:1px solid #bbb}"
    << "</style></head>\n<body>\n";
  h << "<h1>" << Html(plan.name) << "</h1>\n<p>Scenario <code>" << Html(plan.scenario)
    << "</code>, " << plan.cases.size() << " cases, " << plan.cases.size() - unfinished
    << " complete. Every metric comes from ground truth (each case's <code>metrics.json</code>). "
    << "Also: <a href=\"summary.csv\">summary.csv</a>, <a href=\"summary.md\">summary.md</a>.</p>\n"
    << "<p class=\"legend\"><span style=\"background:#dff5df\">ok</span>"
    << "<span style=\"background:#f8d4d4\">dropped</span>"
    << "<span style=\"background:#fbe8c8\">other outcome</span>"
    << "<span style=\"background:#ddd\">not complete</span></p>\n";
  for (const auto& [axis, groups] : aggregates) {
    h << "<h2>By " << Html(axis) << "</h2>\n";
    if (axis != "seed") {  // a plot over seeds says nothing the table does not
      const std::string png = AxisFigure(plan, axis, groups, dir / "report");
      h << "<img class=\"plot\" alt=\"outcome and RMS vs " << Html(axis)
        << "\" src=\"data:image/png;base64," << Base64(ReadFile(png)) << "\">\n";
    }
    h << "<table>"
      << "<tr><th class=\"l\">" << Html(axis) << "</th><th>cases</th><th>ok</th><th>dropped</th>"
      << "<th>other</th><th>not complete</th><th>drop rate</th><th>mean "
      << HtmlHeader(plan.rms_metric) << "</th><th>worst</th></tr>\n";
    for (const Aggregate& g : groups)
      h << "<tr><td class=\"l\">" << Html(g.label) << "</td><td>" << g.cases << "</td><td>" << g.ok
        << "</td><td>" << g.dropped << "</td><td>" << g.other << "</td><td>" << g.cases - g.complete
        << "</td><td>" << Num(g.DropRate(), "%.2f") << "</td><td>" << Num(g.RmsMean(), "%.4g")
        << "</td><td>" << Num(g.rms_worst, "%.4g") << "</td></tr>\n";
    h << "</table>\n";
  }
  h << "<h2>Cases</h2>\n<table id=\"cases\"><tr><th class=\"l\">case</th>";
  for (const auto& a : plan.axes) h << "<th>" << HtmlHeader(a) << "</th>";
  h << "<th class=\"l\">outcome</th>";
  for (const auto& k : headline) h << "<th>" << HtmlHeader(k) << "</th>";
  h << "<th class=\"l\">files</th></tr>\n";
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    const SweepCase& c = plan.cases[i];
    const CaseResult& r = results[i];
    const std::string base = "cases/" + c.name + "/";
    h << "<tr class=\"" << OutcomeClass(r) << "\"><td class=\"l\"><a href=\"" << Href(base) << "\">"
      << Html(c.name) << "</a></td>";
    for (const auto& a : plan.axes) h << "<td>" << Html(Label(c, a)) << "</td>";
    h << "<td class=\"l\">" << Html(r.outcome) << "</td>";
    for (const auto& k : headline) h << "<td>" << Html(CaseValue(r, k, "%.4g")) << "</td>";
    h << "<td class=\"l files\">";
    if (r.status == "complete")
      h << "<a href=\"" << Href(base + "metrics.json") << "\">metrics</a> ";
    for (const auto& f : r.figures)
      h << "<a href=\"" << Href(base + f) << "\">" << Html(fs::path(f).stem().string()) << "</a> ";
    h << "<a href=\"" << Href("logs/" + c.name + ".log") << "\">log</a></td></tr>\n";
  }
  h << "</table>\n"
    // a broken embedded plot shows up as a console error (the report test reads the console)
    << "<script>\nwindow.addEventListener('load',function(){var bad=0;"
    << "for(const i of document.images){if(!i.complete||i.naturalWidth===0){bad++;"
    << "console.error('image did not load: '+i.alt);}}"
    << "document.body.setAttribute('data-images','images='+document.images.length+' "
       "broken='+bad);});"
    << "\n</script>\n</body></html>\n";
  WriteFileAtomically((dir / "report.html").string(), h.str());
  return unfinished;
}

}  // namespace inhand::app
