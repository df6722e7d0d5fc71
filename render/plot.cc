#include "render/plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

namespace inhand::plot {
namespace {

constexpr const char* kFontFamily = "DejaVu Sans";
constexpr const char* kPdfCreateDate = "2000-01-01T00:00:00Z";
constexpr double kTitleHeight = 26.0;
constexpr double kMarginLeft = 62.0, kMarginRight = 14.0, kMarginTop = 24.0, kMarginBottom = 38.0;
constexpr double kFontSize = 10.0, kSmallFontSize = 8.5, kTitleFontSize = 12.0;

struct Rect {
  double x, y, w, h;
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool Empty() const { return lo > hi; }
};

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

// pads a range by 5% and widens a degenerate one so that ticks can be drawn
std::pair<double, double> PaddedRange(Range r, bool pad) {
  if (r.Empty()) return {0.0, 1.0};
  if (r.hi - r.lo < 1e-12) {
    const double w = std::max(1e-3, 0.1 * std::abs(r.lo));
    return {r.lo - w, r.hi + w};
  }
  const double p = pad ? 0.05 * (r.hi - r.lo) : 0.0;
  return {r.lo - p, r.hi + p};
}

std::string FormatTick(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  if (std::abs(v) < 0.5 * step * 1e-6) v = 0.0;  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

void SetColor(cairo_t* cr, const Color& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void SetFont(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// draws text with its anchor at (x, y); ax, ay in [0, 1] pick the anchor within the text box
void DrawText(cairo_t* cr, const std::string& text, double x, double y, double ax, double ay) {
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  cairo_font_extents_t fext;
  cairo_font_extents(cr, &fext);
  const double h = fext.ascent;
  cairo_move_to(cr, x - ax * ext.x_advance, y + (1.0 - ay) * h - 0.15 * h);
  cairo_show_text(cr, text.c_str());
}

double TextWidth(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  return ext.x_advance;
}

// keeps per pixel column the first, lowest, highest and last point, so that long traces
// draw the same as in full but with bounded output size
std::vector<std::pair<double, double>> Decimate(const std::vector<std::pair<double, double>>& pts,
                                                double px_per_x, double x0) {
  if (pts.size() < 2000) return pts;
  std::vector<std::pair<double, double>> out;
  size_t i = 0;
  while (i < pts.size()) {
    const long col = std::lround((pts[i].first - x0) * px_per_x);
    size_t j = i, lo = i, hi = i;
    while (j < pts.size() && std::lround((pts[j].first - x0) * px_per_x) == col) {
      if (pts[j].second < pts[lo].second) lo = j;
      if (pts[j].second > pts[hi].second) hi = j;
      ++j;
    }
    size_t keep[4] = {i, std::min(lo, hi), std::max(lo, hi), j - 1};
    for (int k = 0; k < 4; ++k)
      if (k == 0 || keep[k] != keep[k - 1]) out.push_back(pts[keep[k]]);
    i = j;
  }
  return out;
}

constexpr double kLegendRow = 12.0, kLegendSample = 18.0, kLegendPad = 5.0, kLegendGap = 8.0;

std::vector<const Series*> LegendEntries(const Axes& axes) {
  std::vector<const Series*> entries;
  if (!axes.legend) return entries;
  for (const Series& s : axes.series)
    if (!s.label.empty()) entries.push_back(&s);
  return entries;
}

// width of an axes' legend box (0 without one)
double LegendWidth(cairo_t* cr, const Axes& axes) {
  const auto entries = LegendEntries(axes);
  if (entries.empty()) return 0.0;
  SetFont(cr, kSmallFontSize);
  double w = 0;
  for (const Series* s : entries) w = std::max(w, TextWidth(cr, s->label));
  return kLegendPad + kLegendSample + 4 + w + kLegendPad;
}

// `legend_w`: room kept right of every plot area of the figure, so that legends sit outside
// the data and stacked axes keep one time axis
void DrawAxes(cairo_t* cr, const Axes& axes, const Rect& cell, double legend_w) {
  const double reserve = legend_w > 0 ? legend_w + kLegendGap : 0.0;
  const Rect plot{cell.x + kMarginLeft, cell.y + kMarginTop,
                  cell.w - kMarginLeft - kMarginRight - reserve,
                  cell.h - kMarginTop - kMarginBottom};
  if (plot.w <= 10 || plot.h <= 10) throw std::runtime_error("figure too small for its axes");

  // data ranges
  Range xr, yr;
  for (const Series& s : axes.series) {
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      xr.Add(s.x[i]);
      yr.Add(s.y[i]);
    }
  }
  const auto [x0, x1] = axes.xlim ? *axes.xlim : PaddedRange(xr, false);
  const auto [y0, y1] = axes.ylim ? *axes.ylim : PaddedRange(yr, true);
  auto px = [&](double x) { return plot.x + (x - x0) / (x1 - x0) * plot.w; };
  auto py = [&](double y) { return plot.y + plot.h - (y - y0) / (y1 - y0) * plot.h; };

  // grid and tick labels
  const std::vector<double> xt = NiceTicks(x0, x1, std::max(2, static_cast<int>(plot.w / 70)));
  const std::vector<double> yt = NiceTicks(y0, y1, std::max(2, static_cast<int>(plot.h / 30)));
  SetFont(cr, kSmallFontSize);
  cairo_set_line_width(cr, 0.5);
  for (double t : xt) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, px(t), plot.y);
    cairo_line_to(cr, px(t), plot.y + plot.h);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    DrawText(cr, FormatTick(t, xt.size() > 1 ? xt[1] - xt[0] : 1.0), px(t), plot.y + plot.h + 4,
             0.5, 0.0);
  }
  // a regular tick's label gives way to an extra level's label it would overlap (0 beside 0.1 N)
  const auto crowded = [&](double t) {
    return std::any_of(axes.extra_yticks.begin(), axes.extra_yticks.end(), [&](double e) {
      return e >= y0 && e <= y1 && std::abs(py(e) - py(t)) < 1.2 * kSmallFontSize;
    });
  };
  for (double t : yt) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, plot.x, py(t));
    cairo_line_to(cr, plot.x + plot.w, py(t));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (!crowded(t))
      DrawText(cr, FormatTick(t, yt.size() > 1 ? yt[1] - yt[0] : 1.0), plot.x - 4, py(t), 1.0, 0.5);
  }

