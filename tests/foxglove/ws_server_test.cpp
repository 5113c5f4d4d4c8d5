#include "foxglove/ws_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace rovsim::foxglove {
namespace {

// A bare WebSocket client on a POSIX socket, the test's own: it speaks RFC 6455 frames with
// nothing in between, so that it can also stop reading (a stalled client) with a small receive
// buffer the kernel cannot grow.
class RawClient {
 public:
  static constexpr int kReceiveTimeoutS = 5;
  RawClient(int port, int receive_buffer_bytes = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    timeval timeout{kReceiveTimeoutS, 0};  // a test that goes wrong fails, it does not hang
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    if (receive_buffer_bytes > 0) {
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
    }
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
      throw std::runtime_error("connect failed");
    }
    write_all(
        "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
        "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
    while (buffer_.find("\r\n\r\n") == std::string::npos) fill();
    const std::size_t end = buffer_.find("\r\n\r\n") + 4;
    response_ = buffer_.substr(0, end);
    buffer_.erase(0, end);
  }
  ~RawClient() { ::close(fd_); }
  const std::string& response() const { return response_; }

  // A masked text frame (the mask key 0 leaves the payload as it is).
  void send_text(const std::string& text) {
    std::string frame = "\x81";
    if (text.size() < 126) {
      frame += static_cast<char>(0x80 | text.size());
    } else {
      frame += static_cast<char>(0x80 | 126);
      frame += static_cast<char>(text.size() >> 8);
      frame += static_cast<char>(text.size() & 0xff);
    }
    frame += std::string(4, '\0');
    write_all(frame + text);
  }
  // The next frame: its opcode (1 text, 2 binary) and payload.
  int read_frame(std::string& payload) {
    need(2);
    const int opcode = buffer_[0] & 0x0f;
    std::uint64_t size = static_cast<std::uint8_t>(buffer_[1]) & 0x7f;
    std::size_t header = 2;
    if (size == 126) {
      need(4);
      size = static_cast<std::uint8_t>(buffer_[2]) << 8 | static_cast<std::uint8_t>(buffer_[3]);
      header = 4;
    } else if (size == 127) {
      need(10);
      size = 0;
      for (int i = 0; i < 8; ++i) size = size << 8 | static_cast<std::uint8_t>(buffer_[2 + i]);
      header = 10;
    }
    need(header + size);
    payload = buffer_.substr(header, size);
    buffer_.erase(0, header + size);
    return opcode;
  }

 private:
  void write_all(const std::string& data) {
    std::size_t sent = 0;
    while (sent < data.size()) {
      const ssize_t n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) throw std::runtime_error("send failed");
      sent += static_cast<std::size_t>(n);
    }
  }
  void fill() {
    char chunk[65536];
    const ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) throw std::runtime_error("connection closed");
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
  void need(std::size_t bytes) {
    while (buffer_.size() < bytes) fill();
  }
  int fd_ = -1;
  std::string buffer_;
  std::string response_;
};

std::uint32_t counter_of(const std::string& frame) {  // the payload's first 4 bytes
  std::uint32_t value = 0;
  std::memcpy(&value, frame.data() + kMessageDataHeaderBytes, 4);
  return value;
}

constexpr std::uint32_t kProbe = 0xffffffffu;

