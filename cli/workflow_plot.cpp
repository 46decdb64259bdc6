#include "cli/workflow_plot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace handgrid::cli {

namespace {

constexpr int kWidth = 1400;
constexpr int kPanelHeight = 190;
constexpr int kLeftMargin = 120;
constexpr int kRightMargin = 20;
constexpr int kTopMargin = 28;
constexpr int kBottomMargin = 18;

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(215, 215, 215);
const cv::Scalar kLine(170, 90, 20);

}  // namespace

void write_workflow_plot(const std::filesystem::path& png, double fps,
                         const std::vector<LabelTrack>& tracks) {
  cv::Mat image(kPanelHeight * static_cast<int>(tracks.size()) + 24, kWidth, CV_8UC3,
                cv::Scalar(255, 255, 255));
  const int n_actions = static_cast<int>(kAllActions.size());
  for (std::size_t p = 0; p < tracks.size(); ++p) {
    const auto& labels = tracks[p].labels;
    const int top = static_cast<int>(p) * kPanelHeight + kTopMargin;
    const int height = kPanelHeight - kTopMargin - kBottomMargin;
    const int width = kWidth - kLeftMargin - kRightMargin;
    auto y_of = [&](Action a) {
      return top +
             static_cast<int>(static_cast<double>(static_cast<int>(a)) * height / (n_actions - 1));
    };
    cv::putText(image, tracks[p].title, {kLeftMargin, top - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                kInk, 1, cv::LINE_AA);
    for (const Action a : kAllActions) {
      cv::line(image, {kLeftMargin, y_of(a)}, {kLeftMargin + width, y_of(a)}, kGrid, 1);
      cv::putText(image, std::string(action_name(a)), {6, y_of(a) + 4}, cv::FONT_HERSHEY_SIMPLEX,
                  0.38, kInk, 1, cv::LINE_AA);
    }
    if (labels.empty()) continue;
    const double n = static_cast<double>(labels.size());
    auto x_of = [&](std::size_t t) {
      return kLeftMargin + static_cast<int>(static_cast<double>(t) * width / n);
    };
    for (std::size_t t = 1; t < labels.size(); ++t) {
      cv::line(image, {x_of(t - 1), y_of(labels[t - 1])}, {x_of(t), y_of(labels[t - 1])}, kLine, 2);
      if (labels[t] != labels[t - 1]) {
        cv::line(image, {x_of(t), y_of(labels[t - 1])}, {x_of(t), y_of(labels[t])}, kLine, 1);
      }
    }
    // Seconds along the bottom of the last panel only would hide the scale of the others.
    for (double s = 0; s <= n / fps; s += 5.0) {
      const int x = kLeftMargin + static_cast<int>(s * fps * width / n);
      cv::putText(image, std::to_string(static_cast<int>(s)) + " s", {x - 8, top + height + 14},
                  cv::FONT_HERSHEY_SIMPLEX, 0.33, kInk, 1, cv::LINE_AA);
    }
  }
  if (!cv::imwrite(png.string(), image)) {
    throw std::runtime_error("cannot write " + png.string());
  }
}

}  // namespace handgrid::cli
