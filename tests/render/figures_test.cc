#include "render/figures.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "render/plot.h"

namespace inhand {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(testing::TempDir()) / ("inhand_figures_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// pixels within `tol` of a colour, in an ARGB32 PNG
int CountPixels(const std::string& png, plot::Color c, int tol = 24) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS) << png;
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int r = std::lround(255 * c.r), g = std::lround(255 * c.g), b = std::lround(255 * c.b);
  int n = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const uint32_t px = *reinterpret_cast<const uint32_t*>(data + y * stride + 4 * x);
      const int pr = (px >> 16) & 0xff, pg = (px >> 8) & 0xff, pb = px & 0xff;
      if (std::abs(pr - r) <= tol && std::abs(pg - g) <= tol && std::abs(pb - b) <= tol) ++n;
    }
  }
  cairo_surface_destroy(s);
  return n;
}

// a 10 s trace at 100 Hz with every column the figures read, each doing something
TraceTable SyntheticTrace() {
  const int n = 1001;
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = 0.01 * i;
  auto make = [&](auto fn) {
    std::vector<double> v(n);
    for (int i = 0; i < n; ++i) v[i] = fn(t[i], i);
    return v;
  };
  TraceTable tr;
  tr.AddColumn("time", t);
  const auto active = [](double s) { return s >= 2.0 && s < 8.0; };
  tr.AddColumn("task/motion_active", make([&](double s, int) { return active(s) ? 1.0 : 0.0; }));
  for (const char* a : {"x", "y", "z"}) {
    const double amp = std::string(a) == "z" ? 0.5 : 0.02;
    tr.AddColumn(std::string("task/des_rot/") + a,
                 make([&](double s, int) { return active(s) ? amp * (s - 2.0) / 6.0 : 0.0; }));
    tr.AddColumn(std::string("obj/true/rel_rot/") + a, make([&](double s, int) {
                   return active(s) ? 0.95 * amp * (s - 2.0) / 6.0 : 0.0;
                 }));
    tr.AddColumn(std::string("obj/true/cum_rot/") + a,
                 make([&](double s, int) { return amp * std::max(0.0, s - 2.0) / 6.0; }));
    tr.AddColumn(std::string("obj/true/pos/") + a,
                 make([&](double s, int) { return 0.05 + 0.002 * std::sin(s); }));
    tr.AddColumn(std::string("obj/est/pos/") + a, make([&](double s, int i) {
                   return 0.05 + 0.002 * std::sin(s) + 0.0005 * std::sin(37.0 * i);
                 }));
  }
  tr.AddColumn("task/state", make([](double s, int) {
                 return s >= 3.0 && s < 8.0 ? 1.0 + std::floor(s - 3.0) : 0.0;
               }));
  for (char f : {'T', 'F', 'M', 'R'}) {
    const std::string p = std::string("finger/") + f + "/";
    const bool explorer = f == 'F';
    tr.AddColumn(p + "role",
                 make([&](double s, int) { return explorer && s >= 4.0 && s < 6.0 ? 2.0 : 1.0; }));
    tr.AddColumn(p + "force_des", make([](double s, int) { return s > 1.0 ? 1.5 : 0.0; }));
    tr.AddColumn(p + "force_true",
                 make([](double s, int) { return s > 1.0 ? 1.5 + 0.2 * std::sin(3 * s) : 0.0; }));
    tr.AddColumn(p + "force", make([](double s, int i) {
                   return s > 1.0 ? 1.5 + 0.2 * std::sin(3 * s) + 0.05 * std::sin(11.0 * i) : 0.0;
                 }));
  }
  return tr;
}

// a copy of a trace with one column replaced
TraceTable WithColumn(const TraceTable& in, const std::string& name, double value) {
  TraceTable out;
  for (size_t c = 0; c < in.cols(); ++c) {
    if (in.names()[c] == name)
      out.AddColumn(name, std::vector<double>(in.rows(), value));
    else
      out.AddColumn(in.names()[c], in.Column(c));
  }
  return out;
}

