// Typed DDS writers and readers with the QoS of DESIGN.md §1.
//
//   TopicQos::kLoop     reader RELIABLE, KEEP_LAST 1, VOLATILE: control-loop inputs, the latest
//                       sample is all a node wants
//   TopicQos::kLatched  reader RELIABLE, KEEP_LAST 1, TRANSIENT_LOCAL: commands and configuration,
//                       a late joiner gets the last sample per key
//   TopicQos::kRecord   reader RELIABLE, KEEP_ALL, TRANSIENT_LOCAL: the monitor, which records
//                       every sample from the first, repaired from the writers' history when it
//                       matched a moment after the run started (VOLATILE lost the first states,
//                       11 in one fresh-clone run; the price: it does not match a foreign
//                       VOLATILE writer, which the loop's own readers still reject)
// Writers are RELIABLE, TRANSIENT_LOCAL and keep the last kWriterHistoryDepth samples (1 for
// kLatched): a recorder that falls behind, or matches a moment after the loop started, has
// the samples it missed repaired from that history instead of silently skipped. A loop reader
// (VOLATILE, depth 1) is not affected.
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

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/dds_participant.h"
#include "common/log.h"
#include "common/topics.h"
#include "common/writer_lock.h"

namespace rovsim {

enum class TopicQos { kLoop, kLatched, kRecord };

// About 5 s of the loop at its default rates. In lockstep the plant never leads the slowest
// recorder by more than lockstep.recorder_lead_s (RecorderGate), well inside this history.
constexpr int kWriterHistoryDepth = 1024;
// [s] heartbeat period of loop writers (Fast DDS's default is 3 s).
constexpr double kLoopHeartbeatS = 0.05;
// [s] heartbeat period of TopicQos::kLatched writers (Fast DDS's default is 3 s).
constexpr double kLatchedHeartbeatS = 0.1;

namespace detail {
template <typename EntityQos>
void apply_qos(EntityQos& qos, bool transient_local, int depth) {
  using namespace eprosima::fastdds::dds;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  qos.durability().kind =
      transient_local ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
}
}  // namespace detail

template <typename PubSubType>
class TopicWriter {
 public:
  using Sample = typename PubSubType::type;

  TopicWriter(DdsParticipant& participant, const std::string& topic_name, TopicQos qos)
      : participant_(participant), vehicle_id_(participant.settings().vehicle_id) {
    using namespace eprosima::fastdds::dds;
    auto* topic = participant.topic(topic_name, TypeSupport(new PubSubType()));
    DataWriterQos writer_qos = participant.publisher()->get_default_datawriter_qos();
    detail::apply_qos(writer_qos, true, qos == TopicQos::kLatched ? 1 : kWriterHistoryDepth);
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
    writer_ = participant.publisher()->create_datawriter(topic, writer_qos);
    if (writer_ == nullptr) throw std::runtime_error("cannot create a writer on " + topic_name);
  }
  ~TopicWriter() { participant_.publisher()->delete_datawriter(writer_); }
  TopicWriter(const TopicWriter&) = delete;
  TopicWriter& operator=(const TopicWriter&) = delete;