  // extra levels: a dotted line and a label in the tick column
  for (double t : axes.extra_yticks) {
    if (t < y0 || t > y1) continue;
    const double dash[2] = {1.5, 2.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    cairo_move_to(cr, plot.x, py(t));
    cairo_line_to(cr, plot.x + plot.w, py(t));
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char label[32];
    std::snprintf(label, sizeof(label), "%g", t);
    DrawText(cr, label, plot.x - 4, py(t), 1.0, 0.5);
  }

  // shaded phases, labelled at the top
  cairo_save(cr);
  cairo_rectangle(cr, plot.x, plot.y, plot.w, plot.h);
  cairo_clip(cr);
  SetFont(cr, kSmallFontSize);
  for (const Phase& ph : axes.phases) {
    const double a = px(std::max(ph.x0, x0)), b = px(std::min(ph.x1, x1));
    if (b <= a) continue;
    SetColor(cr, ph.color, 0.22);
    cairo_rectangle(cr, a, plot.y, b - a, plot.h);
    cairo_fill(cr);
    if (!ph.label.empty() && TextWidth(cr, ph.label) < b - a + 2.0) {
      cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
      DrawText(cr, ph.label, 0.5 * (a + b), plot.y + 2.0, 0.5, 0.0);
    }
  }
  cairo_restore(cr);

  // series, clipped to the plot area
  cairo_save(cr);
  cairo_rectangle(cr, plot.x, plot.y, plot.w, plot.h);
  cairo_clip(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  for (const Series& s : axes.series) {
    SetColor(cr, s.color);
    cairo_set_line_width(cr, s.line_width);
    const double dash[2] = {5.0, 3.0};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0.0);
    std::vector<std::pair<double, double>> piece;
    auto flush = [&] {
      const auto pts = Decimate(piece, plot.w / (x1 - x0), x0);
      for (size_t i = 0; i < pts.size(); ++i) {
        if (i == 0)
          cairo_move_to(cr, px(pts[i].first), py(pts[i].second));
        else
          cairo_line_to(cr, px(pts[i].first), py(pts[i].second));
      }
      if (pts.size() == 1) cairo_line_to(cr, px(pts[0].first) + 0.5, py(pts[0].second));
      cairo_stroke(cr);
      piece.clear();
    };
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        piece.emplace_back(s.x[i], s.y[i]);
      else
        flush();
    }
    flush();
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_restore(cr);

  // frame
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, plot.x, plot.y, plot.w, plot.h);
  cairo_stroke(cr);

