#include "foxglove/seabed_scene.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "foxglove/scene.h"
#include "foxglove/scene_json.h"

namespace rovsim::foxglove {

using nlohmann::json;

namespace {

// Sample indices 0, s, 2s, …, and always the last one.
std::vector<int> strided(int n, int stride) {
  std::vector<int> out;
  for (int i = 0; i < n - 1; i += stride) out.push_back(i);
  out.push_back(n - 1);
  return out;
}

// Sand, lighter where shallow: the depth's place between the shallowest and deepest vertex.
json depth_color(double depth, double shallowest, double deepest) {
  const double span = deepest - shallowest;
  const double f = span > 0.0 ? (depth - shallowest) / span : 0.0;
  const double light = 1.0 - 0.6 * f;
  return color_json(0.85 * light, 0.75 * light, 0.55 * light, 1.0);
}

}  // namespace

SeabedMesh seabed_mesh(const Seabed& seabed, const SeabedSceneSettings& settings,
                       const Vector3d& centre_ned) {
  SeabedMesh mesh;
  std::vector<double> xs, ys;  // NED, along the vertex rows and columns
  if (seabed.is_flat()) {
    const double half = settings.flat_patch_half_m;
    xs = {centre_ned.x() - half, centre_ned.x() + half};
    ys = {centre_ned.y() - half, centre_ned.y() + half};
  } else {
    const DepthGrid& g = seabed.samples();
    const std::size_t limit = std::max<std::size_t>(settings.max_vertices, 4);
    int stride = 1;
    while (strided(g.nx, stride).size() * strided(g.ny, stride).size() > limit) ++stride;
    mesh.stride = stride;
    for (int i : strided(g.nx, stride)) xs.push_back(g.x0 + i * g.cell_m);
    for (int j : strided(g.ny, stride)) ys.push_back(g.y0 + j * g.cell_m);
  }
  const std::size_t nx = xs.size(), ny = ys.size();
  for (double x : xs) {
    for (double y : ys) {
      const double h = seabed.depth(x, y);
      mesh.depth.push_back(h);
      mesh.vertices.push_back(world_from_ned(Vector3d(x, y, h)));
    }
  }
  // Cell (a = (i, j), b = (i+1, j), c = (i, j+1), d = (i+1, j+1)): in world, north is +x and
  // east is −y, so a → c → b and b → c → d turn counter-clockwise seen from above.
  for (std::size_t i = 0; i + 1 < nx; ++i) {
    for (std::size_t j = 0; j + 1 < ny; ++j) {
      const std::size_t a = i * ny + j, b = (i + 1) * ny + j, c = i * ny + j + 1,
                        d = (i + 1) * ny + j + 1;
      mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  return mesh;
}

std::string seabed_scene_update_json(double t, const SeabedMesh& mesh) {
  json points = json::array(), colors = json::array();
  const auto [lo, hi] = std::minmax_element(mesh.depth.begin(), mesh.depth.end());
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    points.push_back(vector_json(mesh.vertices[k]));
    colors.push_back(depth_color(mesh.depth[k], *lo, *hi));
  }
  json entity = entity_json(t, "world", "seabed", false);
  entity["triangles"].push_back({{"pose", pose_json(Vector3d::Zero())},
                                 {"points", points},
                                 {"color", color_json(0.8, 0.7, 0.5, 1.0)},
                                 {"colors", colors},
                                 {"indices", mesh.indices}});
  const json update = {{"deletions", json::array()}, {"entities", {entity}}};
  return update.dump();
}

std::string dvl_beams_scene_update_json(double t, const std::string& prefix,
                                        const std::string& base_frame,
                                        const std::array<Vector3d, kDvlBeams>& directions_frd,
                                        const std::array<double, kDvlBeams>& range_m,
                                        const std::array<bool, kDvlBeams>& valid,
                                        const SeabedSceneSettings& settings) {
  json entity = entity_json(t, base_frame, prefix + "/dvl_beams", true);
  for (int k = 0; k < kDvlBeams; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const bool hit = range_m[i] > 0.0 && std::isfinite(range_m[i]);
    const double length = hit ? range_m[i] : settings.no_hit_length_m;
    const json color = !hit       ? color_json(0.6, 0.6, 0.6, 0.8)
                       : valid[i] ? color_json(0.1, 0.9, 0.2, 1.0)
                                  : color_json(1.0, 0.2, 0.2, 1.0);
    const Vector3d end = flu_from_frd(directions_frd[i] * length);
    entity["lines"].push_back({{"type", 2},  // LINE_LIST: one segment
                               {"pose", pose_json(Vector3d::Zero())},
                               {"thickness", 2.0},
                               {"scale_invariant", true},
                               {"points", {vector_json(Vector3d::Zero()), vector_json(end)}},
                               {"color", color},
                               {"colors", json::array()},
                               {"indices", json::array()}});
  }
  const json update = {{"deletions", json::array()}, {"entities", {entity}}};
  return update.dump();
}

SeabedView::SeabedView(Seabed seabed, SeabedSceneSettings settings, WsServer& server,
                       std::uint32_t channel)
    : seabed_(std::move(seabed)), settings_(settings), server_(server), channel_(channel) {
  if (seabed_.is_flat()) return;
  centre_ = Vector3d::Zero();
  const std::string text =
      seabed_scene_update_json(0.0, seabed_mesh(seabed_, settings_, Vector3d::Zero()));
  server_.publish_latched(channel_, 0, reinterpret_cast<const std::uint8_t*>(text.data()),
                          text.size());
  publications_ = 1;
}

void SeabedView::follow(double t, const Vector3d& ned) {
  if (!seabed_.is_flat() || !ned.allFinite()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const double stray = 0.5 * settings_.flat_patch_half_m;
  if (centre_ && std::abs(ned.x() - centre_->x()) <= stray &&
      std::abs(ned.y() - centre_->y()) <= stray) {
    return;
  }
  centre_ = Vector3d(ned.x(), ned.y(), 0.0);
  const std::string text = seabed_scene_update_json(t, seabed_mesh(seabed_, settings_, *centre_));
  const auto log_time = static_cast<std::uint64_t>(std::llround(std::max(0.0, t) * 1e9));
  server_.publish_latched(channel_, log_time, reinterpret_cast<const std::uint8_t*>(text.data()),
                          text.size());
  ++publications_;
}

int SeabedView::publications() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return publications_;
}

}  // namespace rovsim::foxglove
