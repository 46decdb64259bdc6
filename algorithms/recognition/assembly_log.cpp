#include "algorithms/recognition/assembly_log.hpp"

namespace handgrid::recognition {

namespace {

bool completes_step(Action a) {
  return a == Action::retract_cube || a == Action::retract_bolt || a == Action::assemble;
}

int slot(HandSide hand) { return hand == HandSide::left ? 0 : 1; }

}  // namespace

void AssemblyLog::add(HandSide hand, const StepEvent& event) {
  const GeneralMovement movement = general_movement(event.action);
  auto& open = open_[slot(hand)];
  if (open && open->movement != movement) close(hand);
  if (movement == GeneralMovement::idle) return;
  if (!open) open = OpenStep{movement, event.start_frame, event.end_frame, false};
  open->end_frame = event.end_frame;
  open->complete = open->complete || completes_step(event.action);
}

void AssemblyLog::close(HandSide hand) {
  auto& open = open_[slot(hand)];
  if (!open) return;
  if (open->complete) {
    if (open->movement == GeneralMovement::take_cube) ++tower_level_;
    steps_.push_back({hand, open->movement, static_cast<double>(open->start_frame) / fps_,
                      static_cast<double>(open->end_frame) / fps_, tower_level_});
  }
  open.reset();
}

void AssemblyLog::close() {
  close(HandSide::left);
  close(HandSide::right);
}

std::vector<StepEvent> step_events(const std::vector<Action>& labels) {
  std::vector<StepEvent> events;
  std::size_t begin = 0;
  for (std::size_t t = 1; t <= labels.size(); ++t) {
    if (t < labels.size() && labels[t] == labels[begin]) continue;
    events.push_back({labels[begin], static_cast<long long>(begin), static_cast<long long>(t)});
    begin = t;
  }
  return events;
}

}  // namespace handgrid::recognition
