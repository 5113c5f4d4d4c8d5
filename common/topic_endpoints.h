// Typed DDS writers and readers with the QoS of DESIGN.md §1.
//
//   TopicQos::kLoop     reader KEEP_LAST 1, VOLATILE: control-loop inputs, the latest sample is
//                       all a node wants
//   TopicQos::kLatched  reader RELIABLE, KEEP_LAST 1, TRANSIENT_LOCAL: commands and configuration,
//                       a late joiner gets the last sample per key
//   TopicQos::kRecord   reader KEEP_ALL, TRANSIENT_LOCAL: the monitor, which records every sample
//                       from the first, with what it missed before it matched taken from the
//                       writers' history (VOLATILE lost the first states, 11 in one fresh-clone
//                       run; the price: it does not match a foreign VOLATILE writer, which the
//                       loop's own readers still reject)
//   TopicQos::kRecordVolatile  reader KEEP_ALL, VOLATILE: a recorder's second reader of a topic,
//                       for a writer that offers only VOLATILE (a kRecord reader reports it as
//                       refused_writer_durability()): it matches every writer, and skips the
//                       samples of those the topic's kRecord reader has matched (given at
//                       construction, so that it never delivers a sample twice); DDS only, never
//                       the local bus. The writers of one participant's readers are matched in the
//                       readers' creation order, so the kRecord reader, created first, has matched
//                       a writer before this one can hear it.
//   TopicQos::kView     reader BEST_EFFORT, VOLATILE, KEEP_LAST kViewReaderDepth: a live view
//                       (rov_foxglove) that must cost the loop's writers nothing beyond the
//                       datagram: no acknowledgements, no repairs, no history kept for it. It
//                       keeps every writer's samples (no writer lock).
// Writers are RELIABLE, TRANSIENT_LOCAL and keep the last kWriterHistoryDepth samples (1 for
// kLatched): a recorder that falls behind, or matches a moment after the loop started, gets
// the samples it missed from that history instead of silently skipping them. A loop reader
// (VOLATILE, depth 1) is not affected.
//
// Data-sharing (dds.data_sharing, off by default; DdsParticipant::data_sharing()). The loop
// topics' writers and readers on this host share memory: a write puts the sample in the
// writer's pool in /dev/shm and wakes each reader, with no datagram and no copy (Fast DDS
// allows it for unkeyed, bounded types only: type_support() below). Their readers,
// the monitor's too, are then BEST_EFFORT and VOLATILE:
// - a RELIABLE data-sharing reader in Fast DDS 2.9 sends two ACKNACK datagrams per sample to the
//   writer's process (fixed only in 2.14), which costs more than the memory saves;
// - a TRANSIENT_LOCAL one lost its wake-ups in about one lockstep run in ten here (the samples
//   stayed in the pool until the next write); VOLATILE ones never did in 16 runs.
// A sample stays in the writer's pool until kWriterHistoryDepth more are written, so a reader
// that keeps up misses nothing; what a reader can miss is what was written before it matched.
// A lockstep plant holds t = 0 until its recorders have matched and asks again when an answer
// does not come (lockstep.resend_s); in real time the next sample follows within a period. An
// unkeyed peer that is not data-sharing (another vendor's, or a ROS 2 tool with
// dds.ros2_names) is served over UDP.
// A kRecord reader over data-sharing can take its samples in batches (take_in_batches(),
// common/reader_pacing.h): one wake-up of its thread per batch instead of one per sample.
//
// Readers drop and count samples of other vehicles (the first one logged), and samples that
// fail invalid_reason() (NaN, Inf, range) or the reader's own `check` (the vehicle's bounds,
// common/topics.h beyond_bounds()): such a sample never reaches the callback.
// A kLoop reader hears one writer (common/writer_lock.h): the samples of a second writer are
// dropped and counted, each such writer is logged once with its GUID, and after the source has
// been silent for `writer_release_s` (the node's failsafe timeout) the next writer takes over,
// logged too. dds.accept_any_writer: true lets every writer in. A kRecord reader keeps every
// writer's samples but tells them apart the same way: writers() says how many it heard.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <type_traits>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/dds_participant.h"
#include "common/local_bus.h"
#include "common/local_writers.h"
#include "common/log.h"
#include "common/reader_pacing.h"
#include "common/topics.h"
#include "common/writer_lock.h"

