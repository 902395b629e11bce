// Motion and torque tables against the model: column naming, and every mistake refused
// with the file, the line and the column.
#include <gtest/gtest.h>

#include "sinew/batch/motion.hpp"
#include "sinew/error.hpp"
#include "sinew/io/read_table.hpp"
#include "sinew/model/load_model.hpp"
#include "sinew/optimisation/model_problem.hpp"

#include <random>

namespace sinew {
namespace {

const Model& model() {
  static const Model m = load_default_model();
  return m;
}

Table storage(const std::string& text) { return parse_table(text, "m.mot", TableFormat::storage); }

const std::string kLabels = "time\tSC.z\tSC.y\tSC.x\tGH.z\tGH.y\tGH.x\tUH\tUR\n";
const std::string kRow = "\t6\t-33\t29\t10\t0\t0\t10\t0\n";

InputError refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted";
  return InputError("", 0, "", "");
}

TEST(Motion, ColumnNames) {
  const Model& m = model();
  EXPECT_EQ(column_coordinate(m, "GH.z", false), m.coordinate_index("GH.z"));
  EXPECT_EQ(column_coordinate(m, "GH_z", false), m.coordinate_index("GH.z"));
  EXPECT_EQ(column_coordinate(m, "gh_Z", false), m.coordinate_index("GH.z"));
  EXPECT_EQ(column_coordinate(m, "UH", false), m.coordinate_index("UH"));
  EXPECT_EQ(column_coordinate(m, "GH_z_moment", false), -1);  // only torque columns take the suffix
  EXPECT_EQ(column_coordinate(m, "GH_z_moment", true), m.coordinate_index("GH.z"));
  EXPECT_EQ(column_coordinate(m, "UH_moment", true), m.coordinate_index("UH"));
  EXPECT_EQ(column_coordinate(m, "GH.q", false), -1);
}

TEST(Motion, DegreesConvertedAndOrderFree) {
  const Model& m = model();
  const Motion mo = motion_from_table(
      m, storage("m\ninDegrees=yes\nendheader\ntime\tUR\tUH\tGH.x\tGH.y\tGH.z\tSC.x\tSC.y\tSC.z\n0\t0\t90\t0\t0\t45\t29\t-33\t6\n"),
      AngleUnit::radians);
  ASSERT_EQ(mo.frames(), 1);
  EXPECT_EQ(mo.coordinates[1], m.coordinate_index("UH"));
  EXPECT_NEAR(mo.frame(0)[1], 3.14159265358979323846 / 2, 1e-15);
  EXPECT_NEAR(mo.frame(0)[4], 3.14159265358979323846 / 4, 1e-15);
}

TEST(Motion, MissingColumnsAreListed) {
  const auto e = refusal([] {
    motion_from_table(model(), storage("m\nendheader\ntime\tSC.z\tSC.y\tGH.z\tGH.y\tGH.x\tUH\n0\t1\t-30\t1\t1\t1\t1\n"),
                      AngleUnit::degrees);
  });
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "SC.x");
  EXPECT_NE(std::string(e.what()).find("missing columns for SC.x, UR"), std::string::npos) << e.what();
}

TEST(Motion, UnknownColumnsGetNearNames) {
  const auto e = refusal([] {
    motion_from_table(model(), storage("m\nendheader\n" + kLabels.substr(0, kLabels.size() - 1) + "\tGH.q\tbanana\n0" +
                                       kRow.substr(0, kRow.size() - 1) + "\t1\t2\n"),
                      AngleUnit::degrees);
  });
  EXPECT_EQ(e.field(), "GH.q");
  EXPECT_EQ(e.line(), 3);
  const std::string w = e.what();
  EXPECT_NE(w.find("unknown columns 'GH.q', did you mean 'GH.z'"), std::string::npos) << w;
  EXPECT_NE(w.find("'banana'; valid: SC.z"), std::string::npos) << w;
}

TEST(Motion, SolvedCoordinatesAreNotInputs) {
  const auto e = refusal([] {
    motion_from_table(model(), storage("m\nendheader\ntime\tAC_y\n0\t40\n"), AngleUnit::degrees);
  });
  EXPECT_EQ(e.field(), "AC_y");
  EXPECT_NE(std::string(e.what()).find("solved by the scapulothoracic contact"), std::string::npos);
}

TEST(Motion, SameCoordinateTwice) {
  const auto e = refusal([] {
    motion_from_table(model(), storage("m\nendheader\ntime\tGH.z\tGH_z\n0\t4\t4\n"), AngleUnit::degrees);
  });
  EXPECT_EQ(e.field(), "GH_z");
  EXPECT_NE(std::string(e.what()).find("same coordinate as column 'GH.z'"), std::string::npos);
}

