#include "render/storyboard.h"

#include <cairo.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace inhand {
namespace {

constexpr double kPad = 8.0, kTitleHeight = 30.0, kLineHeight = 15.0;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

std::vector<StoryboardTile> ThinTiles(std::vector<StoryboardTile> tiles, size_t max_tiles) {
  if (tiles.size() <= max_tiles || max_tiles < 2) return tiles;
  std::vector<StoryboardTile> out;
  for (size_t k = 0; k < max_tiles; ++k)
    out.push_back(std::move(tiles[std::lround(k * (tiles.size() - 1.0) / (max_tiles - 1.0))]));
  return out;
}

void WriteStoryboard(const std::vector<StoryboardTile>& tiles, const std::string& title,
                     const std::string& path, int columns) {
  if (tiles.empty()) throw std::invalid_argument(path + ": a storyboard needs at least one tile");
  int tw = 0, th = 0;
  size_t lines = 1;
  for (const auto& t : tiles) {
    tw = std::max(tw, t.width);
    th = std::max(th, t.height);
    lines = std::max(lines, Lines(t.caption).size());
  }
  const int cols = std::min<int>(columns, tiles.size());
  const int rows = (static_cast<int>(tiles.size()) + cols - 1) / cols;
  const double cell_w = tw + kPad, cell_h = th + kPad + lines * kLineHeight + 4;
  const int width = static_cast<int>(std::ceil(kPad + cols * cell_w));
  const int height = static_cast<int>(std::ceil(kTitleHeight + rows * cell_h + kPad));

  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy);
  std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), cairo_destroy);
  cairo_t* c = cr.get();
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  cairo_select_font_face(c, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(c, 15);
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_move_to(c, kPad, 21);
  cairo_show_text(c, title.c_str());

  for (size_t i = 0; i < tiles.size(); ++i) {
    const StoryboardTile& t = tiles[i];
    if (t.rgb.size() != 3u * t.width * t.height)
      throw std::invalid_argument(path + ": tile " + std::to_string(i) + " has the wrong size");
    const double x = kPad + (i % cols) * cell_w, y = kTitleHeight + (i / cols) * cell_h;
    // RGB -> cairo's native-endian xRGB
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> img(
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, t.width, t.height), cairo_surface_destroy);
    cairo_surface_flush(img.get());
    unsigned char* data = cairo_image_surface_get_data(img.get());
    const int stride = cairo_image_surface_get_stride(img.get());
    for (int r = 0; r < t.height; ++r)
      for (int k = 0; k < t.width; ++k) {
        const uint8_t* p = &t.rgb[3 * (static_cast<size_t>(r) * t.width + k)];
        reinterpret_cast<uint32_t*>(data + r * stride)[k] =
            (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
      }
    cairo_surface_mark_dirty(img.get());
    cairo_set_source_surface(c, img.get(), x, y);
    cairo_paint(c);
    cairo_select_font_face(c, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(c, 12);
    cairo_set_source_rgb(c, 0, 0, 0);
    const std::vector<std::string> ls = Lines(t.caption);
    for (size_t l = 0; l < ls.size(); ++l) {
      cairo_move_to(c, x, y + t.height + kLineHeight * (l + 1));
      cairo_show_text(c, ls[l].c_str());
    }
  }
  if (cairo_status(c) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot draw the storyboard");
  // a write error with the system's reason (a full disk says "No space left on device")
  if (const cairo_status_t st = cairo_surface_write_to_png(surface.get(), path.c_str());
      st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write the storyboard: " + cairo_status_to_string(st) +
                             (st == CAIRO_STATUS_WRITE_ERROR && errno != 0
                                  ? std::string(": ") + std::strerror(errno)
                                  : ""));
}

}  // namespace inhand
