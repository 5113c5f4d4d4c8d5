// The Foxglove WebSocket server (foxglove.websocket.v1, ws_protocol.h) on websocketpp over
// standalone Asio, one thread of its own. No DDS: the node adds channels and hands it
// serialized messages; clientPublish data comes back through a handler.
//
// Several clients, each with its own subscriptions (client_session.h) and its own bounded
// queue (frame_queue.h). publish() runs on the caller's thread (a DDS callback): it writes one
// frame per subscription into that client's queue and wakes the server's thread, never
// touching a socket and never waiting for one. The server's thread hands a client's frames to
// its socket while less than send_buffer_bytes are still unsent to it; a client that reads
// slowly or not at all then fills its queue, whose oldest frames are dropped. The loop, the
// other clients and the DDS threads are not slowed: the callback costs a copy per subscriber.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "foxglove/ws_protocol.h"

namespace rovsim::foxglove {

struct ServerOptions {
  std::string name = "rov_foxglove";  // serverInfo's name
  std::string address = "127.0.0.1";
  int port = 8765;
  std::size_t queue_frames = 2048;          // per client
  std::size_t send_buffer_bytes = 1 << 20;  // per client, unsent bytes before its queue holds
};

struct ServerStats {
  std::size_t clients = 0;
  std::uint64_t frames_queued = 0;    // message frames put in clients' queues, all clients
  std::uint64_t frames_dropped = 0;   // dropped from full queues (slow clients), all clients
  std::uint64_t publish_refused = 0;  // clientPublish messages refused
};

class WsServer {
 public:
  // clientPublish data on a channel the client advertised: "" if taken, else why it was
  // refused (sent back to that client as a status error). Runs on the server's thread.
  using PublishHandler =
      std::function<std::string(const ClientChannel&, const std::uint8_t*, std::size_t)>;

  WsServer(ServerOptions options, PublishHandler on_publish);
  ~WsServer();
  WsServer(const WsServer&) = delete;
  WsServer& operator=(const WsServer&) = delete;

  // Listens on address:port and starts the thread; throws std::runtime_error naming them.
  void start();
  // Closes every connection and joins the thread. Idempotent.
  void stop();

  // A new channel (its id is set here and returned), advertised to the connected clients.
  // Any thread.
  std::uint32_t add_channel(Channel channel);
  // One message on `channel` to each of its subscriptions. Any thread; never blocks on a
  // client.
  void publish(std::uint32_t channel, std::uint64_t log_time_ns, const std::uint8_t* data,
               std::size_t size);
  // As publish, and kept as the channel's latched message: every later subscription to the
  // channel gets it first (a scene that is sent once, such as the seabed's mesh). A newer
  // latched message replaces it. Any thread.
  void publish_latched(std::uint32_t channel, std::uint64_t log_time_ns, const std::uint8_t* data,
                       std::size_t size);

  ServerStats stats() const;
  int port() const;  // the port listened on (after start)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rovsim::foxglove
