#include "algorithms/recognition/workflow_features.hpp"

#include <stdexcept>
#include <string>

namespace handgrid::recognition {

WorkflowFeatureStream::WorkflowFeatureStream(const FeatureDefinition& definition,
                                             const std::vector<ZoneBox>& workspace_zones)
    : left_(definition, HandSide::left, zones_named(definition.left_zones, workspace_zones)),
      right_(definition, HandSide::right, zones_named(definition.right_zones, workspace_zones)) {
  if (definition.dimension() > kMaxFeatureDimension) {
    throw std::invalid_argument("WorkflowFeatureStream: more than " +
                                std::to_string(kMaxFeatureDimension) + " feature dimensions");
  }
}

void WorkflowFeatureStream::join(std::vector<FeatureVector>& out) {
  // Both hands' streams have the same look-ahead, so their outputs come in step.
  for (std::size_t i = 0; i < left_out_.size(); ++i) {
    FeatureVector f(left_out_[i].size() + right_out_[i].size());
    f << left_out_[i], right_out_[i];
    out.push_back(f);
  }
  left_out_.clear();
  right_out_.clear();
}

void WorkflowFeatureStream::push(const std::optional<cv::Vec3d>& left_m,
                                 const std::optional<cv::Vec3d>& right_m,
                                 std::vector<FeatureVector>& out) {
  left_.push(left_m, left_out_);
  right_.push(right_m, right_out_);
  join(out);
}

void WorkflowFeatureStream::finish(std::vector<FeatureVector>& out) {
  left_.finish(left_out_);
  right_.finish(right_out_);
  join(out);
}

Eigen::MatrixXd workflow_features(const FeatureDefinition& definition,
                                  const std::vector<ZoneBox>& workspace_zones,
                                  const std::vector<std::optional<cv::Vec3d>>& left_m,
                                  const std::vector<std::optional<cv::Vec3d>>& right_m) {
  if (left_m.size() != right_m.size()) {
    throw std::invalid_argument("workflow_features: both hands need the same number of frames");
  }
  WorkflowFeatureStream stream(definition, workspace_zones);
  std::vector<FeatureVector> columns;
  columns.reserve(left_m.size());
  for (std::size_t t = 0; t < left_m.size(); ++t) stream.push(left_m[t], right_m[t], columns);
  stream.finish(columns);
  Eigen::MatrixXd features(definition.dimension(), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t t = 0; t < columns.size(); ++t) {
    features.col(static_cast<Eigen::Index>(t)) = columns[t];
  }
  return features;
}

}  // namespace handgrid::recognition
