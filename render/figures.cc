#include "render/figures.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <tuple>

#include "core/common/types.h"
#include "core/trace/columns.h"

namespace inhand {
namespace {

namespace tc = trace;
using tc::Name;

using plot::Axes;
using plot::Color;
using plot::Figure;
using plot::Phase;
using plot::Series;

constexpr double kRadToDeg = 180.0 / M_PI;
constexpr char kAxisName[3] = {'x', 'y', 'z'};
const Color kBlack{0.1, 0.1, 0.1};
const Color kGrey{0.55, 0.55, 0.55};
const Color kFeedbackBlue{0.15, 0.35, 0.9};  // the paper's Fig. 8b: noisy feedback
const Color kNominalRed{0.85, 0.1, 0.1};     // and nominal
const std::string kTimeLabel = "time [s]";

// a run of rows over which a code column holds one value
struct Run {
  double t0, t1;
  int value;
};

bool HasAll(const TraceTable& t, const std::vector<std::string>& names) {
  return std::all_of(names.begin(), names.end(), [&](const auto& n) { return t.Has(n); });
}

bool AllZero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0 || std::isnan(x); });
}

std::vector<double> Scaled(const std::vector<double>& v, double k) {
  std::vector<double> out(v.size());
  std::transform(v.begin(), v.end(), out.begin(), [k](double x) { return k * x; });
  return out;
}

std::vector<Run> Runs(const std::vector<double>& time, const std::vector<double>& code) {
  std::vector<Run> runs;
  for (size_t i = 0; i < code.size(); ++i) {
    const int v = static_cast<int>(std::lround(std::isnan(code[i]) ? 0.0 : code[i]));
    const double t_end = i + 1 < time.size() ? time[i + 1] : time[i];
    if (!runs.empty() && runs.back().value == v)
      runs.back().t1 = t_end;
    else
      runs.push_back({time[i], t_end, v});
  }
  return runs;
}

// shaded bands for the rows where `code` is non-zero; label(value) names each band
template <typename LabelFn>
std::vector<Phase> PhasesOf(const TraceTable& t, const std::string& column, LabelFn label) {
  std::vector<Phase> phases;
  for (const Run& r : Runs(t.time(), t.Column(column)))
    if (r.value != 0) phases.push_back({r.t0, r.t1, label(r.value), plot::PaletteColor(r.value)});
  return phases;
}

Series Line(const TraceTable& t, const std::string& column, std::string label, Color color,
            double scale = 1.0, bool dashed = false, double width = 1.5) {
  return Series{std::move(label), t.time(), Scaled(t.Column(column), scale), color, width, dashed};
}

// figures stacked in one column share the time axis: label only the bottom one
Figure Stacked(std::string title, std::vector<Axes> axes, double row_height) {
  for (size_t i = 0; i + 1 < axes.size(); ++i) axes[i].xlabel.clear();
  Figure f;
  f.title = std::move(title);
  f.rows = static_cast<int>(axes.size());
  f.cols = 1;
  f.height = 30.0 + row_height * f.rows;
  f.axes = std::move(axes);
  return f;
}

// a rotation-vector component plotted against a cumulative desired angle: the vector's angle
// lives in (-pi, pi], so turning past pi flips it to -pi. Steps larger than pi between rows are
// such flips and are taken out; `motion` (may be null) restarts the count where it changes.
std::vector<double> Unwrapped(const std::vector<double>& v, const std::vector<double>* motion) {
  std::vector<double> out(v.size());
  double offset = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0 && motion && (*motion)[i] != (*motion)[i - 1]) {
      offset = 0.0;
    } else if (i > 0) {
      const double step = v[i] - v[i - 1];
      if (step > M_PI) offset -= 2 * M_PI;
      if (step < -M_PI) offset += 2 * M_PI;
    }
    out[i] = v[i] + offset;
  }
  return out;
}

// the desired rotation summed over motions: des_rot restarts from 0 at each new motion_id
// (a gait's cycles), so each motion adds its last value; between motions it holds
std::vector<double> CumulativeDesired(const std::vector<double>& des,
                                      const std::vector<double>& active,
                                      const std::vector<double>& motion, int* motions) {
  std::vector<double> out(des.size());
  double offset = 0.0, last = 0.0, id = std::nan("");
  *motions = 0;
  for (size_t i = 0; i < des.size(); ++i) {
    if (active[i] > 0.5) {
      if (motion[i] != id) {
        offset += last;
        last = 0.0;
        id = motion[i];
        ++*motions;
      }
      last = des[i];
    }
    out[i] = offset + last;
  }
  return out;
}

