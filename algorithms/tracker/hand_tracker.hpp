// The float reference hand tracker: per frame pair, skin segmentation in a scale space, the 3D
// occupancy grid, the left/right split and one Kalman track per hand (paper section III).
#pragma once

#include "algorithms/geometry/camera_model.hpp"
#include "algorithms/tracker/grid_spec.hpp"
#include "algorithms/tracker/halved_skin_lookup.hpp"
#include "algorithms/tracker/hand_candidates.hpp"
#include "algorithms/tracker/hand_track.hpp"
#include "algorithms/tracker/image_format.hpp"
#include "algorithms/tracker/occupancy_likelihood.hpp"
#include "algorithms/tracker/occupancy_likelihood_q16.hpp"
#include "algorithms/tracker/one_camera_search.hpp"
#include "algorithms/tracker/screen_rectangles.hpp"
#include "algorithms/tracker/skin_lookup.hpp"
#include "algorithms/tracker/skin_model.hpp"
#include "algorithms/tracker/sub_cell_refinement.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace handgrid::tracker {

struct TrackerConfig {
  GridSpec grid;
  int scale_level = 1;  // 640x480 frames are evaluated at 320x240
  // The integer path (colour lookup table, integer scale space and integral images, Q16 cell
  // likelihoods) instead of the float reference (HSV conversion, histogram, float products). Per
  // cell the two agree within 2.5 / 65536, the candidate stage decides on coarser quantised
  // levels, and over the tuning recordings the two are equally accurate (docs/accuracy.md).
  bool fixed_point = true;
  float skin_threshold = 0.4f;  // skin probability at which a pixel counts as skin
  float cell_prior = 0.05f;     // cells at or below this likelihood are no hand candidates
  // Cells seen by fewer cameras get no likelihood; see OccupancyLikelihood.
  int min_cameras_seeing = 2;
  HandSplitConfig split;
  SubCellRefinementConfig refinement;
  HandTrackConfig track;
  // Frame sets with fewer cameras than min_cameras_seeing (one camera lost): see HandTracker.
  OneCameraConfig one_camera;
  // Added to every reported position: from where the cube fits the skin to the palm centre. The
  // visible skin of a hand extends back along the wrist towards the worker, so the fit sits
  // nearer the worker and lower than the palm; measured on training recordings (docs/accuracy.md).
  cv::Vec3d palm_offset_m{0.003, 0.007, 0.008};
  // Added along x away from the worker's midline (+x for the right hand, -x for the left): the
  // thumb's skin lies on each palm's inner side and pulls the fit towards the midline by about as
  // much on either hand (docs/accuracy.md).
  double palm_outward_offset_m = 0.005;
  // Two refined hands closer than this have both settled on one of them (hands are not closer
  // than a palm's width apart).
  double collapsed_hands_m = 0.03;
  // Where each arm starts (the worker's shoulders, world frame): the hand is the end of the arm's
  // skin farthest from its shoulder. Defaults: a worker seated at the desk's front edge, centred
  // on x = 0.85 m, as in the paper's set-up (formats.md's world frame).
  std::optional<cv::Vec3d> left_shoulder_m = cv::Vec3d{0.66, -0.25, 0.35};
  std::optional<cv::Vec3d> right_shoulder_m = cv::Vec3d{1.04, -0.25, 0.35};
  // A track starts only from an observation at least this far from the other hand's track.
  double new_track_separation_m = 0.15;
  // Two tracks nearer than this are hands meeting (at the tower): each track's velocity towards
  // the other is removed before predicting, so neither prediction overshoots into the other hand.
  double hands_meeting_m = 0.10;
  // Two tracks nearer than this search only on their own side of the plane halfway between their
  // last positions: near the other hand the cube also fits the other hand, the skin between them
  // and ghosts, and a search around a prediction that drifted would take the other hand's place.
  double exclusive_search_m = 0.15;
  // The plane dividing the two sides is then the one through the middle of the two tracks at
  // right angles to the line between the shoulders, not to the line between the tracks: the left
  // hand comes from the left, and where the palms are 5 cm apart at the tower the two tracks can
  // both end up on the nearer hand, lying one behind the other, which turns the plane between
  // them front to back and leaves the right track on the left hand's side.
  bool meeting_sides_across_shoulders = true;
  // With the tracks nearer than exclusive_search_m, a split cluster farther than this from both
  // predictions is a hand neither track follows: both tracks sit on the other hand or its arm (a
  // hand that left the meeting fast). It goes to the hand whose shoulder is nearer, unrefined, so
  // that hand's track coasts out of its gate and starts again there. A cluster joined to that
  // hand's prediction by skin all the way (the cube fitting above cell_prior) is its own bare
  // forearm or elbow, not an unfollowed hand, and is left alone.
  double unfollowed_hand_m = 0.25;
};

struct HandEstimate {
  bool valid = false;
  cv::Vec3d position_m{};
  cv::Vec3d velocity_m_s{};
  float confidence = 0.f;
  // Tracked from one camera: the distance along its line of sight is held, not measured.
  bool one_camera = false;
  // Standard deviation of the position along its least certain direction: the Kalman
  // measurement noise with two cameras, the held depth's uncertainty with one.
  double position_sigma_m = 0;
};