  // title and axis labels
  SetFont(cr, kFontSize, true);
  if (!axes.title.empty()) DrawText(cr, axes.title, plot.x + 0.5 * plot.w, cell.y + 4, 0.5, 0.0);
  SetFont(cr, kFontSize);
  if (!axes.xlabel.empty())
    DrawText(cr, axes.xlabel, plot.x + 0.5 * plot.w, plot.y + plot.h + 18, 0.5, 0.0);
  if (!axes.ylabel.empty()) {
    cairo_save(cr);
    cairo_translate(cr, cell.x + 12, plot.y + 0.5 * plot.h);
    cairo_rotate(cr, -M_PI / 2);
    DrawText(cr, axes.ylabel, 0, 0, 0.5, 0.5);
    cairo_restore(cr);
  }

  // legend box right of the plot area, at its top
  const std::vector<const Series*> entries = LegendEntries(axes);
  if (!entries.empty()) {
    SetFont(cr, kSmallFontSize);
    const double bw = LegendWidth(cr, axes);
    const double bh = kLegendPad + kLegendRow * entries.size() + kLegendPad - 2;
    const double bx = plot.x + plot.w + kLegendGap, by = plot.y;
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, bx, by, bw, bh);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
    cairo_set_line_width(cr, 0.5);
    cairo_stroke(cr);
    for (size_t i = 0; i < entries.size(); ++i) {
      const double yc = by + kLegendPad + kLegendRow * (i + 0.5) - 1;
      SetColor(cr, entries[i]->color);
      cairo_set_line_width(cr, entries[i]->line_width);
      const double dash[2] = {5.0, 3.0};
      cairo_set_dash(cr, dash, entries[i]->dashed ? 2 : 0, 0.0);
      cairo_move_to(cr, bx + kLegendPad, yc);
      cairo_line_to(cr, bx + kLegendPad + kLegendSample, yc);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0.0);
      cairo_set_source_rgb(cr, 0, 0, 0);
      DrawText(cr, entries[i]->label, bx + kLegendPad + kLegendSample + 4, yc, 0.0, 0.5);
    }
  }
}

