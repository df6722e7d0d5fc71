// Trace writing (streamed, finalised by rename), reading back, and the snapshot diff.
#include <gmock/gmock.h>

#include <filesystem>

#include "core/trace/trace_diff.h"
#include "core/trace/trace_table.h"
#include "core/trace/trace_writer.h"
#include "tests/workbench/test_util.h"

namespace inhand {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

TEST(TraceWriter, IsPartialUntilFinalisedAndRoundTripsExactly) {
  const std::string dir = testing::FreshDir("w");
  TraceWriter w(dir + "/trace.csv");
  const int a = w.Add("obj/a");
  const int v = w.AddVec3("obj/v");
  for (int i = 0; i < 1000; ++i) {
    w.Set(0, i * 0.002);
    w.Set(a, 1.0 / (i + 1));
    w.SetVec3(v, Vec3(i, -i, 0.1 * i));
    w.EndRow();
  }
  EXPECT_TRUE(fs::exists(dir + "/trace.partial.csv"));
  EXPECT_FALSE(fs::exists(dir + "/trace.csv"));
  w.Finalize();
  EXPECT_FALSE(fs::exists(dir + "/trace.partial.csv"));
  const TraceTable t = TraceTable::ReadCsv(dir + "/trace.csv");
  ASSERT_EQ(t.rows(), 1000u);
  EXPECT_EQ(t.names(),
            (std::vector<std::string>{"time", "obj/a", "obj/v/x", "obj/v/y", "obj/v/z"}));
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(t.Column("obj/a")[i], 1.0 / (i + 1));  // exact
}

TEST(TraceTable, MalformedRowsAreReportedWithLine) {
  const std::string dir = testing::FreshDir("r");
  std::ofstream(dir + "/t.csv") << "time,a\n0,1\n0.1,x\n";
  try {
    TraceTable::ReadCsv(dir + "/t.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.csv:3: column 'a': not a number: 'x'"));
  }
}

TraceTable Synthetic(double bump_at, double bump) {
  TraceTable t;
  std::vector<double> time, a, b;
  for (int i = 0; i < 100; ++i) {
    time.push_back(i * 0.01);
    a.push_back(std::sin(i * 0.1));
    b.push_back(i * 0.01 >= bump_at ? bump : 0.0);
  }
  t.AddColumn("time", time);
  t.AddColumn("finger/T/force", a);
  t.AddColumn("obj/x", b);
  return t;
}

TEST(TraceDiff, EqualTracesMatch) {
  const auto r = DiffTraces(Synthetic(1.0, 0), Synthetic(1.0, 0), {});
  EXPECT_TRUE(r.equal) << r.summary;
}

TEST(TraceDiff, ReportsTheFirstDivergenceReadably) {
  const auto r = DiffTraces(Synthetic(0.5, 0.01), Synthetic(1.0, 0), {});
  EXPECT_FALSE(r.equal);
  EXPECT_THAT(r.summary, HasSubstr("first divergence at t=0.5 s"));
  EXPECT_THAT(r.summary, HasSubstr("column 'obj/x': 0.01 vs golden 0"));
}

TEST(TraceDiff, TolerancesPerColumnAndPrefix) {
  EXPECT_TRUE(
      DiffTraces(Synthetic(0.5, 0.01), Synthetic(1.0, 0), ParseTolerances("obj/x=0.02")).equal);
  EXPECT_TRUE(
      DiffTraces(Synthetic(0.5, 0.01), Synthetic(1.0, 0), ParseTolerances("obj/*=0.02")).equal);
  EXPECT_FALSE(
      DiffTraces(Synthetic(0.5, 0.01), Synthetic(1.0, 0), ParseTolerances("obj/x=0.001")).equal);
  EXPECT_THROW(ParseTolerances("obj/x=abc"), std::invalid_argument);
  EXPECT_THROW(ParseTolerances("obj/x"), std::invalid_argument);
}

TEST(TraceDiff, MissingColumnsAndLengthMismatchAreDifferences) {
  TraceTable a = Synthetic(1.0, 0);
  TraceTable b;
  b.AddColumn("time", a.time());
  b.AddColumn("finger/T/force", a.Column("finger/T/force"));
  const auto r = DiffTraces(b, a, {});
  EXPECT_FALSE(r.equal);
  EXPECT_THAT(r.notes.front(), HasSubstr("'obj/x' is in the golden trace but missing"));
}

}  // namespace
}  // namespace inhand
