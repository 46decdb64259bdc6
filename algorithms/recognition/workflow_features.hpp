// The whole feature vector (feature_definition.hpp) from both palms, as a stream and for a whole
// sequence. The offline function runs the same stream, so training, offline and online decoding
// see identical features.
#pragma once

#include "algorithms/recognition/hand_features.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace handgrid::recognition {

class WorkflowFeatureStream {
 public:
  // workspace_zones: the run-time boxes, picked by the definition's zone names.
  WorkflowFeatureStream(const FeatureDefinition& definition,
                        const std::vector<ZoneBox>& workspace_zones);

  void push(const std::optional<cv::Vec3d>& left_m, const std::optional<cv::Vec3d>& right_m,
            std::vector<FeatureVector>& out);
  void finish(std::vector<FeatureVector>& out);

 private:
  void join(std::vector<FeatureVector>& out);

  HandFeatureStream left_;
  HandFeatureStream right_;
  std::vector<FeatureVector> left_out_, right_out_;
};

// One column per frame; left_m and right_m have the same length.
Eigen::MatrixXd workflow_features(const FeatureDefinition& definition,
                                  const std::vector<ZoneBox>& workspace_zones,
                                  const std::vector<std::optional<cv::Vec3d>>& left_m,
                                  const std::vector<std::optional<cv::Vec3d>>& right_m);

}  // namespace handgrid::recognition
