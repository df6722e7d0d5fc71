// The trace's column table (core/trace/columns.h): COLUMNS.md says what the table says, the
// table gives the layout the goldens were written with, and a record survives the trip
// through trace.csv field by field.
#include "core/trace/columns.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace inhand::trace {
namespace {

const std::string kSource = INHAND_SOURCE_DIR;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// COLUMNS.md's generated block is ColumnsMarkdown(); INHAND_UPDATE_GOLDEN=1 rewrites it
TEST(Columns, ColumnsMdIsGeneratedFromTheTable) {
  const std::string path = kSource + "/core/trace/COLUMNS.md";
  std::string md = ReadFile(path);
  const size_t begin = md.find(kMarkdownBegin), end = md.find(kMarkdownEnd);
  ASSERT_NE(begin, std::string::npos) << path << " lacks the marker " << kMarkdownBegin;
  ASSERT_NE(end, std::string::npos) << path << " lacks the marker " << kMarkdownEnd;
  ASSERT_LT(begin, end);
  const size_t from = begin + std::string(kMarkdownBegin).size() + 1;
  const std::string generated = ColumnsMarkdown();
  if (std::getenv("INHAND_UPDATE_GOLDEN")) {
    md.replace(from, end - from, generated);
    std::ofstream(path) << md;
    GTEST_SKIP() << "rewritten: " << path;
  }
  EXPECT_EQ(md.substr(from, end - from), generated)
      << path << " disagrees with core/trace/columns.cc: run INHAND_UPDATE_GOLDEN=1 ctest -R "
      << "Columns and review the change";
}

// the goldens were written by the run loop: their header is the table's layout
TEST(Columns, NamesAreTheGoldenTracesHeader) {
  std::ifstream in(kSource + "/tests/workbench/golden/hold_sphere.csv");
  std::string header;
  ASSERT_TRUE(std::getline(in, header));
  std::string names;
  for (const std::string& n : Names()) names += (names.empty() ? "" : ",") + n;
  EXPECT_EQ(names, header);
  EXPECT_EQ(std::set<std::string>(Names().begin(), Names().end()).size(), Names().size());
}

TEST(Columns, NamesOfGroups) {
  EXPECT_EQ(Name(Col::kTime), "time");
  EXPECT_EQ(Name(Col::kObjPos, 0, 1), "obj/true/pos/y");
  EXPECT_EQ(Name(Col::kObjQuat, 0, 0), "obj/true/quat/w");
  EXPECT_EQ(Name(Col::kForceTrue, Finger::kRing), "finger/R/force_true");
  EXPECT_EQ(Name(Col::kPointTrue, Finger::kFore, 2), "finger/F/point_true/z");
  EXPECT_EQ(Name(Col::kQDes, 5), "joint/F1/q_des");
  EXPECT_EQ(GroupName(Col::kCumRot), "obj/true/cum_rot");
  EXPECT_EQ(GroupName(Col::kRole), "finger/X/role");
}

TEST(Columns, ARecordSurvivesTheTraceFieldByField) {
  const std::string dir = testing::TempDir() + "/columns_test";
  std::filesystem::create_directories(dir);
  TraceRecord r;
  // every column a different value: any two fields swapped would show
  {
    TraceWriter w(dir + "/t.csv");
    DeclareColumns(&w);
    for (size_t i = 0; i < Names().size(); ++i) w.Set(static_cast<int>(i), 0.5 + i);
    w.EndRow();
    w.Finalize();
  }
  const TraceTable t = TraceTable::ReadCsv(dir + "/t.csv");
  ASSERT_EQ(t.names(), Names());
  const RecordReader reader(t);
  r = reader.At(0);
  EXPECT_EQ(r.time, 0.5);
  EXPECT_EQ(r.obj_pos.x(), 1.5);
  EXPECT_EQ(r.obj_quat.w(), 4.5);  // obj/true/quat/w is column 4
  EXPECT_EQ(r.obj_quat.z(), 7.5);
  EXPECT_EQ(r.finger[3].primitive, t.Column(Name(Col::kPrimitive, Finger::kRing))[0]);
  EXPECT_EQ(r.joint[15].q_des, t.Column(Name(Col::kQDes, 15))[0]);
  EXPECT_EQ(r.other_contacts, 0.5 + (Names().size() - 1));
  // and back: the record written again gives the same row
  {
    TraceWriter w(dir + "/u.csv");
    DeclareColumns(&w);
    WriteRecord(r, &w);
    w.Finalize();
  }
  EXPECT_EQ(ReadFile(dir + "/u.csv"), ReadFile(dir + "/t.csv"));
  EXPECT_TRUE(reader.Has(Col::kPointTrue));
}

TEST(Columns, AMissingColumnIsNamed) {
  TraceTable t;
  t.AddColumn("time", {0.0});
  t.AddColumn("obj/true/pos/x", {1.0});
  const RecordReader reader(t);
  EXPECT_FALSE(reader.Has(Col::kObjPos));
  EXPECT_EQ(reader.At(0).obj_pos.x(), 1.0);
  EXPECT_EQ(reader.At(0).obj_quat.w(), 1.0);  // absent: the record's default
  try {
    reader.Require(Col::kObjPos);
    ADD_FAILURE() << "no throw";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("obj/true/pos/y"), std::string::npos) << e.what();
  }
}

TEST(Columns, CodedColumnsNameTheirCodes) {
  const auto phases = Group(Col::kPhase).codes();
  ASSERT_GE(phases.size(), 9u);
  EXPECT_EQ(phases[6].name, "task");
  const auto roles = Group(Col::kRole).codes();
  ASSERT_EQ(roles.size(), 3u);
  EXPECT_EQ(roles[2].name, "explore");
  const auto states = Group(Col::kState).codes();
  ASSERT_EQ(states.size(), 6u);
  EXPECT_EQ(states[5].name, "S5");
}

}  // namespace
}  // namespace inhand::trace
