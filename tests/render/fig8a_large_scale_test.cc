// Fig. 8a of the large-scale run (scenarios/paper/large_scale_sphere_x.yaml, ten gait cycles
// about x): the plotted rotation is the cumulative one and rises monotonically to the
// cumulative desired angle, instead of falling back to 0 at the end of each cycle.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/trace/trace_table.h"
#include "render/figures.h"

namespace inhand {
namespace {

namespace fs = std::filesystem;

TEST(Fig8aLargeScale, RisesMonotonicallyToTheCumulativeAngle) {
  const fs::path dir = fs::path(testing::TempDir()) / ("inhand_fig8a_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string cmd = std::string("'") + INHAND_BIN + "' run '" + INHAND_SOURCE_DIR +
                          "/scenarios/paper/large_scale_sphere_x.yaml' --quiet --no-video "
                          "--set outputs.figures=false --out '" +
                          dir.string() + "' >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const FigureSet set = BuildPaperFigures(TraceTable::ReadCsv((dir / "trace.csv").string()));
  ASSERT_FALSE(set.figures.empty());
  ASSERT_EQ(set.figures[0].name, "fig8a_rotation");
  const auto& ax = set.figures[0].figure.axes[0];
  ASSERT_EQ(ax.series.size(), 2u);
  EXPECT_NE(ax.title.find("cumulative"), std::string::npos) << ax.title;
  const std::vector<double>& want = ax.series[0].y;
  const std::vector<double>& got = ax.series[1].y;
  // the desired angle never decreases and ends past 2 pi (ten cycles)
  for (size_t i = 1; i < want.size(); ++i) ASSERT_GE(want[i], want[i - 1] - 1e-9) << i;
  EXPECT_GT(want.back(), 2 * M_PI);
  // the true angle follows: never more than 0.05 rad below its running maximum (no fall back
  // at a cycle's end), and it ends within 5 % of the desired angle
  double top = got.front();
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_GE(got[i], top - 0.05) << "falls back at t = " << ax.series[1].x[i];
    top = std::max(top, got[i]);
  }
  EXPECT_NEAR(got.back(), want.back(), 0.05 * want.back());
  std::printf("Fig. 8a: desired %.3f rad, true %.3f rad at the end\n", want.back(), got.back());
  if (!std::getenv("INHAND_KEEP_TEST_RUN")) fs::remove_all(dir);
}

}  // namespace
}  // namespace inhand