// the synthetic trace with a target position (the object's, offset by 1 mm) while moving
TraceTable WithTarget(const TraceTable& in) {
  TraceTable out;
  for (size_t c = 0; c < in.cols(); ++c) out.AddColumn(in.names()[c], in.Column(c));
  for (const char* a : {"x", "y", "z"}) {
    std::vector<double> v = in.Column(std::string("obj/true/pos/") + a);
    for (double& x : v) x += 0.001;
    out.AddColumn(std::string("obj/target/pos/") + a, v);
  }
  return out;
}

std::vector<std::string> Names(const FigureSet& set) {
  std::vector<std::string> names;
  for (const auto& f : set.figures) names.push_back(f.name);
  return names;
}

TEST(NiceTicks, StepsOfOneTwoFive) {
  EXPECT_EQ(plot::NiceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto t = plot::NiceTicks(-0.33, 0.71, 5);
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t[1] - t[0], 0.2, 1e-12);
  EXPECT_GE(t.front(), -0.33);
  EXPECT_LE(t.back(), 0.71);
}

TEST(Figures, SyntheticTraceGivesEveryFigure) {
  const FigureSet set = BuildPaperFigures(SyntheticTrace());
  EXPECT_EQ(Names(set),
            (std::vector<std::string>{"fig8a_rotation", "fig8b_position", "fig9_exploration_force",
                                      "fig10_role_switching", "contact_forces", "object_pose"}));
  EXPECT_TRUE(set.skipped.empty());
  // fig8a plots the axis that moved most (z), fig10 has one axes per finger with S1..S5 shaded
  EXPECT_NE(set.figures[0].figure.axes[0].title.find("z axis"), std::string::npos);
  const auto& fig10 = set.figures[3].figure;
  ASSERT_EQ(fig10.axes.size(), 4u);
  std::vector<std::string> labels;
  for (const auto& ph : fig10.axes[2].phases) labels.push_back(ph.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"S1", "S2", "S3", "S4", "S5"}));
  // fig9 shows only the finger that explored
  ASSERT_EQ(set.figures[2].figure.axes.size(), 1u);
  EXPECT_EQ(set.figures[2].figure.axes[0].title, "finger F");
}

// large-scale rotation: the true rotation vector flips from +pi to -pi as the object turns past
// half a revolution; the plotted actual rotation follows the cumulative desired one instead
TEST(Figures, Fig8aUnwrapsTheActualRotationPastHalfATurn) {
  const int n = 701;
  std::vector<double> t(n), des(n), rel(n), zero(n, 0.0), one(n, 1.0);
  for (int i = 0; i < n; ++i) {
    t[i] = 0.01 * i;
    des[i] = 0.01 * i;                          // 0 .. 7 rad about x
    rel[i] = std::remainder(des[i], 2 * M_PI);  // what a rotation vector holds
  }
  TraceTable tr;
  tr.AddColumn("time", t);
  tr.AddColumn("task/motion_active", one);
  tr.AddColumn("task/motion_id", one);
  for (const char* a : {"x", "y", "z"}) {
    const bool x = std::string(a) == "x";
    tr.AddColumn(std::string("task/des_rot/") + a, x ? des : zero);
    tr.AddColumn(std::string("obj/true/rel_rot/") + a, x ? rel : zero);
  }
  const FigureSet set = BuildPaperFigures(tr);
  ASSERT_FALSE(set.figures.empty());
  ASSERT_EQ(set.figures[0].name, "fig8a_rotation");
  const auto& series = set.figures[0].figure.axes[0].series;
  ASSERT_EQ(series.size(), 2u);
  const std::vector<double>& actual = series[1].y;
  for (int i = 0; i < n; ++i) ASSERT_NEAR(actual[i], des[i], 1e-6) << i;  // rad, the paper's unit
  // degrees on request
  const FigureSet deg = BuildPaperFigures(tr, {.title_suffix = {}, .degrees = true});
  EXPECT_NEAR(deg.figures[0].figure.axes[0].series[1].y.back(), des.back() * 180.0 / M_PI, 1e-6);
  EXPECT_NE(deg.figures[0].figure.axes[0].ylabel.find("deg"), std::string::npos);
}

