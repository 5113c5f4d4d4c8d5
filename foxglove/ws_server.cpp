#include "foxglove/ws_server.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <stdexcept>

#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "foxglove/client_session.h"
#include "foxglove/frame_queue.h"

namespace rovsim::foxglove {

namespace {
using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;
// [ms] how often the server's thread retries clients whose socket was full.
constexpr int kRetryPeriodMs = 10;
}  // namespace

struct Client {
  explicit Client(Handle h, std::size_t queue_frames) : handle(std::move(h)), queue(queue_frames) {}
  Handle handle;
  std::mutex mutex;  // session and queue
  ClientSession session;
  FrameQueue queue;
  std::atomic<bool> wake_pending{false};
};

struct WsServer::Impl {
  ServerOptions options;
  PublishHandler on_publish;
  Server server;
  std::thread thread;
  std::unique_ptr<asio::steady_timer> retry_timer;
  bool started = false;
  bool stopped = false;

  mutable std::mutex channels_mutex;
  std::vector<Channel> channels;
  std::mutex latched_mutex;
  std::map<std::uint32_t, std::pair<std::uint64_t, std::string>> latched;  // channel → message
  mutable std::mutex clients_mutex;
  std::map<Handle, std::shared_ptr<Client>, std::owner_less<Handle>> clients;
  std::atomic<std::uint64_t> frames_queued{0};
  std::atomic<std::uint64_t> dropped_by_gone{0};  // of clients that have closed
  std::atomic<std::uint64_t> publish_refused{0};
  int bound_port = 0;

  bool channel_exists(std::uint32_t id) {
    std::lock_guard<std::mutex> lock(channels_mutex);
    return id >= 1 && id <= channels.size();
  }

  void send_text(const Handle& h, const std::string& text) {
    websocketpp::lib::error_code ec;
    server.send(h, text, websocketpp::frame::opcode::text, ec);
  }

  void on_open(Handle h) {
    auto client = std::make_shared<Client>(h, options.queue_frames);
    send_text(h, server_info_json(
                     options.name, {"clientPublish"}, {"json"},
                     std::to_string(std::chrono::system_clock::now().time_since_epoch().count())));
    {
      std::lock_guard<std::mutex> lock(channels_mutex);
      if (!channels.empty()) send_text(h, advertise_json(channels));
    }
    std::lock_guard<std::mutex> lock(clients_mutex);
    clients[h] = client;
  }

  void on_close(Handle h) {
    std::lock_guard<std::mutex> lock(clients_mutex);
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    {
      std::lock_guard<std::mutex> client_lock(it->second->mutex);
      dropped_by_gone += it->second->queue.dropped();
    }
    clients.erase(it);
  }

  std::shared_ptr<Client> client_of(const Handle& h) {
    std::lock_guard<std::mutex> lock(clients_mutex);
    const auto it = clients.find(h);
    return it == clients.end() ? nullptr : it->second;
  }

  void on_message(Handle h, Server::message_ptr message) {
    const std::shared_ptr<Client> client = client_of(h);
    if (!client) return;
    if (message->get_opcode() == websocketpp::frame::opcode::text) {
      const ClientMessage parsed = parse_client_message(message->get_payload());
      std::vector<std::string> problems;
      bool queued = false;
      {
        std::lock_guard<std::mutex> lock(client->mutex);
        problems =
            client->session.apply(parsed, [this](std::uint32_t id) { return channel_exists(id); });
        if (parsed.op == ClientMessage::Op::kSubscribe) queued = queue_latched(*client, parsed);
      }
      for (const std::string& p : problems) send_text(h, status_json(StatusLevel::kWarning, p));
      if (queued && !client->wake_pending.exchange(true)) drain(client);
      return;
    }
    const std::string& payload = message->get_payload();
    const ClientData data =
        parse_client_data(reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size());
    std::string refused = data.error;
    if (data.valid) {
      std::optional<ClientChannel> channel;
      {
        std::lock_guard<std::mutex> lock(client->mutex);
        channel = client->session.client_channel(data.channel_id);
      }
      refused = channel ? on_publish(*channel, data.payload, data.size)
                        : "no client channel " + std::to_string(data.channel_id) + " advertised";
    }
    if (!refused.empty()) {
      ++publish_refused;
      send_text(h, status_json(StatusLevel::kError, refused));
    }
  }