std::string Fig8aRotation(const TraceTable& t, Figure* fig, const FigureOptions& o) {
  const std::string active_col = Name(tc::Col::kMotionActive);
  std::vector<std::string> need;
  for (int k = 0; k < 3; ++k) {
    need.push_back(Name(tc::Col::kRelRot, 0, k));
    need.push_back(Name(tc::Col::kDesRot, 0, k));
  }
  if (!HasAll(t, need))
    return "no " + tc::GroupName(tc::Col::kRelRot) + " or " + tc::GroupName(tc::Col::kDesRot) +
           " columns";
  if (t.Has(active_col) && AllZero(t.Column(active_col))) return "no object motion was ever active";
  // the axis that moved most, by the desired motion
  int axis = -1;
  double most = 0.0;
  for (int k = 0; k < 3; ++k) {
    for (double v : t.Column(Name(tc::Col::kDesRot, 0, k))) {
      if (std::abs(v) > most) {
        most = std::abs(v);
        axis = k;
      }
    }
  }
  if (axis < 0) return "the desired rotation is zero throughout";
  const char a = kAxisName[axis];
  const double unit = o.degrees ? kRadToDeg : 1.0;
  Axes ax;
  ax.xlabel = kTimeLabel;
  ax.ylabel = o.degrees ? "rotation [deg]" : "rotation [rad]";
  if (t.Has(active_col))
    ax.phases = PhasesOf(t, active_col, [](int) { return std::string("motion"); });
  for (Phase& ph : ax.phases) ph.color = kGrey;
  const std::string des = Name(tc::Col::kDesRot, 0, axis), cum = Name(tc::Col::kCumRot, 0, axis);
  const std::string motion_col = Name(tc::Col::kMotionId);
  const std::vector<double>* motion = t.Has(motion_col) ? &t.Column(motion_col) : nullptr;
  if (t.Has(cum) && motion && t.Has(active_col)) {
    // cumulative over every motion (a gait's cycles do not fall back to 0): the true rotation
    // integrated since the first motion began, against the summed desired rotation
    const auto& active = t.Column(active_col);
    int motions = 0;
    const std::vector<double> want = CumulativeDesired(t.Column(des), active, *motion, &motions);
    const auto first = std::find_if(active.begin(), active.end(), [](double v) { return v > 0.5; });
    const double base = t.Column(cum)[first - active.begin()];
    std::vector<double> actual = t.Column(cum);
    for (double& v : actual) v -= base;
    ax.title = std::string("cumulative rotation about the palm ") + a + " axis" +
               (motions > 1 ? ", " + std::to_string(motions) + " motions" : "");
    ax.series.push_back(Series{"desired", t.time(), Scaled(want, unit), kBlack, 1.5, true});
    ax.series.push_back(
        Series{"actual (true)", t.time(), Scaled(actual, unit), plot::PaletteColor(0), 1.5, false});
  } else {
    ax.title = std::string("rotation about the palm ") + a + " axis";
    ax.series.push_back(Line(t, des, "desired", kBlack, unit, true));
    ax.series.push_back(
        Series{"actual (true)", t.time(),
               Scaled(Unwrapped(t.Column(Name(tc::Col::kRelRot, 0, axis)), motion), unit),
               plot::PaletteColor(0), 1.5, false});
  }
  *fig = Stacked("Fig. 8a: object rotation", {ax}, 360.0);
  return "";
}

