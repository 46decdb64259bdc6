#include "formats/actions_file.hpp"

#include "tests/formats/format_test_support.hpp"

#include <gtest/gtest.h>

namespace handgrid::formats {
namespace {

using test::file_text;
using test::format_error_of;
using test::ScratchDir;

TEST(FormatsActionsFile, RoundTripsEveryAction) {
  const ScratchDir dir;
  std::vector<ActionRow> rows;
  for (std::size_t i = 0; i < kAllActions.size(); ++i) {
    const auto index = static_cast<std::int64_t>(i);
    rows.push_back({index, index * 16667, kAllActions[i], kAllActions[kAllActions.size() - 1 - i]});
  }
  write_actions(dir / "actions.csv", rows);
  const std::vector<ActionRow> read = read_actions(dir / "actions.csv");
  ASSERT_EQ(read.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(read[i].frame, rows[i].frame);
    EXPECT_EQ(read[i].t_us, rows[i].t_us);
    EXPECT_EQ(read[i].left_action, rows[i].left_action);
    EXPECT_EQ(read[i].right_action, rows[i].right_action);
  }
}

TEST(FormatsActionsFile, WritesTheDocumentedText) {
  const ScratchDir dir;
  write_actions(dir / "actions.csv", {{7, 116667, Action::reach_bolt, Action::grasp_cube}});
  EXPECT_EQ(file_text(dir / "actions.csv"),
            "frame,t_us,left_action,right_action\n7,116667,reach_bolt,grasp_cube\n");
}

TEST(FormatsActionsFile, AcceptsConfidenceColumns) {
  const ScratchDir dir;
  const auto file = dir.write("actions.csv",
                              "frame,t_us,left_action,right_action,left_p,right_p\n"
                              "0,0,idle,reach_cube,0.93,0.71\n");
  const std::vector<ActionRow> rows = read_actions(file);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].right_action, Action::reach_cube);
}

TEST(FormatsActionsFile, RejectsUnknownAction) {
  const ScratchDir dir;
  const auto file = dir.write("actions.csv",
                              "frame,t_us,left_action,right_action\n"
                              "0,0,idle,idle\n"
                              "1,16667,Idle,idle\n");
  EXPECT_EQ(format_error_of([&] { read_actions(file); }),
            file.string() +
                ":3: left_action 'Idle' is not an action (expected one of idle, reach_cube, "
                "grasp_cube, retract_cube, reach_bolt, grasp_bolt, retract_bolt, assemble)");
}

TEST(FormatsActionsFile, RejectsEmptyAction) {
  const ScratchDir dir;
  const auto file = dir.write("actions.csv", "frame,t_us,left_action,right_action\n0,0,idle,\n");
  EXPECT_EQ(format_error_of([&] { read_actions(file); }),
            file.string() +
                ":2: right_action is empty (expected one of idle, reach_cube, "
                "grasp_cube, retract_cube, reach_bolt, grasp_bolt, retract_bolt, assemble)");
}

TEST(FormatsActionsFile, RejectsMissingColumn) {
  const ScratchDir dir;
  const auto file = dir.write("actions.csv", "frame,t_us,left_action,right_action\n0,0,idle\n");
  EXPECT_EQ(format_error_of([&] { read_actions(file); }),
            file.string() + ":2: 3 fields (expected 4, as in the header)");
}

TEST(FormatsActionsFile, RejectsNonMonotonicTime) {
  const ScratchDir dir;
  const auto file = dir.write("actions.csv",
                              "frame,t_us,left_action,right_action\n"
                              "0,100,idle,idle\n"
                              "1,100,idle,idle\n");
  EXPECT_EQ(
      format_error_of([&] { read_actions(file); }),
      file.string() + ":3: t_us 100 is not after 100 on line 2 (expected monotonic capture times)");
}

}  // namespace
}  // namespace handgrid::formats
