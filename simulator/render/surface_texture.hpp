// Procedural per-pixel albedo: the material's colour with the variation real surfaces show.
#pragma once

#include "simulator/render/material.hpp"
#include "simulator/render/primitives.hpp"

#include <opencv2/core.hpp>

namespace handgrid::sim {

// Smooth lattice noise in [-1, 1] with unit feature size.
float value_noise(const cv::Vec3d& p);
// Uncorrelated value in [-1, 1] per unit cell: grain finer than a pixel needs no smoothing.
float cell_noise(const cv::Vec3d& p);

// Laminate speckle, wood grain, fabric weave and folds, skin mottling with lighter palms and
// darker knuckle creases.
cv::Vec3f surface_albedo(const Material& material, const SurfacePoint& surface);

}  // namespace handgrid::sim