namespace rovsim {

enum class TopicQos { kLoop, kLatched, kRecord, kRecordVolatile, kView };

// Samples a kView reader holds for its callback (a burst of 0.3 s of the loop's 200 Hz state).
constexpr int kViewReaderDepth = 64;

// About 5 s of the loop at its default rates. In lockstep the plant never leads the slowest
// recorder by more than lockstep.recorder_lead_s (RecorderGate), well inside this history.
constexpr int kWriterHistoryDepth = 1024;
// [s] heartbeat period of loop writers (Fast DDS's default is 3 s).
constexpr double kLoopHeartbeatS = 0.05;
// [s] heartbeat period of TopicQos::kLatched writers (Fast DDS's default is 3 s).
constexpr double kLatchedHeartbeatS = 0.1;

namespace detail {
template <typename EntityQos>
void apply_qos(EntityQos& qos, bool transient_local, int depth, bool reliable = true) {
  using namespace eprosima::fastdds::dds;
  qos.reliability().kind = reliable ? RELIABLE_RELIABILITY_QOS : BEST_EFFORT_RELIABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.durability().kind =
      transient_local ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
}
// The five loop types, which data-sharing carries; commands and RecorderProgress keep their
// keys and go over UDP.
template <typename PubSubType>
constexpr bool kIsLoopType = std::is_same_v<PubSubType, msg::VehicleStatePubSubType> ||
                             std::is_same_v<PubSubType, msg::WrenchCommandPubSubType> ||
                             std::is_same_v<PubSubType, msg::ThrusterCommandPubSubType> ||
                             std::is_same_v<PubSubType, msg::DisturbancePubSubType> ||
                             std::is_same_v<PubSubType, msg::ControllerStatusPubSubType>;
// The loop's and the sensing topics' types: in a container they go by the local bus
// (common/local_bus.h) between its components.
template <typename PubSubType>
constexpr bool kIsLocalBusType =
    kIsLoopType<PubSubType> || std::is_same_v<PubSubType, msg::DvlSamplePubSubType> ||
    std::is_same_v<PubSubType, msg::DepthSamplePubSubType> ||
    std::is_same_v<PubSubType, msg::AhrsSamplePubSubType> ||
    std::is_same_v<PubSubType, msg::UsblSamplePubSubType> ||
    std::is_same_v<PubSubType, msg::NavStatePubSubType>;
// The local bus channel of `topic_name` when a component of this container writes it (its
// readers here then hear it on the bus), else nullptr. Never for kLatched, whose late joiners
// need the writer's DDS history.
template <typename PubSubType>
std::shared_ptr<LocalTopic<typename PubSubType::type>> local_channel(
    const DdsParticipant& participant, const std::string& topic_name, TopicQos qos) {
  if (!kIsLocalBusType<PubSubType> || !participant.shared() || qos == TopicQos::kLatched ||
      qos == TopicQos::kRecordVolatile) {
    return nullptr;
  }
  const std::string wire = participant.wire_name(topic_name);
  const int domain = participant.settings().domain_id;
  if (!LocalBus::instance().has_local_writer(domain, wire)) return nullptr;
  return LocalBus::instance().topic<typename PubSubType::type>(domain, wire);
}
inline WriterLock::WriterId writer_id(const eprosima::fastrtps::rtps::GUID_t& guid) {
  WriterLock::WriterId id;
  std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, id.begin());
  std::copy(guid.entityId.value, guid.entityId.value + 4, id.begin() + 12);
  return id;
}

// true: this participant carries PubSubType by data-sharing (unkeyed, best-effort readers).
template <typename PubSubType>
bool shares(const DdsParticipant& participant) {
  return participant.data_sharing() && kIsLoopType<PubSubType>;
}

// Data-sharing for the loop types' kLoop and kRecord endpoints when the participant allows it
// (header comment); ON rather than AUTO, so that a type that cannot be shared fails at creation
// instead of silently going best-effort over UDP. A kLatched reader of a loop type
// (rov_inject's echo of controller_status) is RELIABLE: it stays on UDP.
template <typename PubSubType, typename EntityQos>
void apply_data_sharing(EntityQos& qos, const DdsParticipant& participant, TopicQos topic_qos) {
  if (shares<PubSubType>(participant) && topic_qos != TopicQos::kLatched) {
    qos.data_sharing().on("");
  } else {
    qos.data_sharing().off();
  }
}
// fastddsgen 2.3 calls every type with an enum unbounded, which Fast DDS then refuses to share.
// Every rovsim type has a fixed maximal size (arrays and bounded strings only: the IDL drift
// check, tests/interop/decode/check_drift.mjs, refuses anything else), and the generated
// getMaxCdrSerializedSize() already gives it.
template <typename PubSubType>
class BoundedType : public PubSubType {
 public:
  bool is_bounded() const override { return true; }
};
// The type as fastddsgen made it, or, for a loop type with data-sharing, as BoundedType and
// unkeyed: Fast DDS shares only unkeyed types. (Unkeyed over UDP cost the five real-time
// processes 31 -> 36 % of a core here, so the IDL keeps its keys.) As with dds.ros2_names, a
// keyed and an unkeyed endpoint never match: every process of the loop and its tools
// (rov_monitor echo, rov_inject) need the same switch.
template <typename PubSubType>
eprosima::fastdds::dds::TypeSupport type_support(const DdsParticipant& participant) {
  if (shares<PubSubType>(participant)) {
    eprosima::fastdds::dds::TypeSupport type(new BoundedType<PubSubType>());
    type->m_isGetKeyDefined = false;
    return type;
  }
  return eprosima::fastdds::dds::TypeSupport(new PubSubType());
}
}  // namespace detail

