#pragma once
// Where a body is and how much room it takes: the corners of every geom's bounding box at a pose, in
// the slope frame. Cameras frame these corners and the tests check their projections, so "the whole
// body" means the same thing everywhere (feet and arms included). The multisampled rectangle is
// tighter: it bounds the meshes drawn (SceneRenderer::BodiesBounds).

#include <vector>

#include <Eigen/Core>

#include "sim/body_model.hpp"

namespace pdw::render {

/// The 8 corners of the bounding box of every geom in `geoms` placed by `poses` (one Pose per Part),
/// slope frame (unit: m). Geoms whose part has no pose are left out.
std::vector<Eigen::Vector3d> GeomCorners(const std::vector<GeomInfo>& geoms, const std::vector<Pose>& poses);

/// Axis-aligned box of a set of points (unit: m). Empty (lo > hi) for no points.
struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  void Add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Vector3d Centre() const { return (lo + hi) / 2; }
  Eigen::Vector3d Size() const { return hi - lo; }
};

/// The slope-frame box of GeomCorners(geoms, poses): its centre is the body's centre.
Box3 BodyBox(const std::vector<GeomInfo>& geoms, const std::vector<Pose>& poses);

}  // namespace pdw::render