// the paper's colours: blue the noisy feedback, red the true (nominal) motion; the target
// position O' the controller steered to, dashed, where a motion was active
std::string Fig8bPosition(const TraceTable& t, Figure* fig, const FigureOptions&) {
  std::vector<Axes> axes;
  const std::string active_col = Name(tc::Col::kMotionActive);
  const std::vector<double>* active = t.Has(active_col) ? &t.Column(active_col) : nullptr;
  for (int k = 0; k < 3; ++k) {
    const std::string est = Name(tc::Col::kEstPos, 0, k);
    const std::string tru = Name(tc::Col::kObjPos, 0, k);
    const std::string tgt = Name(tc::Col::kTargetPos, 0, k);
    if (!t.Has(est) || !t.Has(tru))
      return "no " + tc::GroupName(tc::Col::kEstPos) + " or " + tc::GroupName(tc::Col::kObjPos) +
             " columns";
    Axes ax;
    ax.xlabel = kTimeLabel;
    ax.ylabel = std::string(1, kAxisName[k]) + " [mm]";
    ax.series.push_back(Line(t, est, "noisy feedback (vision)", kFeedbackBlue, 1e3, false, 0.8));
    ax.series.push_back(Line(t, tru, "true (nominal)", kNominalRed, 1e3));
    if (t.Has(tgt) && active) {
      std::vector<double> y = Scaled(t.Column(tgt), 1e3);
      for (size_t i = 0; i < y.size(); ++i)
        if ((*active)[i] < 0.5) y[i] = std::nan("");
      ax.series.push_back(Series{"target O'", t.time(), std::move(y), kBlack, 1.2, true});
    }
    ax.legend = axes.empty();
    axes.push_back(std::move(ax));
  }
  *fig = Stacked("Fig. 8b: object position, noisy feedback and true", std::move(axes), 170.0);
  return "";
}

std::string Fig9ExplorationForce(const TraceTable& t, Figure* fig, const FigureOptions&) {
  std::vector<Axes> axes;
  const int explore = static_cast<int>(FingerRole::kExplore);
  for (int i = 0; i < kNumFingers; ++i) {
    const char f = kFingerLetter[i];
    const std::string role = Name(tc::Col::kRole, i), force = Name(tc::Col::kForce, i),
                      force_true = Name(tc::Col::kForceTrue, i),
                      force_des = Name(tc::Col::kForceDes, i);
    if (!t.Has(role)) continue;
    const auto& r = t.Column(role);
    if (std::none_of(r.begin(), r.end(), [&](double v) { return std::lround(v) == explore; }))
      continue;
    if (!HasAll(t, {force_true, force, force_des}))
      return std::string("finger ") + f + " explores but has no force columns";
    Axes ax;
    ax.title = std::string("finger ") + f;
    ax.xlabel = kTimeLabel;
    ax.ylabel = "normal force [N]";
    // shade where this finger explores
    for (const Run& run : Runs(t.time(), r))
      if (run.value == explore)
        ax.phases.push_back({run.t0, run.t1, "explore", plot::PaletteColor(explore)});
    ax.extra_yticks = {kExploreForceTick};
    ax.series.push_back(Line(t, force, "sensed", kGrey, 1.0, false, 0.8));
    ax.series.push_back(Line(t, force_true, "true", plot::PaletteColor(0)));
    ax.series.push_back(Line(t, force_des, "desired", kBlack, 1.0, true));
    axes.push_back(std::move(ax));
  }
  if (axes.empty()) return "no finger ever had the explore role";
  *fig = Stacked("Fig. 9: contact force of the exploring finger", std::move(axes), 220.0);
  return "";
}

std::string Fig10RoleSwitching(const TraceTable& t, Figure* fig, const FigureOptions&) {
  const std::string state = Name(tc::Col::kState);
  if (!t.Has(state)) return "no " + state + " column";
  if (AllZero(t.Column(state))) return "the regrasp planner never ran (" + state + " = 0)";
  const std::vector<Phase> phases =
      PhasesOf(t, state, [](int v) { return "S" + std::to_string(v); });
  std::vector<Axes> axes;
  for (int i = 0; i < kNumFingers; ++i) {
    const char f = kFingerLetter[i];
    const std::string force_true = Name(tc::Col::kForceTrue, i),
                      force_des = Name(tc::Col::kForceDes, i);
    if (!HasAll(t, {force_true, force_des})) return std::string("no force columns for finger ") + f;
    Axes ax;
    ax.title = std::string("finger ") + f;
    ax.xlabel = kTimeLabel;
    ax.ylabel = "force [N]";
    ax.extra_yticks = {kExploreForceTick};  // the explore level must be readable
    ax.phases = phases;
    ax.series.push_back(Line(t, force_true, "true", plot::PaletteColor(0)));
    ax.series.push_back(Line(t, force_des, "desired", kBlack, 1.0, true));
    ax.legend = axes.empty();
    axes.push_back(std::move(ax));
  }
  // rows tall enough for ticks every 0.5 N beside the 0.1 N level
  *fig = Stacked("Fig. 10: role switching, regrasp states S1..S5 shaded", std::move(axes), 190.0);
  return "";
}