template <typename PubSubType>
class TopicWriter : public eprosima::fastdds::dds::DataWriterListener {
 public:
  using Sample = typename PubSubType::type;

  TopicWriter(DdsParticipant& participant, const std::string& topic_name, TopicQos qos)
      : participant_(participant), vehicle_id_(participant.settings().vehicle_id) {
    using namespace eprosima::fastdds::dds;
    auto* topic = participant.topic(topic_name, detail::type_support<PubSubType>(participant));
    DataWriterQos writer_qos = participant.publisher()->get_default_datawriter_qos();
    detail::apply_qos(writer_qos, true, qos == TopicQos::kLatched ? 1 : kWriterHistoryDepth);
    detail::apply_data_sharing<PubSubType>(writer_qos, participant, qos);
    if (qos == TopicQos::kLatched) {
      // Commands are rare and their senders short-lived: a reader acknowledges a sample when a
      // heartbeat asks, and the default period is 3 s. Heartbeats go out only while a sample
      // is unacknowledged, so this costs nothing between commands.
      writer_qos.reliable_writer_qos().times.heartbeatPeriod =
          eprosima::fastrtps::Duration_t(kLatchedHeartbeatS);
    }
    if (qos != TopicQos::kLatched) {
      // Loop writers never block (KEEP_LAST: a write from a DDS callback that waited for
      // acknowledgements would stall the very thread that processes them). A sample a
      // recorder missed is repaired from the history when the next heartbeat shows the gap:
      // at lockstep speed the history lasts about 0.25 s, and heartbeats come five times as often.
      writer_qos.reliable_writer_qos().times.heartbeatPeriod =
          eprosima::fastrtps::Duration_t(kLoopHeartbeatS);
    }
    {
      const auto lock = participant.lock_endpoints();
      writer_ = participant.publisher()->create_datawriter(topic, writer_qos, this);
    }
    if (writer_ == nullptr) throw std::runtime_error("cannot create a writer on " + topic_name);
    LocalWriters::instance().add_writer(writer_->get_instance_handle());
    local_ = detail::local_channel<PubSubType>(participant, topic_name, qos);
    if (local_ != nullptr) {
      local_id_ = detail::writer_id(writer_->guid());
      local_writer_ = local_->add_writer([this] { go_live(); });
    } else {
      live_ = true;
    }
  }
  ~TopicWriter() override {
    if (local_ != nullptr) local_->remove_writer(local_writer_);
    writer_->set_listener(nullptr);
    LocalWriters::instance().remove_writer(writer_->get_instance_handle());
    const auto lock = participant_.lock_endpoints();
    participant_.publisher()->delete_datawriter(writer_);
  }
  TopicWriter(const TopicWriter&) = delete;
  TopicWriter& operator=(const TopicWriter&) = delete;

