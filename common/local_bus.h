// In a container (rov_sim), a loop topic written by one of its own components reaches the
// container's readers by a direct call, not through Fast DDS (issue 19). Each Fast DDS hop inside
// one process cost about 4 µs of the loop's thread (a write with one reader, serialization,
// history and the reader's take), and a lockstep tick has a dozen of them: two thirds of the tick.
//
// The container declares, before it starts anything, which wire topics its components write
// (NodeSpec::loop_topics_written). On such a topic a reader of the container subscribes here
// and has no DDS reader of its own, so it hears only the container's writer: a second writer
// outside would have been dropped by its writer lock anyway (dds.accept_any_writer: true keeps
// a DDS reader as well, for the writers outside).
//
// The writer hands each sample to the subscribers here, and to DDS once a reader outside the
// container has been discovered on its topic (rov_monitor, a Cyclone DDS reader, a node in a
// process of its own); until then a write to DDS would only keep the writer's history, a third
// of a lockstep tick's work. So until then the writer keeps its last kWriterHistoryDepth samples
// itself, and when the first reader outside is discovered (the participant's discovery
// callback, which Fast DDS calls before it matches that reader) it writes them to DDS: the
// writer's history is then what it would have been, and a TRANSIENT_LOCAL reader outside gets
// it as from a process of its own, a VOLATILE one only what follows (outside_reader()).
//
// Each subscriber is called on the writer's thread, inside write(), as Fast DDS's intra-process
// delivery did, one call at a time (a recursive mutex per subscriber: a callback may write a
// sample that comes back to it on the same thread, as the lockstep plant's does).
#pragma once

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

#include "common/writer_lock.h"

namespace rovsim {

// What every topic's channel has, whatever its type: its writers and whether a reader outside
// the container has been discovered on it.
class LocalTopicBase {
 public:
  virtual ~LocalTopicBase() = default;

  // A writer of the container: `go_live` is called once a reader outside is discovered (at once
  // if one already has been), on the thread that discovers it. Returns its id.
  int add_writer(std::function<void()> go_live) {
    std::lock_guard<std::mutex> lock(writers_mutex_);
    const int id = next_writer_++;
    if (outside_) {
      go_live();
    } else {
      go_live_[id] = std::move(go_live);
    }
    ++writers_;
    return id;
  }
  void remove_writer(int id) {
    std::lock_guard<std::mutex> lock(writers_mutex_);
    go_live_.erase(id);
    --writers_;
  }
  // The container's writers of this topic that exist now (a reader's matched()).
  int writers() const { return writers_; }

  void outside_reader() {
    std::lock_guard<std::mutex> lock(writers_mutex_);
    if (outside_) return;
    outside_ = true;
    for (auto& [id, go_live] : go_live_) go_live();
    go_live_.clear();
  }

 private:
  std::mutex writers_mutex_;
  std::map<int, std::function<void()>> go_live_;
  int next_writer_ = 0;
  bool outside_ = false;
  std::atomic<int> writers_{0};
};

template <typename Sample>
class LocalTopic : public LocalTopicBase {
 public:
  using WriterId = WriterLock::WriterId;  // the writer's DDS GUID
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

 private:
  using List = std::vector<std::shared_ptr<Subscriber>>;
  std::mutex mutex_;  // subscribe/unsubscribe, one at a time
  std::shared_ptr<const List> subscribers_ = std::make_shared<const List>();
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

  // The shared participant's discovery callback: a reader of another participant on
  // `wire_topic` (see the top). Its writers go live; a writer made later starts live.
  void outside_reader(int domain, const std::string& wire_topic) {
    std::shared_ptr<LocalTopicBase> channel;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (declared_.count({domain, wire_topic}) == 0) return;
      outside_.insert({domain, wire_topic});
      const auto it = topics_.find({domain, wire_topic});
      if (it != topics_.end()) channel = it->second.channel;
    }
    if (channel != nullptr) channel->outside_reader();
  }

  // The topic's channel, created on first use; the same one for every caller with the type.
  template <typename Sample>
  std::shared_ptr<LocalTopic<Sample>> topic(int domain, const std::string& wire_topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& entry = topics_[{domain, wire_topic}];
    if (entry.channel == nullptr) {
      entry.channel = std::make_shared<LocalTopic<Sample>>();
      entry.type = std::type_index(typeid(Sample));
      if (outside_.count({domain, wire_topic}) > 0) entry.channel->outside_reader();
    }
    if (entry.type != std::type_index(typeid(Sample))) {
      throw std::logic_error("local topic " + wire_topic + " used with two types");
    }
    return std::static_pointer_cast<LocalTopic<Sample>>(entry.channel);
  }

 private:
  using Key = std::pair<int, std::string>;
  struct Entry {
    std::shared_ptr<LocalTopicBase> channel;
    std::type_index type = std::type_index(typeid(void));
  };
  mutable std::mutex mutex_;
  std::set<Key> declared_;
  std::set<Key> outside_;  // read outside the container
  std::map<Key, Entry> topics_;
};

}  // namespace rovsim