struct TrackedHands {
  HandEstimate left, right;
};

class HandTracker {
 public:
  HandTracker(const RigCalibration& rig, const TrackerConfig& config, SkinModel skin);

  // One CV_8UC3 BGR image per camera, in calibration order, of the calibrated size; t_us is the
  // capture time (monotonic). Throws std::invalid_argument on a mismatching frame set.
  TrackedHands update(const std::vector<cv::Mat>& bgr_images, std::int64_t t_us);
  // The same for images in a camera's native format (all cameras alike).
  TrackedHands update(const std::vector<cv::Mat>& images, ImageFormat format, std::int64_t t_us);
  // The same with one format per camera (one camera may have fallen back to MJPEG). Any image may
  // arrive already shrunk by 2^k for k up to the scale level (scaled_size of the calibrated
  // size): the tracker then skips k halvings, so a camera that shrinks while decoding saves them.
  // An empty image is a camera absent from this frame set (lost); at least one must be there.
  // With fewer cameras than min_cameras_seeing the tracks already confirmed go on from the
  // cameras present: the first present camera's skin is searched on the plane at the hand's
  // last depth seen by enough cameras, the Kalman filter takes that fix as uncertain along the
  // line of sight, no new track starts, and the estimates say one_camera.
  TrackedHands update(const std::vector<cv::Mat>& images, std::span<const ImageFormat> formats,
                      std::int64_t t_us);

  // Last frame's grid likelihoods (GridSpec cell order), for the console and annotations.
  const std::vector<float>& cell_likelihood() const { return likelihood_; }
  // Last frame's skin masks at the scale level, one per camera.
  const std::vector<cv::Mat>& skin_masks() const { return masks_; }
  // Last frame's hand observations (refined, before filtering).
  const HandObservations& observations() const { return observations_; }
  const ScreenRectangles& screen_rectangles() const { return rectangles_; }
  const TrackerConfig& config() const { return config_; }

 private:
  // `levels`: the halvings still to do, the scale level less those the image arrived with.
  void segment(const cv::Mat& image, ImageFormat format, int levels, std::size_t camera);
  const std::vector<cv::Mat>& mask_integrals() const;
  void refine(HandObservation& hand, const std::optional<cv::Vec3d>& prediction_m,
              const std::optional<cv::Vec3d>& own_m, const std::optional<cv::Vec3d>& other_m,
              const std::optional<cv::Vec3d>& shoulder_m,
              const std::optional<cv::Vec3d>& other_hand_m);
  // Hands that meet stop at each other: removes each confirmed track's velocity towards the
  // other when they are nearer than hands_meeting_m.
  void keep_hands_apart();
  // Which hand (0 left, 1 right) the split's cluster far from both predictions belongs to, with
  // that cluster moved to it; -1 when both clusters are near a prediction.
  int claim_unfollowed_hand(const HandSeeds& seeds);
  // Moves the two tracks' positions (the points whose bisecting plane divides their searches)
  // so that the plane lies across the shoulders' line (meeting_sides_across_shoulders).
  void meeting_sides(cv::Vec3d& left_m, cv::Vec3d& right_m) const;
  // Whether the hand cube fits skin (above cell_prior) everywhere on the segment between the two
  // points: one arm's skin, not two hands with air between them.
  bool joined_by_skin(const cv::Vec3d& from_m, const cv::Vec3d& to_m) const;
  void suppress_duplicate_start(HandObservation& hand, const HandTrack& track,
                                const std::optional<cv::Vec3d>& other_prediction_m);
  void separate_collapsed_hands(const HandObservations& grid_estimates, const HandSeeds& seeds);
  // The tracks' step from a frame set with too few cameras to fix depth; `camera` is present.
  void step_one_camera(std::size_t camera, std::int64_t t_us);
  HandEstimate estimate_of(int hand, const HandTrack& track, std::int64_t t_us) const;

  RigCalibration rig_;
  TrackerConfig config_;
  SkinModel skin_;
  ScreenRectangles rectangles_;
  OccupancyLikelihood occupancy_;
  OccupancyLikelihoodQ16 occupancy_q16_;
  std::optional<SkinLookup> skin_lookup_;               // fixed point only
  std::optional<HalvedSkinLookup> halved_skin_lookup_;  // fixed point only
  HandCandidates candidates_;
  SubCellRefinement refinement_;
  OneCameraSearch one_camera_search_;
  HandTrack left_, right_;
  // Per hand (left, right), its last position tracked by enough cameras and when: the depth
  // a one-camera frame set holds.
  std::optional<cv::Vec3d> depth_anchor_m_[2];
  std::int64_t depth_anchor_t_us_[2] = {0, 0};
  bool one_camera_ = false;  // the last frame set had too few cameras

  std::vector<cv::Mat> scaled_, hsv_, masks_, bgr_;
  // The masks of this frame set: masks_ of the cameras present, empty for the absent ones.
  std::vector<cv::Mat> frame_masks_;
  std::vector<std::vector<cv::Mat>> halvings_;  // per camera, the integer scale-space levels
  std::vector<float> likelihood_;
  std::vector<LikelihoodQ16> likelihood_q16_;
  HandObservations observations_;
};

}  // namespace handgrid::tracker
