// Likelihood of a hand in every grid cell from the cameras' skin masks (paper eq. 1 and 2).
#pragma once

#include "algorithms/tracker/screen_rectangles.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace handgrid::tracker {

// Skin pixels inside a rectangle, from the CV_32S integral image (cv::integral) of a 0/255 mask.
int skin_pixel_count(const cv::Mat& mask_integral, const ScreenRectangle& rectangle);

// Checks one CV_8U mask per camera at the rectangles' scale level and fills `integrals` with
// their CV_32S integral images, reusing its buffers; the float and the Q16 likelihood share it.
// An empty mask is a camera absent from this frame set: its integral is left as it was.
void compute_mask_integrals(const ScreenRectangles& rectangles, const std::vector<cv::Mat>& masks,
                            std::vector<cv::Mat>& integrals);

// Cameras with a mask in this frame set (a non-empty one).
int present_camera_count(const std::vector<cv::Mat>& masks);

class OccupancyLikelihood {
 public:
  // A cell's likelihood is the product, over the cameras that see it, of the skin fraction of its
  // screen rectangle. A cell seen by fewer than min(min_cameras_seeing, camera count) cameras
  // gets 0: one camera alone fixes a ray, not a depth, so its product would smear a hand along
  // the whole line of sight. Only the cameras present in the frame set count: with one camera
  // lost, a cell's likelihood is the remaining camera's skin fraction (smeared along its rays;
  // the tracker fixes the depth by other means, see HandTracker).
  explicit OccupancyLikelihood(int min_cameras_seeing = 2);

  // `masks`: one CV_8U 0/255 skin mask per camera, in calibration order, at the rectangles' scale
  // level; an empty mask for a camera absent from this frame set. `likelihood` receives one value
  // in [0, 1] per cell; buffers are reused across calls.
  void compute(const ScreenRectangles& rectangles, const std::vector<cv::Mat>& masks,
               std::vector<float>& likelihood);

  // CV_32S integral images of the masks of the last compute(), one per camera.
  const std::vector<cv::Mat>& mask_integrals() const { return integrals_; }
  int min_cameras_seeing() const { return min_cameras_seeing_; }

 private:
  int min_cameras_seeing_;
  std::vector<cv::Mat> integrals_;
};

}  // namespace handgrid::tracker
