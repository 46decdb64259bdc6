// train, evaluate and decode as an integrator runs them, on a tiny simulated dataset: every
// command has --help, a model is written and read back, decode writes one row per input row,
// evaluate writes its report and plot, and bad input is refused with a message.
#include "formats/actions_file.hpp"
#include "formats/model_file.hpp"
#include "formats/trajectory_dataset.hpp"

#include "tests/support/program_run.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <algorithm>
#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using handgrid::test::ProgramRun;
using handgrid::test::run_program;
const fs::path kBin = HANDGRID_BIN_DIR;

std::string tool() { return (kBin / "handgrid").string(); }

// Each test case runs in its own process, perhaps beside another: a folder per process, removed
// when the process ends so that runs do not pile datasets up in the temporary directory.
class ScratchDir {
 public:
  ScratchDir()
      : path_(fs::path(::testing::TempDir()) /
              ("recognition_commands_" + std::to_string(getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

fs::path scratch() {
  static const ScratchDir dir;
  return dir.path();
}

class RecognitionCommands : public ::testing::Test {
 protected:
  // Made once per process: three subjects, one tower each.
  static fs::path dataset() {
    static const fs::path dir = [] {
      const fs::path d = scratch() / "dataset";
      fs::remove_all(d);
      const ProgramRun r = run_program(tool() + " simulate-trajectories --out " + d.string() +
                                       " --subjects 3 --towers 1 --seed 5");
      EXPECT_EQ(r.exit_code, 0) << r.output;
      return d;
    }();
    return dir;
  }
  static fs::path model() {
    static const fs::path file = [] {
      const fs::path f = scratch() / "model.yaml";
      const ProgramRun r = run_program(tool() + " train " + dataset().string() + " --out " +
                                       f.string() + " --grammar " + HANDGRID_SOURCE_DIR +
                                       "/models/tower-task.grammar.yaml --context-min 3");
      EXPECT_EQ(r.exit_code, 0) << r.output;
      return f;
    }();
    return file;
  }
};

TEST_F(RecognitionCommands, EveryCommandHasHelp) {
  for (const char* command : {"train", "evaluate", "decode"}) {
    const ProgramRun r = run_program(tool() + " " + command + " --help");
    EXPECT_EQ(r.exit_code, 0) << command;
    EXPECT_NE(r.output.find("--"), std::string::npos) << command;
  }
}

TEST_F(RecognitionCommands, TrainWritesAModelBothHandsCanUse) {
  const auto m = handgrid::formats::read_model(model());
  // One general HMM per action of the hand, and with --context-min variants for frequent
  // predecessors: placing a cube is always preceded by its retraction.
  const auto count_general = [](const handgrid::recognition::CompositeHmm& hmm) {
    return std::count_if(hmm.actions.begin(), hmm.actions.end(),
                         [](const auto& a) { return !a.after; });
  };
  EXPECT_EQ(count_general(m.right), 8);
  EXPECT_EQ(count_general(m.left), 5);
  EXPECT_TRUE(std::any_of(m.right.actions.begin(), m.right.actions.end(), [](const auto& a) {
    return a.action == handgrid::Action::assemble && a.after == handgrid::Action::retract_cube;
  }));
  EXPECT_EQ(m.right.actions.front().hmm.size(), 6);
  // The defaults: each hand sees its own block, with the zone dwell features capped at 10 s
  // (a palm inside a zone at the start counted at the cap) and the zone rise features,
  EXPECT_FALSE(m.features.other_hand);
  EXPECT_TRUE(m.features.zone_dwell);
  EXPECT_DOUBLE_EQ(m.features.zone_dwell_cap_s, 10.0);
  EXPECT_TRUE(m.features.zone_dwell_start_at_cap);
  EXPECT_TRUE(m.features.zone_rise);
  EXPECT_DOUBLE_EQ(m.features.zone_rise_smoothing_s, 0.05);
  // and zone activations graded over 6 cm across each zone's surface; no stillness clock.
  EXPECT_DOUBLE_EQ(m.features.zone_soft_edge_m, 0.06);
  EXPECT_FALSE(m.features.stillness);
  EXPECT_EQ(m.right.dimension(), 9 + 3 + 3 + 3);
  EXPECT_EQ(m.left.dimension(), 9 + 2 + 2 + 2);
  // Early exits for assemble only: its states may leave the action directly, no other's may.
  // Only the general assemble HMM is held to having used them: a context variant trained on a
  // handful of segments may have Baum-Welch drive its exits to zero (as on this dataset as the
  // aarch64 build simulates it).
  for (const auto* hand : {&m.left, &m.right}) {
    for (const auto& a : hand->actions) {
      double leave = 0.0;
      for (const auto& s : a.hmm.states) leave += s.leave;
      if (a.action == handgrid::Action::assemble) {
        if (!a.after) {
          EXPECT_GT(leave, 0.0);
        }
      } else {
        EXPECT_EQ(leave, 0.0) << handgrid::action_name(a.action);
      }
    }
  }
}

TEST_F(RecognitionCommands, DecodeWritesOneRowPerInputRow) {
  const auto ds = handgrid::formats::TrajectoryDataset::open(dataset());
  const fs::path input = ds.files().front();
  const fs::path out = scratch() / "actions.csv";
  for (const char* mode : {"", " --online"}) {
    const ProgramRun r = run_program(tool() + " decode --model " + model().string() + " --zones " +
                                     (dataset() / "dataset.yaml").string() + " --input " +
                                     input.string() + " --out " + out.string() + mode);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto rows = handgrid::formats::read_actions(out);
    EXPECT_EQ(rows.size(), ds.read(input).samples.size()) << mode;
  }
}

TEST_F(RecognitionCommands, EvaluateWritesReportAndPlot) {
  const fs::path report = scratch() / "report.json";
  fs::remove(report);
  fs::remove(fs::path(report).replace_extension(".png"));
  const ProgramRun r = run_program(tool() + " evaluate " + dataset().string() +
                                   " --folds 3 --out " + report.string() + " --grammar " +
                                   HANDGRID_SOURCE_DIR + "/models/tower-task.grammar.yaml");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("right hand: general-movement accuracy"), std::string::npos);
  std::ifstream in(report);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"confusion\""), std::string::npos);
  EXPECT_NE(json.find("\"general_movement_accuracy\""), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(report).replace_extension(".png")));
}

