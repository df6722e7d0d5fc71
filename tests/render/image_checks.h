// Pixel classes and statistics the picture tests share: the object's two checker colours,
// the force arrows' magenta, the desired forces' cyan, and whole-image measures.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "render/scene_renderer.h"

namespace inhand::testimg {

// the checker's navy (0.1, 0.14, 0.4), lit or in shade: blue well above red and green
inline bool IsObjectDark(const uint8_t* p) {
  return p[2] > 45 && p[2] < 200 && p[2] > p[0] + 30 && p[2] > 2 * p[1] - 10 && p[1] < 110;
}
// the checker's cream (0.95, 0.93, 0.85): bright, slightly yellow (the floor and sky are grey)
inline bool IsObjectLight(const uint8_t* p) {
  return p[0] > 170 && p[1] > 160 && p[0] >= p[2] + 12 && std::abs(p[0] - p[1]) < 20;
}
// the force arrows' magenta (0.95, 0.1, 0.85)
inline bool IsForce(const uint8_t* p) { return p[0] > 170 && p[1] < 90 && p[2] > 150; }
// the desired forces' ghost outlines, cyan (0, 0.95, 0.95)
inline bool IsDesired(const uint8_t* p) { return p[0] < 90 && p[1] > 190 && p[2] > 190; }

template <typename Pred>
int Count(const Frame& f, Pred pred) {
  int n = 0;
  for (size_t i = 0; i + 2 < f.rgb.size(); i += 3) n += pred(&f.rgb[i]);
  return n;
}

inline double StdDev(const Frame& f) {
  double mean = 0, var = 0;
  for (uint8_t v : f.rgb) mean += v;
  mean /= f.rgb.size();
  for (uint8_t v : f.rgb) var += (v - mean) * (v - mean);
  return std::sqrt(var / f.rgb.size());
}

inline double MeanAbsDiff(const Frame& a, const Frame& b) {
  if (a.rgb.size() != b.rgb.size()) return 255.0;
  double s = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) s += std::abs(int(a.rgb[i]) - int(b.rgb[i]));
  return s / a.rgb.size();
}

}  // namespace inhand::testimg
