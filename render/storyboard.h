// A contact sheet of video frames: one tile per moment (a state or phase change), with the
// time and the state written under each, so a run can be judged at a glance in a report.
// cairo only: no simulator, no GL.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace inhand {

struct StoryboardTile {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // 3 bytes a pixel, rows top-down
  std::string caption;       // lines separated by '\n'
};

// keeps at most `max_tiles` of `tiles`: the first, the last and evenly spaced ones between
std::vector<StoryboardTile> ThinTiles(std::vector<StoryboardTile> tiles, size_t max_tiles);

// writes the tiles in a grid of `columns` under a title as PNG; throws std::runtime_error
void WriteStoryboard(const std::vector<StoryboardTile>& tiles, const std::string& title,
                     const std::string& path, int columns = 5);

}  // namespace inhand
