// rov_foxglove — every vehicle's topics live in Foxglove or Lichtblick over the Foxglove
// WebSocket protocol (foxglove.websocket.v1, docs/foxglove.md), with a 3D scene and the
// tracking error.
//
//   in:   per vehicle, every topic of the topic table (common/topics.h): rovsim/state,
//         wrench_cmd, thrust_cmd, disturbance, controller_status (KEEP_ALL record readers, as
//         rov_monitor's), disturbance_cmd, disturbance_active, controller_cmd,
//         recorder_progress (latched readers)
//   out:  a WebSocket server on address:port; one channel per topic and vehicle, its wire name,
//         encoding cdr, schema the project's IDL (omgidl, idl/idl_schema.h), payload the
//         sample's CDR bytes; and per vehicle rovsim[/rovN]/tf (foxglove.FrameTransform),
//         rovsim[/rovN]/scene (foxglove.SceneUpdate), rovsim[/rovN]/tracking_error
//         (rovsim.TrackingError), json (foxglove/scene.h)
//         rovsim/disturbance_cmd, rovsim/controller_cmd from clientPublish (rov_inject's
//         words as JSON, foxglove/client_command.h), as rov_inject writes them
//   keys: address, port, vehicles, discovery_period_s, max_channel_hz, scene_hz,
//         client_queue_frames, client_send_buffer_bytes, vehicle_file, scene.*, cpus, dds.*
//         (config/paper/foxglove.yaml)
//   rate: each sample as it comes, at most max_channel_hz per channel (wall clock); the scene
//         at scene_hz. The clock key is read and ignored: it serves what the loop publishes.
//
// Payloads: the typed sample, which the reader has checked (invalid_reason, the vehicle),
// serialized again by its own fastddsgen type: CDR is fixed by the type, so the bytes are
// those on the wire (encapsulation 00 01 00 00, then the fields; only padding bytes may
// differ), and the readers stay the project's one kind (keys, data-sharing, ROS 2 names and
// writer checks handled once, common/topic_endpoints.h). A raw-bytes type would forward
// unchecked samples and would need its own key and data-sharing handling.
#pragma once

#include "common/node_main.h"

namespace rovsim {

NodeSpec foxglove_node();

}  // namespace rovsim
