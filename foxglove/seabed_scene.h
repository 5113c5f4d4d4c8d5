// The seabed and the DVL's beams in the 3D scene (issue 29 item 5), as foxglove.SceneUpdate
// JSON (the frames of foxglove/scene.h: world x = North, y = West, z = Up). No DDS.
//
//   seabed_mesh       the scenario's seabed (seabed/seabed.h) as one TriangleListPrimitive in
//                     world: a grid's samples are its vertices (every `stride`-th one when the
//                     grid has more than max_vertices), at the library's depth there, two
//                     triangles a cell, counter-clockwise seen from above (their normals point
//                     up, into the water); coloured by depth, shallow light, deep dark. A flat
//                     seabed is a square patch of half-width flat_patch_half_m about a centre
//                     (the vehicle's position; SeabedView moves it when the vehicle strays).
//   dvl_beams         entity rov<N>/dvl_beams in rov<N>/base_link (frame-locked): one line
//                     segment per beam from the DVL (the body origin) along its direction to its
//                     hit (range_m), green while valid, red when it hit but is not valid (range
//                     or incidence), grey and no_hit_length_m long without a hit.
//
// SeabedView sends the mesh once per client: the server keeps it as its channel's latched
// message (WsServer::publish_latched) and hands it to every new subscriber; it is published
// again only when a flat patch moves.
#pragma once

#include <array>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>

#include "common/types.h"
#include "foxglove/ws_server.h"
#include "seabed/seabed.h"
#include "sensors/dvl_beams.h"

namespace rovsim::foxglove {

struct SeabedSceneSettings {
  // The most vertices of a grid's mesh; above it every stride-th sample is a vertex, stride the
  // smallest that fits. 100 000: a 316 × 316 grid whole, one JSON message of ~12 MB.
  std::size_t max_vertices = 100000;
  double flat_patch_half_m = 50.0;  // [m] a flat seabed's square patch, about the vehicle
  double no_hit_length_m = 1.0;     // [m] a beam without a hit is drawn this long
};

struct SeabedMesh {
  std::vector<Vector3d> vertices;    // world (z up)
  std::vector<std::size_t> indices;  // three per triangle, into vertices
  std::vector<double> depth;         // [m] the library's depth at each vertex (NED, down)
  int stride = 1;                    // grid samples per vertex step
};

// The mesh of `seabed`; a flat one about `centre_ned` (x, y).
SeabedMesh seabed_mesh(const Seabed& seabed, const SeabedSceneSettings& settings,
                       const Vector3d& centre_ned);
// A SceneUpdate of entity "seabed" in world with the mesh at sim time t.
std::string seabed_scene_update_json(double t, const SeabedMesh& mesh);

// A SceneUpdate of entity `prefix`/dvl_beams in `base_frame` from one DvlSample's beams
// (directions in body FRD, dvl_beam_directions()).
std::string dvl_beams_scene_update_json(double t, const std::string& prefix,
                                        const std::string& base_frame,
                                        const std::array<Vector3d, kDvlBeams>& directions_frd,
                                        const std::array<double, kDvlBeams>& range_m,
                                        const std::array<bool, kDvlBeams>& valid,
                                        const SeabedSceneSettings& settings);

// The seabed's channel of a server: the mesh latched once; for a flat seabed, published again
// about a vehicle that has gone further than half the patch's half-width from its centre.
class SeabedView {
 public:
  SeabedView(Seabed seabed, SeabedSceneSettings settings, WsServer& server, std::uint32_t channel);
  // A grid's mesh is latched here.
  // A vehicle at `ned` (sim time t): a flat patch is latched about it at the first call and
  // when it strays. Any thread.
  void follow(double t, const Vector3d& ned);
  int publications() const;  // how many times the mesh was latched

 private:
  Seabed seabed_;
  SeabedSceneSettings settings_;
  WsServer& server_;
  std::uint32_t channel_;
  mutable std::mutex mutex_;
  std::optional<Vector3d> centre_;
  int publications_ = 0;
};

}  // namespace rovsim::foxglove
