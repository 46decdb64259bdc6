// Per pixel: nearest hit among the primitives binned to its tile (after a cheap bounds test), then
// shading. Motion blur re-renders only the tiles something moving can reach.
#include "simulator/render/renderer.hpp"

#include "simulator/render/lighting.hpp"
#include "simulator/render/motion_blur.hpp"
#include "simulator/render/sensor_model.hpp"
#include "simulator/render/shading.hpp"
#include "simulator/render/tile_bins.hpp"

#include <algorithm>

namespace handgrid::sim {

namespace {

struct TileWork {
  const SceneGeometry* scene;
  const TileBins* bins;
  const Lighting* light;
};

void render_tile(const CameraRays& rays, const TileWork& work, int tile, cv::Mat& radiance,
                 cv::Mat* label) {
  const int tile_x = tile % rays.tiles_x, tile_y = tile / rays.tiles_x;
  const int u0 = tile_x * kTilePx, v0 = tile_y * kTilePx;
  const int u1 = std::min(u0 + kTilePx, rays.width), v1 = std::min(v0 + kTilePx, rays.height);
  const std::vector<int>& candidates = work.bins->tile_primitives[static_cast<std::size_t>(tile)];
  const std::vector<Primitive>& primitives = work.scene->primitives;
  const cv::Vec3d& origin = rays.centre_m;
  for (int v = v0; v < v1; ++v) {
    auto* out = radiance.ptr<cv::Vec3f>(v);
    for (int u = u0; u < u1; ++u) {
      const std::size_t pixel = static_cast<std::size_t>(v) * rays.width + u;
      const cv::Vec2f n = rays.normalised[pixel];
      const cv::Vec3d direction(rays.direction[pixel]);
      double nearest = kNoHit;
      int hit = -1;
      for (const int i : candidates) {
        if (!work.bins->primitive_bounds[static_cast<std::size_t>(i)].contains(n[0], n[1]))
          continue;
        const double t = intersect(primitives[static_cast<std::size_t>(i)], origin, direction);
        if (t < nearest) {
          nearest = t;
          hit = i;
        }
      }
      if (hit < 0) {
        out[u] = cv::Vec3f(0.0f, 0.0f, 0.0f);
        if (label != nullptr) label->at<std::uint8_t>(v, u) = 0;
        continue;
      }
      const Primitive& primitive = primitives[static_cast<std::size_t>(hit)];
      const SurfacePoint surface = surface_at(primitive, origin, direction, nearest);
      out[u] = shade_surface(*work.scene, primitive, surface, direction, *work.light,
                             work.bins->casters);
      if (label != nullptr) {
        label->at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(
            work.scene->materials[static_cast<std::size_t>(surface.material)].label);
      }
    }
  }
}

void accumulate_tile(const CameraRays& rays, int tile, const cv::Mat& source, cv::Mat& sum) {
  const int u0 = (tile % rays.tiles_x) * kTilePx, v0 = (tile / rays.tiles_x) * kTilePx;
  const cv::Rect area(u0, v0, std::min(kTilePx, rays.width - u0),
                      std::min(kTilePx, rays.height - v0));
  sum(area) += source(area);
}

}  // namespace

cv::Mat render_radiance(const CameraRays& rays, const SceneGeometry& scene, const Lighting& light,
                        bool contact_shadows) {
  const TileBins bins = bin_scene(scene, rays, light, contact_shadows);
  cv::Mat radiance(rays.height, rays.width, CV_32FC3);
  for (int t = 0; t < static_cast<int>(rays.tiles.size()); ++t) {
    render_tile(rays, {&scene, &bins, &light}, t, radiance, nullptr);
  }
  return radiance;
}

WorkbenchRenderer::WorkbenchRenderer(const RigCalibration& rig, const WorkbenchLayout& layout,
                                     const RenderOptions& options)
    : rig_(rig), options_(options), scene_(layout, options) {
  for (const CameraCalibration& camera : rig_.cameras) {
    cameras_.push_back(make_camera_rays(camera, rig_.image_width, rig_.image_height));
  }
}

std::vector<RenderedView> WorkbenchRenderer::render(const WorkerFrame& frame,
                                                    const WorkerFrame* previous_for_blur,
                                                    std::int64_t frame_index) const {
  const std::vector<WorkerFrame> samples = exposure_samples(
      frame, options_.motion_blur ? previous_for_blur : nullptr, options_.exposure_s);
  const Lighting light = lighting_at(frame.t_us, options_);
  std::vector<SceneGeometry> scenes;
  scenes.reserve(samples.size());
  for (const WorkerFrame& sample : samples) scenes.push_back(scene_.build(sample));

  std::vector<RenderedView> views;
  for (std::size_t c = 0; c < cameras_.size(); ++c) {
    const CameraRays& rays = cameras_[c];
    std::vector<TileBins> bins;
    for (const SceneGeometry& scene : scenes) {
      bins.push_back(bin_scene(scene, rays, light, options_.contact_shadows));
    }
    const int tile_count = static_cast<int>(rays.tiles.size());
    RenderedView view;
    view.label = cv::Mat(rays.height, rays.width, CV_8UC1);
    cv::Mat radiance(rays.height, rays.width, CV_32FC3);
    for (int t = 0; t < tile_count; ++t) {
      render_tile(rays, {&scenes[0], &bins[0], &light}, t, radiance, &view.label);
    }
    if (samples.size() > 1) {
      std::vector<std::uint8_t> moving(static_cast<std::size_t>(tile_count), 0);
      for (const TileBins& b : bins) {
        for (int t = 0; t < tile_count; ++t)
          moving[static_cast<std::size_t>(t)] |= b.tile_moving[static_cast<std::size_t>(t)];
      }
      cv::Mat sample_radiance(rays.height, rays.width, CV_32FC3);
      for (std::size_t s = 1; s < samples.size(); ++s) {
        for (int t = 0; t < tile_count; ++t) {
          if (!moving[static_cast<std::size_t>(t)]) continue;
          render_tile(rays, {&scenes[s], &bins[s], &light}, t, sample_radiance, nullptr);
          accumulate_tile(rays, t, sample_radiance, radiance);
        }
      }
      const float scale = 1.0f / static_cast<float>(samples.size());
      for (int t = 0; t < tile_count; ++t) {
        if (!moving[static_cast<std::size_t>(t)]) continue;
        const int u0 = (t % rays.tiles_x) * kTilePx, v0 = (t / rays.tiles_x) * kTilePx;
        const cv::Rect area(u0, v0, std::min(kTilePx, rays.width - u0),
                            std::min(kTilePx, rays.height - v0));
        radiance(area) *= scale;
      }
    }
    view.bgr = expose_image(radiance, options_, frame_index, static_cast<int>(c));
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace handgrid::sim