TEST(Motion, DegreesWhereRadiansAreDeclared) {
  const auto e = refusal([] {
    motion_from_table(model(), storage("m\ninDegrees=no\nendheader\n" + kLabels + "0\t0.1\t-0.5\t0.5\t0.2\t0\t0\t0.3\t0\n0.01" + kRow),
                      AngleUnit::degrees);
  });
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(e.field(), "SC.y");  // the first value beyond 2π on that row (SC.z = 6 is not)
  EXPECT_NE(std::string(e.what()).find("look like degrees; set inDegrees=yes"), std::string::npos) << e.what();
  // CSV does not declare: the unit the caller assumes is checked the same way.
  EXPECT_THROW(motion_from_table(model(), parse_table("time,SC_z,SC_y,SC_x,GH_z,GH_y,GH_x,UH,UR\n0,6,-33,29,10,0,0,10,0\n",
                                                      "m.csv", TableFormat::csv),
                                 AngleUnit::radians),
               InputError);
}

class Torques : public ::testing::Test {
 protected:
  std::vector<int> axes() const {
    return {model().coordinate_index("GH.z"), model().coordinate_index("UH")};
  }
  Motion motion = motion_from_table(model(), storage("m\ninDegrees=yes\nendheader\n" + kLabels + "0" + kRow + "0.01" + kRow),
                                    AngleUnit::degrees);
};

TEST_F(Torques, ReadInTheAxesOrderWithIgnoredColumns) {
  const TorqueSeries t = torques_from_table(
      model(), storage("id\nendheader\ntime\tUH_moment\tSC_y_moment\tGH_z_moment\n0\t1.5\t9\t-2\n0.0100000001\t2.5\t9\t-3\n"),
      axes(), motion);
  EXPECT_EQ(t.frame(1)[0], -3.0);
  EXPECT_EQ(t.frame(1)[1], 2.5);
  EXPECT_EQ(t.ignored, std::vector<std::string>{"SC_y_moment"});
}

TEST_F(Torques, MissingAxis) {
  const auto e = refusal([&] { torques_from_table(model(), storage("id\nendheader\ntime\tGH.z\n0\t1\n0.01\t1\n"), axes(), motion); });
  EXPECT_EQ(e.field(), "UH");
  EXPECT_NE(std::string(e.what()).find("missing torque column for UH"), std::string::npos) << e.what();
}

TEST_F(Torques, TimesMustMatchTheMotion) {
  const auto e = refusal(
      [&] { torques_from_table(model(), storage("id\nendheader\ntime\tGH.z\tUH\n0\t1\t1\n0.02\t1\t1\n"), axes(), motion); });
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.field(), "time");
  EXPECT_NE(std::string(e.what()).find("differs from the motion's 0.01"), std::string::npos) << e.what();
  const auto rows = refusal([&] { torques_from_table(model(), storage("id\nendheader\ntime\tGH.z\tUH\n0\t1\t1\n"), axes(), motion); });
  EXPECT_NE(std::string(rows.what()).find("has 1 rows but the motion m.mot has 2"), std::string::npos) << rows.what();
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

// Loads beyond their bounds (input_limits.hpp) are refused where they stand, whatever the
// row and column: a torque of 1e300 N·m would otherwise overflow the solver into inf.
TEST(Motion, LoadsBeyondTheirBoundsAreRefusedWithLineAndColumn) {
  const Model& m = model();
  const std::vector<int> axes = default_constrained_axes(m);
  std::mt19937 rng(21);
  for (int trial = 0; trial < 40; ++trial) {
    const int rows = 1 + static_cast<int>(rng() % 6);
    std::string motion = "m\ninDegrees=yes\nendheader\n" + kLabels, torques = "t\nendheader\ntime", hand =
        "time,force.x,force.y,force.z,moment.x,moment.y,moment.z\n";
    for (int a : axes) torques += "\t" + m.coordinates[a].name;
    torques += "\n";
    const int bad_row = static_cast<int>(rng() % rows), bad_axis = static_cast<int>(rng() % axes.size());
    const int bad_hand = static_cast<int>(rng() % 6);
    const bool negative = rng() % 2;
    for (int r = 0; r < rows; ++r) {
      const std::string t = std::to_string(0.01 * r);
      motion += t + kRow;
      torques += t;
      for (size_t a = 0; a < axes.size(); ++a)
        torques += r == bad_row && static_cast<int>(a) == bad_axis ? (negative ? "\t-2e6" : "\t1e300") : "\t1.5";
      torques += "\n";
      hand += t;
      for (int k = 0; k < 6; ++k) hand += r == bad_row && k == bad_hand ? (k < 3 ? ",3e7" : ",-5e6") : ",1";
      hand += "\n";
    }
    const Motion mo = motion_from_table(m, storage(motion), AngleUnit::degrees);
    const InputError t = refusal([&] { torques_from_table(m, parse_table(torques, "t.sto", TableFormat::storage), axes, mo); });
    EXPECT_EQ(t.line(), 4 + bad_row) << t.what();
    EXPECT_EQ(t.field(), m.coordinates[axes[bad_axis]].name) << t.what();
    EXPECT_NE(std::string(t.what()).find("N·m"), std::string::npos) << t.what();
    const InputError h = refusal([&] { hand_loads_from_table(parse_table(hand, "h.csv", TableFormat::csv), mo); });
    EXPECT_EQ(h.line(), 2 + bad_row) << h.what();
    EXPECT_EQ(h.field(), std::string(bad_hand < 3 ? "force." : "moment.") + "xyz"[bad_hand % 3]) << h.what();
  }
}

}  // namespace
}  // namespace sinew