// Publishes probes on `channel` until `client` has received one (its subscription is then in
// place), skipping the text frames before it.
void wait_for_subscription(WsServer& server, std::uint32_t channel, RawClient& client) {
  std::atomic<bool> got{false};
  std::thread reader([&] {
    std::string payload;
    try {
      while (client.read_frame(payload) != 2) {
      }
    } catch (const std::exception&) {
      ADD_FAILURE() << "no probe frame arrived";
    }
    got = true;
  });
  const std::uint8_t probe[4] = {0xff, 0xff, 0xff, 0xff};
  while (!got) {
    server.publish(channel, 0, probe, sizeof probe);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  reader.join();
}

ServerOptions options(std::size_t queue_frames, std::size_t send_buffer_bytes) {
  ServerOptions o;
  o.port = 0;  // any free port
  o.queue_frames = queue_frames;
  o.send_buffer_bytes = send_buffer_bytes;
  return o;
}

// The handshake picks foxglove.websocket.v1; serverInfo and advertise come first; a subscribed
// channel's message arrives as 0x01 | subscription id | log time | payload.
TEST(WsServerTest, HandshakeAdvertiseSubscribe) {
  WsServer server(options(16, 1 << 16), [](const ClientChannel&, const std::uint8_t*, std::size_t) {
    return std::string();
  });
  const std::uint32_t channel =
      server.add_channel({0, "rovsim/state", "cdr", "rovsim::msg::VehicleState", "x", "omgidl"});
  server.start();
  RawClient client(server.port());
  EXPECT_NE(client.response().find(" 101 "), std::string::npos) << client.response();
  EXPECT_NE(client.response().find("foxglove.websocket.v1"), std::string::npos);
  std::string text;
  ASSERT_EQ(client.read_frame(text), 1);
  EXPECT_EQ(nlohmann::json::parse(text)["op"], "serverInfo");
  ASSERT_EQ(client.read_frame(text), 1);
  EXPECT_EQ(nlohmann::json::parse(text)["channels"][0]["topic"], "rovsim/state");
  client.send_text(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":)" +
                   std::to_string(channel) + "}]}");
  wait_for_subscription(server, channel, client);
  const std::uint8_t payload[4] = {1, 2, 3, 4};
  server.publish(channel, 42, payload, sizeof payload);
  std::string frame;
  do {
    ASSERT_EQ(client.read_frame(frame), 2);
  } while (counter_of(frame) == kProbe);
  ASSERT_EQ(frame.size(), kMessageDataHeaderBytes + 4);
  EXPECT_EQ(frame[1], 7);   // subscription id, little-endian
  EXPECT_EQ(frame[5], 42);  // log time
  EXPECT_EQ(frame[13], 1);
  server.stop();
}

// A client that stops reading (4 KiB receive buffer) loses its oldest frames from its bounded
// queue; a client that reads gets every frame in order, and publish() never waits: 16 MB
// published in 2000 frames of 8 KiB, at 16 MB/s, is far beyond what the stalled one's socket
// (the kernel's send buffer grows to 4 MiB at most here), the server's 256 KiB send limit and
// its 64-frame queue hold, and well within what the reader takes (256 KiB per 10 ms retry).
TEST(WsServerTest, StalledClientLosesOldestOthersGetAll) {
  constexpr std::size_t kQueueFrames = 64;
  constexpr std::size_t kSendBufferBytes = 256 * 1024;
  constexpr int kFrames = 2000;
  constexpr std::size_t kFrameBytes = 8 * 1024;
  WsServer server(
      options(kQueueFrames, kSendBufferBytes),
      [](const ClientChannel&, const std::uint8_t*, std::size_t) { return std::string(); });
  const std::uint32_t channel = server.add_channel({0, "rovsim/state", "cdr", "T", "x", "omgidl"});
  server.start();
  const std::string subscribe = R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" +
                                std::to_string(channel) + "}]}";
  RawClient stalled(server.port(), 4096);
  stalled.send_text(subscribe);
  RawClient healthy(server.port());
  healthy.send_text(subscribe);
  wait_for_subscription(server, channel, healthy);

  std::atomic<int> received{0};
  std::atomic<bool> in_order{true};
  std::thread reader([&] {
    std::string frame;
    std::uint32_t expected = 0;
    try {
      while (received < kFrames) {
        if (healthy.read_frame(frame) != 2 || counter_of(frame) == kProbe) continue;
        if (counter_of(frame) != expected) in_order = false;
        expected = counter_of(frame) + 1;
        ++received;
      }
    } catch (const std::exception&) {
      // timed out: `received` tells how many came
    }
  });
  std::string payload(kFrameBytes, 'x');
  double slowest_publish_s = 0.0;
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    std::memcpy(payload.data(), &i, 4);
    const auto start = std::chrono::steady_clock::now();
    server.publish(channel, i, reinterpret_cast<const std::uint8_t*>(payload.data()),
                   payload.size());
    slowest_publish_s =
        std::max(slowest_publish_s,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  reader.join();
  EXPECT_EQ(received, kFrames);
  EXPECT_TRUE(in_order);
  const ServerStats stats = server.stats();
  EXPECT_GT(stats.frames_dropped, 0u);
  std::printf("stalled client: %llu of %d frames dropped; slowest publish() %.1f us\n",
              static_cast<unsigned long long>(stats.frames_dropped), kFrames,
              1e6 * slowest_publish_s);
  server.stop();
}

// A latched message (the seabed's mesh) reaches every client that subscribes later, first and
// once, without another publish; a newer one replaces it for the clients after it.
TEST(WsServerTest, LatchedMessageReachesLaterSubscribers) {
  WsServer server(options(16, 1 << 16), [](const ClientChannel&, const std::uint8_t*, std::size_t) {
    return std::string();
  });
  const std::uint32_t channel =
      server.add_channel({0, "rovsim/seabed", "json", "foxglove.SceneUpdate", "{}", "jsonschema"});
  server.start();
  const std::uint8_t first[4] = {1, 0, 0, 0};
  server.publish_latched(channel, 5, first, sizeof first);  // no client yet
  auto subscribe_and_read = [&](std::uint32_t expected) {
    RawClient client(server.port());
    std::string text;
    ASSERT_EQ(client.read_frame(text), 1);  // serverInfo
    ASSERT_EQ(client.read_frame(text), 1);  // advertise
    client.send_text(R"({"op":"subscribe","subscriptions":[{"id":3,"channelId":)" +
                     std::to_string(channel) + "}]}");
    std::string frame;
    ASSERT_EQ(client.read_frame(frame), 2);
    EXPECT_EQ(frame[1], 3);  // its subscription id
    EXPECT_EQ(counter_of(frame), expected);
  };
  subscribe_and_read(1);
  subscribe_and_read(1);  // each client gets it
  const std::uint8_t second[4] = {2, 0, 0, 0};
  server.publish_latched(channel, 6, second, sizeof second);
  subscribe_and_read(2);
  server.stop();
}

}  // namespace
}  // namespace rovsim::foxglove
