// Trace writing (streamed, finalised by rename), reading back, and the snapshot diff.
#include <gmock/gmock.h>

#include <algorithm>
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

TEST(TraceTable, ACutLastRowIsDroppedOnlyWhenAskedAndSaid) {
  const std::string dir = testing::FreshDir("cut");
  std::ofstream(dir + "/t.partial.csv") << "time,a\n0,1\n0.1,2\n0.2,3.14";  // killed mid-row
  const TraceTable t = TraceTable::ReadCsv(dir + "/t.partial.csv", true);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_TRUE(t.cut_last_row());
  EXPECT_EQ(t.Column("a").back(), 2.0);
  std::ofstream(dir + "/t.csv") << "time,a\n0,1\n0.1,2\n";
  EXPECT_FALSE(TraceTable::ReadCsv(dir + "/t.csv", true).cut_last_row());
  EXPECT_EQ(TraceTable::ReadCsv(dir + "/t.csv", true).rows(), 2u);
}

// every k-th row of `full`, as the snapshot goldens keep them
TraceTable Decimate(const TraceTable& full, size_t k) {
  TraceTable out;
  for (size_t c = 0; c < full.cols(); ++c) {
    std::vector<double> v;
    for (size_t i = 0; i < full.rows(); i += k) v.push_back(full.Column(c)[i]);
    out.AddColumn(full.names()[c], v);
  }
  return out;
}

TEST(TraceDiff, AlignsRowsByTimeSoADecimatedGoldenChecksAFullRateTrace) {
  const TraceTable full = Synthetic(0.5, 0.01), golden = Decimate(Synthetic(0.5, 0.01), 25);
  const auto r = DiffTraces(full, golden, {});
  EXPECT_TRUE(r.equal) << r.summary;
  EXPECT_EQ(r.rows_compared, golden.rows());
  EXPECT_EQ(r.rows_interpolated, 0u) << "the golden's times are the trace's own";
  // and the other way round: a decimated trace (t = 0, 0.11, .. 0.99) against a full-rate
  // golden, interpolated (the sine's chord error over 0.11 s stays below 0.2)
  const auto back = DiffTraces(Decimate(full, 11), full, ParseTolerances("*=0.2"));
  EXPECT_TRUE(back.equal) << back.summary;
  EXPECT_GT(back.rows_interpolated, 0u);
  // a change between two golden rows still shows where the golden has a row
  const auto d = DiffTraces(Synthetic(1.0, 0), golden, {});
  EXPECT_FALSE(d.equal);
  EXPECT_THAT(d.summary, HasSubstr("first divergence at t=0.5 s (golden row 3)"));
}

TEST(TraceDiff, TracesThatSpanDifferentTimesDiffer) {
  const TraceTable golden = Synthetic(1.0, 0);  // t = 0 .. 0.99
  TraceTable shorter;
  for (size_t c = 0; c < golden.cols(); ++c)
    shorter.AddColumn(golden.names()[c],
                      std::vector<double>(golden.Column(c).begin(), golden.Column(c).begin() + 50));
  const auto r = DiffTraces(shorter, golden, {});
  EXPECT_FALSE(r.equal);
  EXPECT_THAT(r.summary, HasSubstr("50 golden rows lie outside the trace's time span"));
  const auto longer = DiffTraces(golden, Decimate(shorter, 1), {});
  EXPECT_FALSE(longer.equal);
  EXPECT_THAT(longer.summary, HasSubstr("the trace covers more time than the golden"));
}

TEST(TraceDiff, SaysHowManyColumnsWereHeldToTheDefaultTolerance) {
  const auto r = DiffTraces(Synthetic(1.0, 0), Synthetic(1.0, 0), ParseTolerances("obj/*=1"));
  EXPECT_EQ(r.columns_at_default, 1u);  // finger/T/force (time is not counted)
  EXPECT_THAT(r.notes.back(), HasSubstr("1 columns no --tol entry names were held to the default "
                                        "tolerance 1e-09"));
}

// the snapshot tolerances go by unit: no column of a golden is named by two units' patterns
// (a pattern meant for newtons must not also hold contact points in metres)
TEST(SnapshotTolerances, EachGoldenColumnHasAtMostOneUnit) {
  const auto matches = [](const std::string& pattern, const std::string& name) {
    return pattern.back() == '*'
               ? name.compare(0, pattern.size() - 1, pattern, 0, pattern.size() - 1) == 0
               : pattern == name;
  };
  const TraceTable golden =
      TraceTable::ReadCsv(std::string(INHAND_GOLDEN_DIR) + "/fig10_finger_gait.csv");
  size_t named = 0;
  for (const std::string& column : golden.names()) {
    std::vector<std::string> units;
    for (const auto& u : testing::SnapshotUnits())
      for (const auto& p : u.columns)
        if (matches(p, column)) units.push_back(u.unit);
    units.erase(std::unique(units.begin(), units.end()), units.end());
    EXPECT_LE(units.size(), 1u) << column << " is held by the tolerances of several units";
    named += !units.empty();
  }
  EXPECT_GT(named, 100u);  // forces, points, joints, poses: most columns have a unit
}

}  // namespace
}  // namespace inhand
