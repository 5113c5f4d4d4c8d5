#include "mavlink/udp_link.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rovsim::mavlink {

namespace {
sockaddr_in make_address(const std::string& address, int port, const char* what) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    throw std::runtime_error(std::string(what) + " '" + address + "' is not an IPv4 address");
  }
  return a;
}
bool same(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}
}  // namespace

std::string Peer::text() const {
  char ip[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &address.sin_addr, ip, sizeof(ip));
  return std::string(ip) + ":" + std::to_string(ntohs(address.sin_port));
}

UdpLink::UdpLink(const UdpSettings& settings) : settings_(settings), buffer_(65536) {
  const sockaddr_in local = make_address(settings.address, settings.port, "address");
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
  const int size = settings.receive_buffer_bytes;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof(size));  // best effort (rmem_max caps it)
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error("cannot bind UDP " + settings.address + ":" +
                             std::to_string(settings.port) + ": " + why);
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
  Peer gcs;
  gcs.address = make_address(settings.gcs_address, settings.gcs_port, "gcs_address");
  gcs.configured = true;
  peers_.push_back(gcs);
}

UdpLink::~UdpLink() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpLink::heard(const sockaddr_in& from, double now) {
  for (Peer& p : peers_) {
    if (same(p.address, from)) {
      p.last_heard = now;
      return;
    }
  }
  // A new peer; when full, the learned peer heard longest ago makes room.
  const int learned = static_cast<int>(
      std::count_if(peers_.begin(), peers_.end(), [](const Peer& p) { return !p.configured; }));
  if (learned >= settings_.max_peers) {
    auto oldest = peers_.end();
    for (auto it = peers_.begin(); it != peers_.end(); ++it) {
      if (!it->configured && (oldest == peers_.end() || it->last_heard < oldest->last_heard)) {
        oldest = it;
      }
    }
    if (oldest != peers_.end()) peers_.erase(oldest);
  }
  Peer p;
  p.address = from;
  p.last_heard = now;
  peers_.push_back(p);
}

void UdpLink::send_to(const sockaddr_in& to, const std::uint8_t* data, std::size_t size) {
  if (::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&to), sizeof(to)) < 0) {
    ++send_errors_;  // e.g. ECONNREFUSED of an earlier datagram to a closed port: no matter
  }
}

void UdpLink::poll(
    double now, int max_datagrams, std::size_t max_size,
    const std::function<bool(const std::uint8_t*, std::size_t, const Reply&)>& on_datagram,
    const std::function<void()>& on_oversized) {
  for (int i = 0; i < max_datagrams; ++i) {
    sockaddr_in from{};
    socklen_t length = sizeof(from);
    // MSG_TRUNC: the datagram's real length, even when longer than the buffer.
    const ssize_t n = ::recvfrom(fd_, buffer_.data(), buffer_.size(), MSG_TRUNC,
                                 reinterpret_cast<sockaddr*>(&from), &length);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return;
      continue;  // ECONNREFUSED and the like, reported for an earlier send: next datagram
    }
    if (static_cast<std::size_t>(n) > max_size) {
      on_oversized();
      continue;  // not a peer worth answering on its own evidence
    }
    const Reply reply = [this, from](const std::uint8_t* data, std::size_t size) {
      send_to(from, data, size);
    };
    if (on_datagram(buffer_.data(), static_cast<std::size_t>(n), reply)) heard(from, now);
  }
}

void UdpLink::broadcast(const std::uint8_t* data, std::size_t size, double now) {
  peers_.erase(std::remove_if(peers_.begin(), peers_.end(),
                              [&](const Peer& p) {
                                return !p.configured &&
                                       now - p.last_heard > settings_.peer_timeout_s;
                              }),
               peers_.end());
  for (const Peer& p : peers_) send_to(p.address, data, size);
}

}  // namespace rovsim::mavlink