  // Fills vehicle_id, seq and source_time_ns; the caller sets sim_time and the payload.
  void write(Sample& sample) {
    sample.vehicle_id(vehicle_id_);
    sample.seq(seq_++);
    sample.source_time_ns(wall_time_ns());
    ++written_;
    if (local_ != nullptr) local_->publish(sample, local_id_);  // the container's readers
    if (!live_) {
      std::lock_guard<std::mutex> lock(history_mutex_);
      if (!live_) {  // nobody outside yet: the history only (common/local_bus.h)
        keep(sample);
        return;
      }
    }
    write_to_dds(sample);
  }
  // seq counts from 0 again: every node restarts it when sim time starts, so that the number
  // of start-up handshake samples (it depends on discovery) does not leak into the run.
  void restart_sequence() { seq_ = 0; }
  // The next sample gets seq `next` (a restarted plant continuing its run's numbering).
  void continue_sequence(std::uint64_t next) { seq_ = next; }
  std::uint64_t next_sequence() const { return seq_; }  // the seq the next write() gives

  // This writer's side of each match, for the recorders of this process (local_writers.h).
  void on_publication_matched(
      eprosima::fastdds::dds::DataWriter* writer,
      const eprosima::fastdds::dds::PublicationMatchedStatus& status) override {
    if (status.current_count_change == 0) return;
    LocalWriters::instance().writer_matched(writer->get_instance_handle(),
                                            status.last_subscription_handle,
                                            status.current_count_change > 0);
  }

  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  std::uint64_t written() const { return written_; }
  // Blocks until every matched reader has acknowledged every sample written, at most timeout_s
  // of wall time; false on timeout. (A short-lived writer, e.g. rov_inject, calls it before it
  // exits so that its command is not lost with it.)
  bool wait_for_acknowledgments(double timeout_s) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
           ReturnCode_t::RETCODE_OK;
  }

 private:
  // Keeps the sample as the DDS history would (the last kWriterHistoryDepth).
  void keep(const Sample& sample) {
    if (kept_.size() < static_cast<std::size_t>(kWriterHistoryDepth)) {
      kept_.push_back(sample);
    } else {
      kept_[next_kept_] = sample;
      next_kept_ = (next_kept_ + 1) % kept_.size();
    }
  }
  // A reader outside was discovered (on the discovery thread, before it is matched): the kept
  // samples go to DDS, oldest first, and every later one goes at once.
  void go_live() {
    std::lock_guard<std::mutex> lock(history_mutex_);
    if (live_) return;
    for (std::size_t i = 0; i < kept_.size(); ++i) {
      write_to_dds(kept_[(next_kept_ + i) % kept_.size()]);
    }
    kept_.clear();
    kept_.shrink_to_fit();
    live_ = true;
  }
  void write_to_dds(const Sample& sample) {
    try {
      writer_->write(const_cast<Sample*>(&sample));  // Fast DDS only reads it
    } catch (const std::exception& e) {
      // Fast DDS 2.9.1 throws when waking a data-sharing reader whose process is frozen or
      // was killed while it held the reader's lock (boost::interprocess, after 1 s); 2.10.2
      // ignores it. The sample is in the writer's history all the same, and the reader gets
      // it at its next wake-up. Uncaught, it would abort this process.
      if (write_timeouts_++ == 0) {
        log_line(
            "a write timed out waking a reader (%s): a peer frozen or killed in the act; "
            "further ones not logged",
            e.what());
      }
    }
  }

  DdsParticipant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::shared_ptr<LocalTopic<Sample>> local_;  // in a container: its readers here (local_bus.h)
  WriterLock::WriterId local_id_{};
  int local_writer_ = 0;  // its id on local_
  // false: no reader outside the container yet; the samples are kept, not written to DDS.
  std::atomic<bool> live_{false};
  std::mutex history_mutex_;  // kept_, and the switch to live_
  std::vector<Sample> kept_;  // the last kWriterHistoryDepth, oldest at next_kept_ once full
  std::size_t next_kept_ = 0;
  std::uint32_t vehicle_id_;
  std::uint64_t seq_ = 0;
  std::uint64_t written_ = 0;
  std::uint64_t write_timeouts_ = 0;
};