// a gait: ten motions, each commanding 0 -> 0.7 rad about x from its own start; des_rot and
// rel_rot restart at every motion, the integrated cum_rot does not. Fig. 8a shows the
// cumulative angle rising to 7 rad, never falling back at the end of a motion.
TraceTable GaitTrace() {
  const int cycles = 10, per = 300;  // 3 s a cycle at 100 Hz: 2 s turning, 1 s regrasp
  TraceTable tr;
  std::vector<double> t, active, id, des, rel, cum, zero;
  for (int c = 0; c < cycles; ++c)
    for (int k = 0; k < per; ++k) {
      const double s = 0.01 * k, turning = std::min(1.0, s / 2.0);
      t.push_back(3.0 * c + s);
      active.push_back(s < 2.5 ? 1.0 : 0.0);
      id.push_back(c + 1);
      des.push_back(s < 2.5 ? 0.7 * turning : 0.0);
      rel.push_back(s < 2.5 ? 0.69 * turning : 0.0);
      cum.push_back(0.69 * (c + turning));
      zero.push_back(0.0);
    }
  tr.AddColumn("time", t);
  tr.AddColumn("task/motion_active", active);
  tr.AddColumn("task/motion_id", id);
  for (const char* a : {"x", "y", "z"}) {
    const bool x = std::string(a) == "x";
    tr.AddColumn(std::string("task/des_rot/") + a, x ? des : zero);
    tr.AddColumn(std::string("obj/true/rel_rot/") + a, x ? rel : zero);
    tr.AddColumn(std::string("obj/true/cum_rot/") + a, x ? cum : zero);
  }
  return tr;
}

// both curves rise monotonically (within `slack`) and end at `end` (within `tol`)
void ExpectRisesTo(const std::vector<double>& y, double end, double tol, double slack) {
  ASSERT_FALSE(y.empty());
  double top = y.front();
  for (size_t i = 0; i < y.size(); ++i) {
    ASSERT_GE(y[i], top - slack) << "falls back at row " << i;
    top = std::max(top, y[i]);
  }
  EXPECT_NEAR(y.back(), end, tol);
}

TEST(Figures, Fig8aOfAGaitIsTheCumulativeRotation) {
  const FigureSet set = BuildPaperFigures(GaitTrace());
  ASSERT_EQ(set.figures[0].name, "fig8a_rotation");
  const auto& ax = set.figures[0].figure.axes[0];
  ASSERT_EQ(ax.series.size(), 2u);
  EXPECT_NE(ax.title.find("cumulative rotation about the palm x axis, 10 motions"),
            std::string::npos)
      << ax.title;
  ExpectRisesTo(ax.series[0].y, 7.0, 1e-9, 1e-12);  // desired: 10 x 0.7 rad
  ExpectRisesTo(ax.series[1].y, 6.9, 1e-9, 1e-12);  // actual (true)
  EXPECT_TRUE(ax.series[0].dashed);
}

// pixels of a series colour in a figure drawn with and without that series: the difference
// is what the series drew
int SeriesPixels(const FigureSet& set, const std::string& figure, const std::string& label,
                 const std::string& dir) {
  for (const auto& nf : set.figures) {
    if (nf.name != figure) continue;
    plot::Figure without = nf.figure;
    plot::Color color{};
    bool found = false;
    for (auto& ax : without.axes)
      for (auto it = ax.series.begin(); it != ax.series.end(); ++it)
        if (it->label == label) {
          color = it->color;
          found = true;
          ax.series.erase(it);
          break;
        }
    EXPECT_TRUE(found) << figure << " has no series '" << label << "'";
    const std::string a = dir + "/with.png", b = dir + "/without.png";
    plot::WriteFigure(nf.figure, a, plot::Format::kPng, 2.0);
    plot::WriteFigure(without, b, plot::Format::kPng, 2.0);
    // a wide tolerance: a thin antialiased line on a pixel boundary has few exact-colour pixels
    return CountPixels(a, color, 80) - CountPixels(b, color, 80);
  }
  ADD_FAILURE() << "no figure " << figure;
  return 0;
}