  // The latched messages of the channels `subscribe` subscribed to, into the client's queue
  // (its mutex held). True if any was queued.
  bool queue_latched(Client& client, const ClientMessage& subscribe) {
    bool queued = false;
    std::lock_guard<std::mutex> lock(latched_mutex);
    for (const auto& [subscription, channel] : subscribe.subscriptions) {
      const auto it = latched.find(channel);
      if (it == latched.end()) continue;
      const std::vector<std::uint32_t>& subscribed = client.session.subscriptions_of(channel);
      if (std::find(subscribed.begin(), subscribed.end(), subscription) == subscribed.end()) {
        continue;  // refused (a warning went back)
      }
      const std::string& data = it->second.second;
      message_data_frame(subscription, it->second.first,
                         reinterpret_cast<const std::uint8_t*>(data.data()), data.size(),
                         client.queue.push());
      ++frames_queued;
      queued = true;
    }
    return queued;
  }

  // On the server's thread: hands the client's queued frames to its socket while it has room.
  void drain(const std::shared_ptr<Client>& client) {
    websocketpp::lib::error_code ec;
    Server::connection_ptr connection = server.get_con_from_hdl(client->handle, ec);
    if (ec || connection->get_state() != websocketpp::session::state::open) return;
    std::string frame;
    for (;;) {
      if (connection->get_buffered_amount() >= options.send_buffer_bytes) return;  // retried
      {
        std::lock_guard<std::mutex> lock(client->mutex);
        if (client->queue.empty()) {
          client->wake_pending = false;
          return;
        }
        frame.swap(client->queue.front());
        client->queue.release_front();
      }
      connection->send(frame, websocketpp::frame::opcode::binary);
    }
  }