  // Fills vehicle_id, seq and source_time_ns; the caller sets sim_time and the payload.
  void write(Sample& sample) {
    sample.vehicle_id(vehicle_id_);
    sample.seq(seq_++);
    sample.source_time_ns(wall_time_ns());
    writer_->write(&sample);
    ++written_;
  }
  // seq counts from 0 again: every node restarts it when sim time starts, so that the number
  // of start-up handshake samples (it depends on discovery) does not leak into the run.
  void restart_sequence() { seq_ = 0; }
  // The next sample gets seq `next` (a restarted plant continuing its run's numbering).
  void continue_sequence(std::uint64_t next) { seq_ = next; }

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
  DdsParticipant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::uint32_t vehicle_id_;
  std::uint64_t seq_ = 0;
  std::uint64_t written_ = 0;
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
  TopicReader(DdsParticipant& participant, const std::string& topic_name, TopicQos qos,
              Callback on_sample, Check check = {},
              double writer_release_s = kDefaultWriterReleaseS)
      : participant_(participant),
        topic_name_(topic_name),
        vehicle_id_(participant.settings().vehicle_id),
        on_sample_(std::move(on_sample)),
        check_(std::move(check)),
        lock_writer_(qos == TopicQos::kLoop),
        watch_writers_(qos == TopicQos::kRecord),
        writers_(writer_release_s, participant.settings().accept_any_writer && lock_writer_) {
    using namespace eprosima::fastdds::dds;
    auto* topic = participant.topic(topic_name, TypeSupport(new PubSubType()));
    DataReaderQos reader_qos = participant.subscriber()->get_default_datareader_qos();
    detail::apply_qos(reader_qos, qos != TopicQos::kLoop, 1);
    if (qos == TopicQos::kRecord) reader_qos.history().kind = KEEP_ALL_HISTORY_QOS;
    reader_ = participant.subscriber()->create_datareader(topic, reader_qos, this);
    if (reader_ == nullptr) throw std::runtime_error("cannot create a reader on " + topic_name);
  }
  ~TopicReader() override {
    reader_->set_listener(nullptr);
    participant_.subscriber()->delete_datareader(reader_);
  }
  TopicReader(const TopicReader&) = delete;
  TopicReader& operator=(const TopicReader&) = delete;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (sample_.vehicle_id() != vehicle_id_) {
        if (other_vehicle_++ == 0) {
          log_line("dropped a sample on %s of vehicle %u (we are %u); further ones counted",
                   topic_name_.c_str(), sample_.vehicle_id(), vehicle_id_);
        }
        continue;
      }
      if (lock_writer_ && !from_source(info)) continue;
      if (watch_writers_) watch_writer(info);
      const char* why = invalid_reason(sample_);
      if (why == nullptr && check_) why = check_(sample_);
      if (why != nullptr) {
        if (rejected_++ < kRejectionsLogged) {
          log_line("dropped a sample on %s: %s", topic_name_.c_str(), why);
        }
        continue;
      }
      ++accepted_;
      on_sample_(sample_);
    }
  }

  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_ = status.current_count;
  }

  int matched() const { return matched_; }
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

  // One writer per loop topic: false if the sample's writer is not the topic's source.
  bool from_source(const eprosima::fastdds::dds::SampleInfo& info) {
    const WriterLock::WriterId id = writer_id(info);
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
  void watch_writer(const eprosima::fastdds::dds::SampleInfo& info) {
    const WriterLock::WriterId id = writer_id(info);
    const WriterLock::Verdict verdict = writers_.offer(id, steady_seconds());
    if (verdict == WriterLock::Verdict::kForeign) {
      log_line("%s has a second writer %s (besides %s)", topic_name_.c_str(), guid_text(id).c_str(),
               guid_text(writers_.source()).c_str());
    }
    writers_heard_ = 1 + static_cast<int>(writers_.foreign_writers());
  }
  static WriterLock::WriterId writer_id(const eprosima::fastdds::dds::SampleInfo& info) {
    const auto& guid = info.sample_identity.writer_guid();
    WriterLock::WriterId id;
    std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, id.begin());
    std::copy(guid.entityId.value, guid.entityId.value + 4, id.begin() + 12);
    return id;
  }
  static double steady_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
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
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  Sample sample_;
  std::atomic<int> matched_{0};
  std::atomic<std::uint64_t> accepted_{0};
  std::atomic<std::uint64_t> rejected_{0};
  std::atomic<std::uint64_t> other_vehicle_{0};
  std::atomic<std::uint64_t> foreign_writer_{0};
  bool lock_writer_;
  bool watch_writers_;
  WriterLock writers_;
  std::atomic<int> writers_heard_{0};
};

}  // namespace rovsim