// the desired series are drawn where the paper draws them, dashed, and show in the PNG
TEST(Figures, DesiredSeriesAreDrawn) {
  const fs::path dir = TempDir("desired");
  // distinct desired levels per finger, clear of the true 1.5 +- 0.2 N (equal ones would
  // draw over each other)
  TraceTable tr = SyntheticTrace();
  const double level[4] = {0.3, 0.8, 2.2, 2.8};
  for (int i = 0; i < 4; ++i)
    tr = WithColumn(tr, std::string("finger/") + "TFMR"[i] + "/force_des", level[i]);
  const FigureSet set = BuildPaperFigures(tr);
  for (const char* f : {"T desired", "F desired", "M desired", "R desired"})
    EXPECT_GT(SeriesPixels(set, "contact_forces", f, dir.string()), 400) << f;
  EXPECT_GT(SeriesPixels(set, "fig10_role_switching", "desired", dir.string()), 400);
  EXPECT_GT(SeriesPixels(set, "fig9_exploration_force", "desired", dir.string()), 400);
  EXPECT_GT(SeriesPixels(set, "fig8a_rotation", "desired", dir.string()), 400);
  // Fig. 8b: the paper's colours (blue noisy feedback, red nominal) and the target position
  const FigureSet set8b = BuildPaperFigures(WithTarget(SyntheticTrace()));
  EXPECT_GT(SeriesPixels(set8b, "fig8b_position", "noisy feedback (vision)", dir.string()), 400);
  EXPECT_GT(SeriesPixels(set8b, "fig8b_position", "true (nominal)", dir.string()), 400);
  EXPECT_GT(SeriesPixels(set8b, "fig8b_position", "target O'", dir.string()), 200);
  for (const auto& nf : set8b.figures) {
    if (nf.name != "fig8b_position") continue;
    const auto& s = nf.figure.axes[0].series;
    EXPECT_GT(s[0].color.b, s[0].color.r) << "noisy feedback is blue";
    EXPECT_GT(s[1].color.r, s[1].color.b) << "nominal is red";
  }
}

TEST(Figures, ForceAxesShowTheExploreLevelAndTitlesNameTheScenario) {
  const FigureSet set = BuildPaperFigures(SyntheticTrace(), {.title_suffix = "demo"});
  for (const auto& nf : set.figures) {
    EXPECT_NE(nf.figure.title.find(" — demo"), std::string::npos) << nf.figure.title;
    if (nf.name == "fig10_role_switching" || nf.name == "fig9_exploration_force") {
      for (const auto& ax : nf.figure.axes) {
        EXPECT_EQ(ax.extra_yticks, std::vector<double>{kExploreForceTick}) << nf.name;
      }
    }
  }
}

// legends sit right of the data: an axes with a legend leaves its plot area's right edge
// free, so a series reaching the right end is not covered
TEST(Figures, LegendIsOutsideThePlotArea) {
  const fs::path dir = TempDir("legend");
  plot::Figure fig;
  fig.axes.resize(1);
  const plot::Color red = plot::PaletteColor(1);
  // a thick horizontal line at the top of the data, where an inside legend would sit
  fig.axes[0].series.push_back({"a long legend label", {0.0, 10.0}, {1.0, 1.0}, red, 6.0, false});
  fig.axes[0].series.push_back({"", {0.0, 10.0}, {0.0, 0.0}, red, 1.0, false});
  fig.axes[0].ylim = std::pair{0.0, 1.0};
  const std::string with = (dir / "with.png").string(), without = (dir / "without.png").string();
  plot::WriteFigure(fig, with, plot::Format::kPng, 1.0);
  fig.axes[0].legend = false;
  plot::WriteFigure(fig, without, plot::Format::kPng, 1.0);
  // the legend shrinks the plot area (fewer line pixels) but covers none of the line: the
  // thick line's pixels scale with the plot width only
  const int a = CountPixels(with, red, 30), b = CountPixels(without, red, 30);
  EXPECT_GT(a, 0.6 * b);
  EXPECT_LT(a, b);
}