std::string ContactForces(const TraceTable& t, Figure* fig, const FigureOptions&) {
  Axes ax;
  ax.xlabel = kTimeLabel;
  ax.ylabel = "true normal force [N]";
  for (int i = 0; i < kNumFingers; ++i) {
    const std::string c = Name(tc::Col::kForceTrue, i), d = Name(tc::Col::kForceDes, i);
    if (t.Has(c))
      ax.series.push_back(Line(t, c, std::string(1, kFingerLetter[i]), plot::PaletteColor(i)));
    if (t.Has(d))
      ax.series.push_back(Line(t, d, std::string(1, kFingerLetter[i]) + " desired",
                               plot::PaletteColor(i), 1.0, true, 1.2));
  }
  if (ax.series.empty()) return "no " + tc::GroupName(tc::Col::kForceTrue) + " columns";
  ax.ylabel = "normal force [N]: true solid, desired dashed";
  ax.extra_yticks = {kExploreForceTick};
  *fig = Stacked("Contact forces (ground truth against desired)", {ax}, 360.0);
  return "";
}

// the rotation in rad like Fig. 8a and the scenarios (degrees as FigureOptions::degrees asks)
std::string ObjectPose(const TraceTable& t, Figure* fig, const FigureOptions& o) {
  std::vector<Axes> axes;
  for (const auto& [group, ylabel, scale] :
       {std::tuple{tc::Col::kObjPos, "position [mm]", 1e3},
        o.degrees ? std::tuple{tc::Col::kCumRot, "cumulative rotation [deg]", kRadToDeg}
                  : std::tuple{tc::Col::kCumRot, "cumulative rotation [rad]", 1.0}}) {
    Axes ax;
    ax.xlabel = kTimeLabel;
    ax.ylabel = ylabel;
    for (int k = 0; k < 3; ++k) {
      const std::string c = Name(group, 0, k);
      if (t.Has(c))
        ax.series.push_back(Line(t, c, std::string(1, kAxisName[k]), plot::PaletteColor(k), scale));
    }
    if (!ax.series.empty()) axes.push_back(std::move(ax));
  }
  if (axes.empty() || !t.Has(Name(tc::Col::kObjPos)))
    return "no " + tc::GroupName(tc::Col::kObjPos) + " columns";
  *fig = Stacked("Object pose (ground truth)", std::move(axes), 200.0);
  return "";
}

}  // namespace

using Builder = std::string (*)(const TraceTable&, Figure*,
                                const FigureOptions&);  // "" or why skipped

FigureSet BuildPaperFigures(const TraceTable& trace, const FigureOptions& options) {
  static const std::pair<const char*, Builder> kBuilders[] = {
      {"fig8a_rotation", Fig8aRotation},
      {"fig8b_position", Fig8bPosition},
      {"fig9_exploration_force", Fig9ExplorationForce},
      {"fig10_role_switching", Fig10RoleSwitching},
      {"contact_forces", ContactForces},
      {"object_pose", ObjectPose},
  };
  FigureSet set;
  for (const auto& [name, build] : kBuilders) {
    Figure fig;
    const std::string why = trace.rows() == 0 ? "the trace is empty" : build(trace, &fig, options);
    if (!why.empty()) {
      set.skipped.push_back({name, why});
      continue;
    }
    if (!options.title_suffix.empty()) fig.title += " — " + options.title_suffix;
    set.figures.push_back({name, std::move(fig)});
  }
  return set;
}

std::vector<std::string> WriteFigureSet(const FigureSet& set, const std::string& out_dir,
                                        const FigureOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create directory: " + ec.message());
  std::vector<std::string> written;
  for (const NamedFigure& nf : set.figures) {
    const std::string stem = (std::filesystem::path(out_dir) / nf.name).string();
    for (const auto& [on, ext, format] : {std::tuple{options.png, ".png", plot::Format::kPng},
                                          std::tuple{options.svg, ".svg", plot::Format::kSvg},
                                          std::tuple{options.pdf, ".pdf", plot::Format::kPdf}}) {
      if (!on) continue;
      plot::WriteFigure(nf.figure, stem + ext, format, options.png_scale);
      written.push_back(stem + ext);
    }
  }
  return written;
}

std::vector<std::string> WritePaperFigures(const TraceTable& trace, const std::string& out_dir,
                                           const FigureOptions& options) {
  return WriteFigureSet(BuildPaperFigures(trace, options), out_dir, options);
}

}  // namespace inhand
