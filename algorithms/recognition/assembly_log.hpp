// The assembly report the paper names as future work: each hand's completed steps (take a cube,
// take a bolt, assemble) with start, end and duration, and the tower level, built from the step
// events of the online decoders (or from an offline label sequence).
#pragma once

#include "algorithms/core/action.hpp"
#include "algorithms/recognition/hand_side.hpp"
#include "algorithms/recognition/workflow_decoding.hpp"

#include <optional>
#include <vector>

namespace handgrid::recognition {

struct AssemblyStep {
  HandSide hand = HandSide::right;
  GeneralMovement movement = GeneralMovement::assemble;
  double start_s = 0.0;
  double end_s = 0.0;
  // Cubes on the tower once this step is done.
  int tower_level = 0;
  double duration_s() const { return end_s - start_s; }
};

class AssemblyLog {
 public:
  explicit AssemblyLog(double fps) : fps_(fps) {}

  // Events of one hand in time order. A take counts only once its retraction was seen (an
  // aborted reach is no step); consecutive sub-actions of one take form one step.
  void add(HandSide hand, const StepEvent& event);
  // Closes any step still open (at the end of a recording).
  void close();

  const std::vector<AssemblyStep>& steps() const { return steps_; }
  int tower_level() const { return tower_level_; }

 private:
  struct OpenStep {
    GeneralMovement movement;
    long long start_frame;
    long long end_frame;
    bool complete;
  };
  void close(HandSide hand);

  double fps_;
  int tower_level_ = 0;
  std::optional<OpenStep> open_[2];
  std::vector<AssemblyStep> steps_;
};

// Step events of a per-frame label sequence, as the online decoder would have sent them.
std::vector<StepEvent> step_events(const std::vector<Action>& labels);

}  // namespace handgrid::recognition