TEST(Figures, SkipsWhatTheTraceDoesNotSupport) {
  TraceTable tr = WithColumn(SyntheticTrace(), "task/motion_active", 0.0);
  tr = WithColumn(tr, "task/state", 0.0);
  tr = WithColumn(tr, "finger/F/role", 1.0);
  const FigureSet set = BuildPaperFigures(tr);
  EXPECT_EQ(Names(set),
            (std::vector<std::string>{"fig8b_position", "contact_forces", "object_pose"}));
  ASSERT_EQ(set.skipped.size(), 3u);
  EXPECT_EQ(set.skipped[0].name, "fig8a_rotation");
  EXPECT_NE(set.skipped[0].reason.find("motion"), std::string::npos);

  // a trace with time only draws nothing
  TraceTable bare;
  bare.AddColumn("time", {0.0, 0.1});
  EXPECT_TRUE(BuildPaperFigures(bare).figures.empty());
}

TEST(Figures, WritesPngSvgPdf) {
  const fs::path dir = TempDir("all");
  const auto written = WritePaperFigures(SyntheticTrace(), dir.string(), {});
  EXPECT_EQ(written.size(), 18u);
  for (const auto& p : written) EXPECT_GT(fs::file_size(p), 500u) << p;
  const std::string pdf = ReadFile((dir / "fig10_role_switching.pdf").string());
  EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
  EXPECT_NE(pdf.find("20000101000000"), std::string::npos) << "fixed creation date";
  EXPECT_NE(pdf.find("DejaVuSans"), std::string::npos) << "pinned font embedded";
  EXPECT_EQ(ReadFile((dir / "object_pose.svg").string()).substr(0, 5), "<?xml");
}

TEST(Figures, SvgAndPdfAreByteIdentical) {
  const TraceTable tr = SyntheticTrace();
  const fs::path a = TempDir("a"), b = TempDir("b");
  WritePaperFigures(tr, a.string(), {});
  WritePaperFigures(tr, b.string(), {});
  for (const char* name : {"fig8a_rotation.svg", "fig10_role_switching.svg", "object_pose.pdf",
                           "contact_forces.png"}) {
    const std::string x = ReadFile((a / name).string()), y = ReadFile((b / name).string());
    EXPECT_FALSE(x.empty());
    EXPECT_TRUE(x == y) << name << " differs between two writes";
  }
}

TEST(Figures, PlottedLineIsInThePng) {
  const fs::path dir = TempDir("line");
  plot::Figure fig;
  fig.axes.resize(1);
  fig.axes[0].xlabel = "time [s]";
  const plot::Color blue = plot::PaletteColor(0);
  const std::string empty_png = (dir / "empty.png").string();
  plot::WriteFigure(fig, empty_png, plot::Format::kPng, 1.0);
  EXPECT_EQ(CountPixels(empty_png, blue), 0);

  fig.axes[0].series.push_back({"ramp", {0.0, 1.0, 2.0}, {0.0, 1.0, 0.5}, blue, 2.0, false});
  const std::string png = (dir / "line.png").string();
  plot::WriteFigure(fig, png, plot::Format::kPng, 1.0);
  // two segments spanning the ~560 pt wide plot, 2 px thick
  EXPECT_GT(CountPixels(png, blue), 900);

  // in the paper figure, the blue "true" force of every finger shows
  WritePaperFigures(
      SyntheticTrace(), dir.string(),
      {.png = true, .svg = false, .pdf = false, .png_scale = 2.0, .title_suffix = {}});
  EXPECT_GT(CountPixels((dir / "fig10_role_switching.png").string(), blue), 4000);
}

TEST(Figures, RejectsMoreAxesThanCells) {
  plot::Figure fig;
  fig.axes.resize(2);
  EXPECT_THROW(plot::WriteFigure(fig, "/tmp/x.png", plot::Format::kPng), std::invalid_argument);
}

TEST(Figures, ReportsUnwritablePath) {
  plot::Figure fig;
  fig.axes.resize(1);
  EXPECT_THROW(plot::WriteFigure(fig, "/nonexistent/dir/x.svg", plot::Format::kSvg),
               std::runtime_error);
}

}  // namespace
}  // namespace inhand
