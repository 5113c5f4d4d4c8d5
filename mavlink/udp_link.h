// The UDP socket of rov_mavlink, as ArduSub SITL and BlueOS speak MAVLink: one socket bound to
// address:port, telemetry sent to the configured ground station (QGroundControl listens on
// 127.0.0.1:14550) and to every peer that has sent a datagram, each answered from this socket.
// Non-blocking: poll() reads what is waiting. POSIX sockets, no DDS.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace rovsim::mavlink {

struct Peer {
  sockaddr_in address{};
  double last_heard = 0.0;  // [s]; the configured ground station: never expires
  bool configured = false;
  std::string text() const;  // "127.0.0.1:14550"
};

struct UdpSettings {
  std::string address = "127.0.0.1";
  int port = 14555;
  std::string gcs_address = "127.0.0.1";
  int gcs_port = 14550;
  int max_peers = 8;
  double peer_timeout_s = 10.0;
  int receive_buffer_bytes = 1 << 20;
};

class UdpLink {
 public:
  // Binds; throws std::runtime_error naming the address and the system's reason.
  explicit UdpLink(const UdpSettings& settings);
  ~UdpLink();
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  // Reads at most `max_datagrams` waiting datagrams: each to `on_datagram` with its sender as
  // the reply target; a datagram larger than `max_size` goes to `on_oversized` instead, unread.
  // A sender becomes a peer (sent the telemetry) only when `on_datagram` says its datagram held
  // a good frame: garbage from an address does not win it the streams.
  using Reply = std::function<void(const std::uint8_t*, std::size_t)>;
  void poll(double now, int max_datagrams, std::size_t max_size,
            const std::function<bool(const std::uint8_t*, std::size_t, const Reply&)>& on_datagram,
            const std::function<void()>& on_oversized);
  // To every live peer (the configured ground station included).
  void broadcast(const std::uint8_t* data, std::size_t size, double now);

  int port() const { return port_; }  // the bound port (the configured one, or the system's)
  const std::vector<Peer>& peers() const { return peers_; }
  std::uint64_t send_errors() const { return send_errors_; }

 private:
  void heard(const sockaddr_in& from, double now);
  void send_to(const sockaddr_in& to, const std::uint8_t* data, std::size_t size);

  UdpSettings settings_;
  int fd_ = -1;
  int port_ = 0;
  std::vector<Peer> peers_;
  std::vector<std::uint8_t> buffer_;
  std::uint64_t send_errors_ = 0;
};

}  // namespace rovsim::mavlink
