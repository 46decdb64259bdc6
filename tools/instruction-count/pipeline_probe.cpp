// Runs the tracker over frame pairs held in memory, a given number of rounds, and nothing else:
// the workload that scripts/count-arm64-instructions.sh counts under qemu. Counting two runs that
// differ only in their number of rounds cancels start-up, file reading and JPEG decoding, so
// the difference is the tracking pipeline's own cost per frame pair.
#include "algorithms/tracker/hand_tracker.hpp"
#include "formats/recording.hpp"

#include <opencv2/core/utility.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

namespace {

int usage(std::FILE* out, int code) {
  std::fputs(
      "Usage: handgrid_pipeline_probe RECORDING FRAMES ROUNDS [--fixed-point]\n"
      "Loads the first FRAMES frame pairs of RECORDING (handgrid-recording/1) into memory and\n"
      "tracks them ROUNDS times with the default tracker settings; --fixed-point selects the\n"
      "integer path. Prints the number of frame pairs tracked and the last hand positions.\n",
      out);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace handgrid;
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    return usage(stdout, 0);
  }
  if (argc < 4 || argc > 5) return usage(stderr, 2);
  // One thread: OpenCV's worker threads would make the count depend on scheduling.
  cv::setNumThreads(0);
  try {
    const auto recording = formats::RecordingReader::open(argv[1]);
    const std::size_t frames = std::stoul(argv[2]);
    const int rounds = std::stoi(argv[3]);
    tracker::TrackerConfig config;
    config.fixed_point = argc == 5 && std::string(argv[4]) == "--fixed-point";
    if (frames == 0 || frames > recording.frames().size() || rounds < 0) {
      std::fprintf(stderr, "handgrid_pipeline_probe: FRAMES must be 1..%zu, ROUNDS >= 0\n",
                   recording.frames().size());
      return 2;
    }
    const std::size_t cameras = recording.info().cameras.size();
    std::vector<std::vector<cv::Mat>> images(frames, std::vector<cv::Mat>(cameras));
    for (std::size_t i = 0; i < frames; ++i) {
      for (std::size_t c = 0; c < cameras; ++c) {
        images[i][c] = recording.read_image(c, recording.frames()[i].frame);
      }
    }
    tracker::HandTracker tracker(recording.calibration(), config,
                                 tracker::SkinModel::default_model());
    const std::int64_t span_us =
        recording.frames()[frames - 1].t_us - recording.frames()[0].t_us + 16667;
    tracker::TrackedHands hands;
    std::size_t tracked = 0;
    for (int r = 0; r < rounds; ++r) {
      for (std::size_t i = 0; i < frames; ++i) {
        hands = tracker.update(images[i], recording.frames()[i].t_us + r * span_us);
        ++tracked;
      }
    }
    std::printf("tracked %zu frame pairs; left %s (%.3f %.3f %.3f) right %s (%.3f %.3f %.3f)\n",
                tracked, hands.left.valid ? "valid" : "lost", hands.left.position_m[0],
                hands.left.position_m[1], hands.left.position_m[2],
                hands.right.valid ? "valid" : "lost", hands.right.position_m[0],
                hands.right.position_m[1], hands.right.position_m[2]);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handgrid_pipeline_probe: %s\n", e.what());
    return 1;
  }
}