  void retry_all() {
    std::vector<std::shared_ptr<Client>> waiting;
    {
      std::lock_guard<std::mutex> lock(clients_mutex);
      for (auto& [h, client] : clients) {
        if (client->wake_pending) waiting.push_back(client);
      }
    }
    for (const auto& client : waiting) drain(client);
    retry_timer->expires_after(std::chrono::milliseconds(kRetryPeriodMs));
    retry_timer->async_wait([this](const std::error_code& ec) {
      if (!ec) retry_all();
    });
  }
};

WsServer::WsServer(ServerOptions options, PublishHandler on_publish) : impl_(new Impl) {
  impl_->options = std::move(options);
  impl_->on_publish = std::move(on_publish);
  Server& s = impl_->server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
  Impl* impl = impl_.get();
  s.set_validate_handler([impl](Handle h) {
    websocketpp::lib::error_code ec;
    Server::connection_ptr c = impl->server.get_con_from_hdl(h, ec);
    if (ec) return false;
    for (const std::string& p : c->get_requested_subprotocols()) {
      if (p == kSubprotocol) {
        c->select_subprotocol(kSubprotocol);
        return true;
      }
    }
    c->set_status(websocketpp::http::status_code::bad_request);
    return false;  // a client that asks for no foxglove.websocket.v1 is refused
  });
  s.set_open_handler([impl](Handle h) { impl->on_open(h); });
  s.set_close_handler([impl](Handle h) { impl->on_close(h); });
  s.set_fail_handler([impl](Handle h) { impl->on_close(h); });
  s.set_message_handler([impl](Handle h, Server::message_ptr m) { impl->on_message(h, m); });
}

WsServer::~WsServer() {
  stop();
}

void WsServer::start() {
  Impl& impl = *impl_;
  websocketpp::lib::error_code ec;
  const asio::ip::address address = asio::ip::make_address(impl.options.address, ec);
  if (ec) throw std::runtime_error("not an IP address: " + impl.options.address);
  impl.server.listen(
      asio::ip::tcp::endpoint(address, static_cast<unsigned short>(impl.options.port)), ec);
  if (ec) {
    throw std::runtime_error("cannot listen on " + impl.options.address + ":" +
                             std::to_string(impl.options.port) + ": " + ec.message());
  }
  impl.server.start_accept(ec);
  if (ec) throw std::runtime_error("cannot accept connections: " + ec.message());
  asio::ip::tcp::endpoint local = impl.server.get_local_endpoint(ec);
  impl.bound_port = ec ? impl.options.port : local.port();
  impl.retry_timer = std::make_unique<asio::steady_timer>(impl.server.get_io_service());
  impl.retry_all();
  impl.started = true;
  impl.thread = std::thread([this] { impl_->server.run(); });
}

void WsServer::stop() {
  Impl& impl = *impl_;
  if (!impl.started || impl.stopped) return;
  impl.stopped = true;
  asio::post(impl.server.get_io_service(), [&impl] {
    websocketpp::lib::error_code ec;
    impl.server.stop_listening(ec);
    impl.retry_timer->cancel();
    std::lock_guard<std::mutex> lock(impl.clients_mutex);
    for (auto& [h, client] : impl.clients) {
      impl.server.close(h, websocketpp::close::status::going_away, "server stopping", ec);
    }
  });
  // A client that never answers the close handshake must not hold the stop.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  impl.server.stop();
  impl.thread.join();
}

std::uint32_t WsServer::add_channel(Channel channel) {
  Impl& impl = *impl_;
  {
    std::lock_guard<std::mutex> lock(impl.channels_mutex);
    channel.id = static_cast<std::uint32_t>(impl.channels.size() + 1);
    impl.channels.push_back(channel);
  }
  if (impl.started) {
    const std::string text = advertise_json({channel});
    asio::post(impl.server.get_io_service(), [&impl, text] {
      std::lock_guard<std::mutex> lock(impl.clients_mutex);
      for (auto& [h, client] : impl.clients) impl.send_text(h, text);
    });
  }
  return channel.id;
}

void WsServer::publish(std::uint32_t channel, std::uint64_t log_time_ns, const std::uint8_t* data,
                       std::size_t size) {
  Impl& impl = *impl_;
  std::lock_guard<std::mutex> lock(impl.clients_mutex);
  for (auto& [h, client] : impl.clients) {
    bool queued = false;
    {
      std::lock_guard<std::mutex> client_lock(client->mutex);
      for (std::uint32_t subscription : client->session.subscriptions_of(channel)) {
        message_data_frame(subscription, log_time_ns, data, size, client->queue.push());
        queued = true;
        ++impl.frames_queued;
      }
    }
    if (queued && !client->wake_pending.exchange(true)) {
      std::shared_ptr<Client> c = client;
      asio::post(impl.server.get_io_service(), [&impl, c] { impl.drain(c); });
    }
  }
}

void WsServer::publish_latched(std::uint32_t channel, std::uint64_t log_time_ns,
                               const std::uint8_t* data, std::size_t size) {
  {
    std::lock_guard<std::mutex> lock(impl_->latched_mutex);
    impl_->latched[channel] = {log_time_ns, std::string(reinterpret_cast<const char*>(data), size)};
  }
  publish(channel, log_time_ns, data, size);
}

ServerStats WsServer::stats() const {
  const Impl& impl = *impl_;
  ServerStats s;
  s.frames_queued = impl.frames_queued;
  s.frames_dropped = impl.dropped_by_gone;
  s.publish_refused = impl.publish_refused;
  std::lock_guard<std::mutex> lock(impl.clients_mutex);
  s.clients = impl.clients.size();
  for (const auto& [h, client] : impl.clients) {
    std::lock_guard<std::mutex> client_lock(client->mutex);
    s.frames_dropped += client->queue.dropped();
  }
  return s;
}

int WsServer::port() const {
  return impl_->bound_port;
}

}  // namespace rovsim::foxglove
