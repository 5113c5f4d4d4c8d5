// In a container (rov_sim), a loop topic written by one of its own components reaches the
// container's readers by a direct call, not through Fast DDS (issue 19). Each Fast DDS hop inside
// one process cost about 4 µs of the loop's thread (a write with one reader, serialization,
// history and the reader's take), and a lockstep tick has a dozen of them: two thirds of the tick.
//
// The container declares, before it starts anything, which wire topics its components write
// (NodeSpec::loop_topics_written). On such a topic a reader of the container subscribes here
// and has no DDS reader of its own, so it hears only the container's writer: a second writer
// outside would have been dropped by its writer lock anyway (dds.accept_any_writer: true keeps
// a DDS reader as well, for the writers outside). The writer still writes every sample to DDS,
// with its usual QoS and history, for the readers outside (rov_monitor, a Cyclone DDS reader,
// a node in a process of its own), and hands it to the subscribers here first.
//
// Each subscriber is called on the writer's thread, inside write(), as Fast DDS's intra-process
// delivery did, one call at a time (a recursive mutex per subscriber: a callback may write a
// sample that comes back to it on the same thread, as the lockstep plant's does).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

namespace rovsim {

template <typename Sample>
class LocalTopic {
 public:
  using WriterId = std::array<std::uint8_t, 16>;  // the writer's DDS GUID
  using Deliver = std::function<void(const Sample&, const WriterId&)>;

  // One subscriber; unsubscribe() before what its callback uses goes away.
  struct Subscriber {
    std::recursive_mutex mutex;  // held while its callback runs
    Deliver deliver;             // empty once unsubscribed
  };

  std::shared_ptr<Subscriber> subscribe(Deliver deliver) {
    auto subscriber = std::make_shared<Subscriber>();
    subscriber->deliver = std::move(deliver);
    std::lock_guard<std::mutex> lock(mutex_);
    auto next = std::make_shared<List>(*std::atomic_load(&subscribers_));
    next->push_back(subscriber);
    std::atomic_store(&subscribers_, std::shared_ptr<const List>(std::move(next)));
    return subscriber;
  }
  // Returns once no call to it is running (unless on this very thread, inside its callback).
  void unsubscribe(const std::shared_ptr<Subscriber>& subscriber) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto next = std::make_shared<List>();
      for (const auto& s : *std::atomic_load(&subscribers_)) {
        if (s != subscriber) next->push_back(s);
      }
      std::atomic_store(&subscribers_, std::shared_ptr<const List>(std::move(next)));
    }
    std::lock_guard<std::recursive_mutex> calls(subscriber->mutex);
    subscriber->deliver = nullptr;
  }

  void publish(const Sample& sample, const WriterId& writer) const {
    const std::shared_ptr<const List> list = std::atomic_load(&subscribers_);
    for (const auto& s : *list) {
      std::lock_guard<std::recursive_mutex> calls(s->mutex);
      if (s->deliver) s->deliver(sample, writer);
    }
  }

  // The container's writers of this topic that exist now (a reader's matched()).
  void add_writer() { ++writers_; }
  void remove_writer() { --writers_; }
  int writers() const { return writers_; }

 private:
  using List = std::vector<std::shared_ptr<Subscriber>>;
  std::mutex mutex_;  // subscribe/unsubscribe, one at a time
  std::shared_ptr<const List> subscribers_ = std::make_shared<const List>();
  std::atomic<int> writers_{0};
};

class LocalBus {
 public:
  static LocalBus& instance() {
    static LocalBus bus;
    return bus;
  }

  // The container: a component of this process writes `wire_topic` on `domain`.
  void declare_local_writer(int domain, const std::string& wire_topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    declared_.insert({domain, wire_topic});
  }
  bool has_local_writer(int domain, const std::string& wire_topic) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return declared_.count({domain, wire_topic}) > 0;
  }

  // The topic's channel, created on first use; the same one for every caller with the type.
  template <typename Sample>
  std::shared_ptr<LocalTopic<Sample>> topic(int domain, const std::string& wire_topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& entry = topics_[{domain, wire_topic}];
    if (entry.channel == nullptr) {
      entry.channel = std::make_shared<LocalTopic<Sample>>();
      entry.type = std::type_index(typeid(Sample));
    }
    if (entry.type != std::type_index(typeid(Sample))) {
      throw std::logic_error("local topic " + wire_topic + " used with two types");
    }
    return std::static_pointer_cast<LocalTopic<Sample>>(entry.channel);
  }

 private:
  using Key = std::pair<int, std::string>;
  struct Entry {
    std::shared_ptr<void> channel;
    std::type_index type = std::type_index(typeid(void));
  };
  mutable std::mutex mutex_;
  std::set<Key> declared_;
  std::map<Key, Entry> topics_;
};

}  // namespace rovsim