TEST_F(RecognitionCommands, TrainWithEarlyExitGivesOnlyThoseActionsLeaves) {
  const fs::path f = scratch() / "early-exit.model.yaml";
  const ProgramRun r =
      run_program(tool() + " train " + dataset().string() + " --out " + f.string() + " --grammar " +
                  HANDGRID_SOURCE_DIR + "/models/tower-task.grammar.yaml" + " --early-exit idle");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = handgrid::formats::read_model(f);
  for (const auto* hand : {&m.left, &m.right}) {
    for (const auto& a : hand->actions) {
      double leave = 0.0;
      for (const auto& s : a.hmm.states) leave += s.leave;
      // Idle's segments end where the hand goes on, so some state learns to leave early.
      if (a.action == handgrid::Action::idle) {
        EXPECT_GT(leave, 0.0);
      } else {
        EXPECT_EQ(leave, 0.0) << handgrid::action_name(a.action);
      }
    }
  }
}

TEST_F(RecognitionCommands, TrainRefusesAnUnknownEarlyExitAction) {
  const ProgramRun r =
      run_program(tool() + " train " + dataset().string() + " --out " +
                  (scratch() / "unused.model.yaml").string() + " --early-exit idle,hovering");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("'hovering' is not an action"), std::string::npos) << r.output;
}

TEST_F(RecognitionCommands, TrainWithMixturesGivesOnlyThoseActionsMixturesThatDecode) {
  const fs::path f = scratch() / "mixture.model.yaml";
  const ProgramRun r =
      run_program(tool() + " train " + dataset().string() + " --out " + f.string() + " --grammar " +
                  HANDGRID_SOURCE_DIR + "/models/tower-task.grammar.yaml" +
                  " --mixtures 2 --mixture-actions idle,assemble");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = handgrid::formats::read_model(f);
  for (const auto* hand : {&m.left, &m.right}) {
    for (const auto& a : hand->actions) {
      int mixture_states = 0;
      for (const auto& s : a.hmm.states) mixture_states += s.components() == 2;
      if (a.action == handgrid::Action::idle || a.action == handgrid::Action::assemble) {
        EXPECT_GT(mixture_states, 0) << handgrid::action_name(a.action);
      } else {
        EXPECT_EQ(mixture_states, 0) << handgrid::action_name(a.action);
      }
    }
  }
  const auto ds = handgrid::formats::TrajectoryDataset::open(dataset());
  const fs::path input = ds.files().front();
  const fs::path out = scratch() / "mixture-actions.csv";
  const ProgramRun decoded = run_program(tool() + " decode --model " + f.string() + " --zones " +
                                         (dataset() / "dataset.yaml").string() + " --input " +
                                         input.string() + " --out " + out.string() + " --online");
  ASSERT_EQ(decoded.exit_code, 0) << decoded.output;
  EXPECT_EQ(handgrid::formats::read_actions(out).size(), ds.read(input).samples.size());
}

TEST_F(RecognitionCommands, TrainRefusesAnUnknownMixtureAction) {
  const ProgramRun r = run_program(tool() + " train " + dataset().string() + " --out " +
                                   (scratch() / "unused.model.yaml").string() +
                                   " --mixtures 2 --mixture-actions idle,hovering");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--mixture-actions: 'hovering' is not an action"), std::string::npos)
      << r.output;
}

TEST_F(RecognitionCommands, DecodeRefusesAMissingZone) {
  const fs::path zones = scratch() / "zones.yaml";
  std::ofstream(zones) << "zones:\n  - {name: tower, min: [0, 0, 0], max: [1, 1, 1]}\n";
  const auto ds = handgrid::formats::TrajectoryDataset::open(dataset());
  const ProgramRun r = run_program(tool() + " decode --model " + model().string() + " --zones " +
                                   zones.string() + " --input " + ds.files().front().string() +
                                   " --out " + (scratch() / "unused.csv").string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bolt_box"), std::string::npos) << r.output;
}

}  // namespace