template <typename PubSubType>
class TopicReader : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Sample = typename PubSubType::type;
  using Callback = std::function<void(const Sample&)>;
  // nullptr if the sample may be used, else why not; runs after invalid_reason().
  using Check = std::function<const char*(const Sample&)>;

  // `on_sample` runs on a DDS thread for every valid sample of this vehicle (of its source
  // writer, for kLoop). writer_release_s [s, steady clock]: see the header comment.
  // kRecordVolatile: `primary` is the topic's kRecord reader, whose writers this one skips.
  TopicReader(DdsParticipant& participant, const std::string& topic_name, TopicQos qos,
              Callback on_sample, Check check = {},
              double writer_release_s = kDefaultWriterReleaseS,
              const TopicReader* primary = nullptr)
      : participant_(participant),
        topic_name_(topic_name),
        vehicle_id_(participant.settings().vehicle_id),
        on_sample_(std::move(on_sample)),
        check_(std::move(check)),
        lock_writer_(qos == TopicQos::kLoop),
        watch_writers_(qos == TopicQos::kRecord || qos == TopicQos::kRecordVolatile),
        primary_(primary),
        shared_(detail::shares<PubSubType>(participant)),
        writers_(writer_release_s, participant.settings().accept_any_writer && lock_writer_) {
    using namespace eprosima::fastdds::dds;
    local_ = detail::local_channel<PubSubType>(participant, topic_name, qos);
    if (local_ != nullptr) {
      subscriber_ =
          local_->subscribe([this](const Sample& sample, const WriterLock::WriterId& writer) {
            const LogNameScope as_this_node(participant_.name());
            consider(sample, writer);
          });
      // The container's writer alone, unless every writer is let in (local_bus.h).
      if (!participant.settings().accept_any_writer) return;
      own_prefix_ = participant.participant()->guid().guidPrefix;
    }
    auto* topic = participant.topic(topic_name, detail::type_support<PubSubType>(participant));
    DataReaderQos reader_qos = participant.subscriber()->get_default_datareader_qos();
    // Data-sharing, or a component of a container whose participant is its own (dds.composed
    // with a discovery listener: no local bus there): the loop's and the record's readers are
    // BEST_EFFORT and VOLATILE (see the header comment). There a writer of the same process calls
    // the reader inside its write(), so nothing is lost, and a reliable reader costs 13× as much
    // (FASTDDS-NOTES.md). On a container's shared participant a DDS reader serves only writers
    // outside the container (the container's own are on the local bus): the QoS of a process.
    const bool best_effort = shared_ || (participant.settings().composed && !participant.shared());
    const bool reliable = qos == TopicQos::kLatched || (!best_effort && qos != TopicQos::kView);
    const bool transient_local =
        qos == TopicQos::kLatched || (qos == TopicQos::kRecord && !best_effort);
    detail::apply_qos(reader_qos, transient_local, qos == TopicQos::kView ? kViewReaderDepth : 1,
                      reliable);
    if (watch_writers_) reader_qos.history().kind = KEEP_ALL_HISTORY_QOS;
    detail::apply_data_sharing<PubSubType>(reader_qos, participant, qos);
    {
      const auto lock = participant.lock_endpoints();
      reader_ = participant.subscriber()->create_datareader(topic, reader_qos, this);
    }
    if (reader_ == nullptr) throw std::runtime_error("cannot create a reader on " + topic_name);
    // An input that must find its writer (common/secure_start_watch.h).
    if (qos == TopicQos::kLoop || qos == TopicQos::kRecord) {
      input_id_ = participant.expect_input(topic_name, [this] { return matched() > 0; });
    }
  }
  ~TopicReader() override {
    participant_.forget_input(input_id_);
    if (local_ != nullptr) local_->unsubscribe(subscriber_);
    if (reader_ == nullptr) return;
    reader_->set_listener(nullptr);
    const auto lock = participant_.lock_endpoints();
    participant_.subscriber()->delete_datareader(reader_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  // A kRecord reader over data-sharing takes its samples in batches of batch_s [s, wall]
  // (common/reader_pacing.h); 0 = as they come. Returns false, and does nothing, for any other.
  bool take_in_batches(double batch_s) {
    if (!watch_writers_ || !shared_) return false;
    pacing_.set_batch(batch_s);
    return true;
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    // A writer of the same process delivers on its own thread: log as this reader's node.
    const LogNameScope as_this_node(participant_.name());
    if (pacing_.batching()) pause_for_batch(reader);
    if (local_ != nullptr) {
      // Both the bus and DDS deliver here (accept_any_writer): one at a time.
      std::lock_guard<std::recursive_mutex> calls(subscriber_->mutex);
      take_all(reader);
    } else {
      take_all(reader);
    }
  }

  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    {
      std::lock_guard<std::mutex> lock(match_mutex_);
      if (status.current_count_change > 0) matched_writers_.insert(status.last_publication_handle);
      if (status.current_count_change < 0) matched_writers_.erase(status.last_publication_handle);
    }
    matched_ = status.current_count;
  }

  // A writer this reader cannot match: a kRecord reader notes one that offers too little
  // durability (VOLATILE), for its recorder to add a kRecordVolatile reader.
  void on_requested_incompatible_qos(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override {
    if (status.last_policy_id == eprosima::fastdds::dds::DURABILITY_QOS_POLICY_ID) {
      refused_durability_ = true;
    }
  }

  // Samples of a writer this reader never got (overwritten in the writer's history first);
  // the first time is logged for a recorder (kRecord), which should get every one.
  void on_sample_lost(eprosima::fastdds::dds::DataReader*,
                      const eprosima::fastdds::dds::SampleLostStatus& status) override {
    if (lost_.exchange(status.total_count) == 0 && watch_writers_) {
      log_line("%s: a writer's samples were lost before this reader got them (%d so far)",
               topic_name_.c_str(), status.total_count);
    }
  }

  // Writers matched: over DDS, and the container's own on the local bus.
  int matched() const { return matched_ + (local_ != nullptr ? local_->writers() : 0); }
  // The writers matched, counting one of this process only once it has matched this reader
  // back, i.e. once it delivers to it (common/local_writers.h). A recorder is ready by this.
  int matched_both_ways() const {
    std::lock_guard<std::mutex> lock(match_mutex_);
    int both = local_ != nullptr ? local_->writers() : 0;  // the bus delivers from the first
    for (const auto& writer : matched_writers_) {
      both += LocalWriters::instance()
                  .has_matched(writer, reader_->get_instance_handle())
                  .value_or(true);
    }
    return both;
  }
  // The matched writers of other processes: whether they have matched this reader back, this
  // process cannot see (a recorder takes a sample from one as the proof: monitor/record_reader.h).
  int remote_writers() const {
    std::lock_guard<std::mutex> lock(match_mutex_);
    int remote = 0;
    for (const auto& writer : matched_writers_) {
      remote += !LocalWriters::instance().has_matched(writer, reader_->get_instance_handle());
    }
    return remote;
  }
  // A writer offered less durability than this reader asks (see on_requested_incompatible_qos).
  bool refused_writer_durability() const { return refused_durability_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t other_vehicle() const { return other_vehicle_; }    // samples of other vehicles
  std::uint64_t foreign_writer() const { return foreign_writer_; }  // of a second writer
  // kRecord: writers heard at once (the source and those heard while it was alive).
  int writers() const { return writers_heard_; }
  const std::string& topic_name() const { return topic_name_; }

  // [s] default writer_release_s: the failsafe timeouts' default (config/paper).
  static constexpr double kDefaultWriterReleaseS = 0.2;

 private:
  static constexpr std::uint64_t kRejectionsLogged = 5;

  void take_all(eprosima::fastdds::dds::DataReader* reader) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto& writer = info.sample_identity.writer_guid();
      if (local_ != nullptr && writer.guidPrefix == own_prefix_) continue;  // had it on the bus
      if (primary_ != nullptr && primary_->has_matched_writer(info.publication_handle)) continue;
      consider(sample_, detail::writer_id(writer));
    }
  }
  // A sample from the bus or from DDS: to the callback if it passes every check.
  void consider(const Sample& sample, const WriterLock::WriterId& writer) {
    if (sample.vehicle_id() != vehicle_id_) {
      if (other_vehicle_++ == 0) {
        log_line("dropped a sample on %s of vehicle %u (we are %u); further ones counted",
                 topic_name_.c_str(), sample.vehicle_id(), vehicle_id_);
      }
      return;
    }
    if (lock_writer_ && !from_source(writer)) return;
    if (watch_writers_) watch_writer(writer);
    const char* why = invalid_reason(sample);
    if (why == nullptr && check_) why = check_(sample);
    if (why != nullptr) {
      if (rejected_++ < kRejectionsLogged) {
        log_line("dropped a sample on %s: %s", topic_name_.c_str(), why);
      }
      return;
    }
    ++accepted_;
    on_sample_(sample);
  }

  // Data-sharing woke this thread for a fresh sample: let the batch gather first. Only for a
  // Fast DDS writer of another process on this host (its GUID prefix: vendor and host as ours,
  // process not), the writers data-sharing serves; any other's samples come over UDP, on the
  // participant's receive thread, which must never wait (it answers every writer's heartbeats).
  void pause_for_batch(eprosima::fastdds::dds::DataReader* reader) {
    eprosima::fastdds::dds::SampleInfo info;
    if (reader->get_first_untaken_info(&info) != ReturnCode_t::RETCODE_OK) return;
    const auto& theirs = info.sample_identity.writer_guid().guidPrefix.value;
    const auto& ours = participant_.participant()->guid().guidPrefix.value;
    if (!std::equal(theirs, theirs + 4, ours) || std::equal(theirs + 4, theirs + 8, ours + 4)) {
      return;
    }
    const double now =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    const double pause = pacing_.pause_for(now, 1e-9 * info.source_timestamp.to_ns());
    if (pause > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(pause));
  }

  // One writer per loop topic: false if the sample's writer is not the topic's source.
  bool from_source(const WriterLock::WriterId& id) {
    switch (writers_.offer(id, steady_seconds())) {
      case WriterLock::Verdict::kAccepted:
      case WriterLock::Verdict::kFirst:
        return true;
      case WriterLock::Verdict::kTakeover:
        log_line("%s: writer %s takes over from %s (silent for more than %g s)",
                 topic_name_.c_str(), guid_text(id).c_str(),
                 guid_text(writers_.previous_source()).c_str(), writers_.release_after_s());
        return true;
      case WriterLock::Verdict::kForeign:
        log_line(
            "%s: a second writer %s: its samples are dropped and counted (source %s; "
            "dds.accept_any_writer: true lets it in)",
            topic_name_.c_str(), guid_text(id).c_str(), guid_text(writers_.source()).c_str());
        ++foreign_writer_;
        return false;
      case WriterLock::Verdict::kDropped:
        ++foreign_writer_;
        return false;
    }
    return false;
  }
  // kRecord: logs a second writer of the topic once.
  void watch_writer(const WriterLock::WriterId& id) {
    const WriterLock::Verdict verdict = writers_.offer(id, steady_seconds());
    if (verdict == WriterLock::Verdict::kForeign) {
      log_line("%s has a second writer %s (besides %s)", topic_name_.c_str(), guid_text(id).c_str(),
               guid_text(writers_.source()).c_str());
    }
    writers_heard_ = 1 + static_cast<int>(writers_.foreign_writers());
  }
  static double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  bool has_matched_writer(const LocalWriters::Handle& writer) const {
    std::lock_guard<std::mutex> lock(match_mutex_);
    return matched_writers_.count(writer) > 0;
  }
  static std::string guid_text(const WriterLock::WriterId& id) {
    char text[40];
    for (int i = 0; i < 16; ++i) std::snprintf(text + 2 * i, 3, "%02x", id[i]);
    return std::string(text, 24) + "." + std::string(text + 24, 8);
  }
  DdsParticipant& participant_;
  std::string topic_name_;
  std::uint32_t vehicle_id_;
  Callback on_sample_;
  Check check_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;  // nullptr: the local bus alone
  // In a container, on a topic one of its components writes: the bus (common/local_bus.h).
  std::shared_ptr<LocalTopic<Sample>> local_;
  std::shared_ptr<typename LocalTopic<Sample>::Subscriber> subscriber_;
  eprosima::fastrtps::rtps::GuidPrefix_t own_prefix_;  // of the container's writers
  Sample sample_;
  std::atomic<int> matched_{0};
  int input_id_ = -1;  // its id with the participant's start watch
  mutable std::mutex match_mutex_;
  std::set<LocalWriters::Handle> matched_writers_;  // this reader's side
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint64_t> lost_{0};
  std::atomic<std::uint64_t> other_vehicle_{0};
  std::atomic<std::uint64_t> foreign_writer_{0};
  bool lock_writer_;
  bool watch_writers_;
  const TopicReader* primary_;  // kRecordVolatile: the kRecord reader whose writers it skips
  std::atomic<bool> refused_durability_{false};
  bool shared_;  // data-sharing (detail::shares)
  ReaderPacing pacing_;
  WriterLock writers_;
  std::atomic<int> writers_heard_{0};
};

}  // namespace rovsim
