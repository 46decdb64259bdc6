#include "algorithms/recognition/recognition_scores.hpp"

#include <stdexcept>

namespace handgrid::recognition {

void RecognitionScores::add(const std::vector<Action>& truth, const std::vector<Action>& decoded) {
  if (truth.size() != decoded.size()) {
    throw std::invalid_argument("RecognitionScores::add: label sequences differ in length");
  }
  for (std::size_t t = 0; t < truth.size(); ++t) {
    ++counts[static_cast<std::size_t>(truth[t])][static_cast<std::size_t>(decoded[t])];
  }
}

void RecognitionScores::add(const RecognitionScores& other) {
  for (std::size_t i = 0; i < counts.size(); ++i) {
    for (std::size_t j = 0; j < counts.size(); ++j) counts[i][j] += other.counts[i][j];
  }
}

long long RecognitionScores::frames() const {
  long long n = 0;
  for (const auto& row : counts) {
    for (const long long c : row) n += c;
  }
  return n;
}

double RecognitionScores::strict_accuracy() const {
  long long hit = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) hit += counts[i][i];
  const long long n = frames();
  return n > 0 ? static_cast<double>(hit) / static_cast<double>(n) : 0.0;
}

double RecognitionScores::general_movement_accuracy() const {
  long long hit = 0;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    for (std::size_t j = 0; j < counts.size(); ++j) {
      if (general_movement(kAllActions[i]) == general_movement(kAllActions[j])) hit += counts[i][j];
    }
  }
  const long long n = frames();
  return n > 0 ? static_cast<double>(hit) / static_cast<double>(n) : 0.0;
}

}  // namespace handgrid::recognition