void Draw(cairo_t* cr, const Figure& fig) {
  // font pinned, hinting off: same glyph advances in every backend
  cairo_font_options_t* fo = cairo_font_options_create();
  cairo_font_options_set_hint_style(fo, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_hint_metrics(fo, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_antialias(fo, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, fo);
  cairo_font_options_destroy(fo);

  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double top = 0.0;
  if (!fig.title.empty()) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    SetFont(cr, kTitleFontSize, true);
    DrawText(cr, fig.title, 0.5 * fig.width, 7.0, 0.5, 0.0);
    top = kTitleHeight;
  }
  const double cw = fig.width / fig.cols, ch = (fig.height - top) / fig.rows;
  double legend_w = 0.0;
  for (const Axes& a : fig.axes) legend_w = std::max(legend_w, LegendWidth(cr, a));
  for (size_t i = 0; i < fig.axes.size(); ++i) {
    const int r = static_cast<int>(i) / fig.cols, c = static_cast<int>(i) % fig.cols;
    DrawAxes(cr, fig.axes[i], Rect{c * cw, top + r * ch, cw, ch}, legend_w);
  }
}

cairo_status_t AppendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// cairo names SVG surfaces from a process-wide counter; number them per document instead
std::string RenumberSvgSurfaces(const std::string& svg) {
  static const std::string kKey = "surface";
  std::map<std::string, int> ids;
  std::string out;
  size_t pos = 0;
  for (;;) {
    const size_t at = svg.find(kKey, pos);
    if (at == std::string::npos) break;
    size_t end = at + kKey.size();
    while (end < svg.size() && std::isdigit(static_cast<unsigned char>(svg[end]))) ++end;
    out.append(svg, pos, at + kKey.size() - pos);
    if (end > at + kKey.size()) {
      const auto [it, added] = ids.emplace(svg.substr(at, end - at), ids.size() + 1);
      out += std::to_string(it->second);
    }
    pos = end;
  }
  out.append(svg, pos, std::string::npos);
  return out;
}

// a write error with the system's reason (a full disk says "No space left on device")
std::string SystemReason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : ""; }

void Check(cairo_status_t st, const std::string& path) {
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write figure: " + cairo_status_to_string(st) +
                             (st == CAIRO_STATUS_WRITE_ERROR ? SystemReason() : ""));
}

}  // namespace

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  // the step of 1, 2, 5 or 10 times mag that gives the tick count nearest the target
  double step = mag;
  for (double m : {2.0, 5.0, 10.0}) {
    if (std::abs((hi - lo) / (m * mag) - target) < std::abs((hi - lo) / step - target))
      step = m * mag;
  }
  std::vector<double> ticks;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0)
    ticks.push_back(k * step);
  return ticks;
}

Color PaletteColor(int index) {
  static const Color kPalette[] = {
      {0.122, 0.467, 0.706}, {0.839, 0.153, 0.157}, {0.173, 0.627, 0.173}, {1.000, 0.498, 0.055},
      {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294}, {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498}};
  return kPalette[index % 8];
}

void WriteFigure(const Figure& figure, const std::string& path, Format format, double png_scale) {
  if (figure.rows < 1 || figure.cols < 1 ||
      static_cast<int>(figure.axes.size()) > figure.rows * figure.cols)
    throw std::invalid_argument(path + ": figure has more axes than grid cells");
  SurfacePtr surface(nullptr, cairo_surface_destroy);
  std::string svg;
  switch (format) {
    case Format::kPng:
      surface.reset(cairo_image_surface_create(
          CAIRO_FORMAT_ARGB32, static_cast<int>(std::lround(figure.width * png_scale)),
          static_cast<int>(std::lround(figure.height * png_scale))));
      break;
    case Format::kSvg:
      surface.reset(
          cairo_svg_surface_create_for_stream(AppendToString, &svg, figure.width, figure.height));
      break;
    case Format::kPdf:
      surface.reset(cairo_pdf_surface_create(path.c_str(), figure.width, figure.height));
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, kPdfCreateDate);
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, figure.title.c_str());
      break;
  }
  Check(cairo_surface_status(surface.get()), path);
  {
    ContextPtr cr(cairo_create(surface.get()), cairo_destroy);
    if (format == Format::kPng) cairo_scale(cr.get(), png_scale, png_scale);
    Draw(cr.get(), figure);
    Check(cairo_status(cr.get()), path);
  }
  if (format == Format::kPng) Check(cairo_surface_write_to_png(surface.get(), path.c_str()), path);
  cairo_surface_finish(surface.get());
  Check(cairo_surface_status(surface.get()), path);
  if (format == Format::kSvg) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << RenumberSvgSurfaces(svg);
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write figure" + SystemReason());
  }
}

}  // namespace inhand::plot
