// A recorded topic's readers: the TRANSIENT_LOCAL one (TopicQos::kRecord), which gets what it
// missed before it matched from the writers' history, and — once a writer that offers only
// VOLATILE has been refused by it — a second, VOLATILE one (TopicQos::kRecordVolatile) that
// records that writer's samples, skipping those of the first reader's writers. A controller of
// one's own written with the DDS defaults (VOLATILE) is recorded like rov_controller
// (docs/own-controller.md "QoS"). The second reader is created by add_volatile_reader_if_refused(),
// called from the recorder's own loop (never from a DDS callback, in which Fast DDS must not
// create endpoints); that writer's samples sent before it matched are not recorded.
#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <string>

#include "common/log.h"
#include "common/topic_endpoints.h"

namespace rovsim {

template <typename PubSubType>
class RecordReader {
 public:
  using Reader = TopicReader<PubSubType>;

  RecordReader(DdsParticipant& participant, const std::string& topic_name,
               typename Reader::Callback on_sample, typename Reader::Check check = {})
      : participant_(participant),
        on_sample_(on_sample),
        check_(check),
        primary_(
            participant, topic_name, TopicQos::kRecord,
            [this](const typename Reader::Sample& sample) {
              primary_heard_ = true;
              on_sample_(sample);
            },
            check),
        created_(std::chrono::steady_clock::now()) {}

  // True when it added the VOLATILE reader now. One thread calls it; the others may read.
  bool add_volatile_reader_if_refused() {
    if (owned_ || !primary_.refused_writer_durability()) return false;
    volatile_since_ = std::chrono::steady_clock::now();
    auto heard = [this, on_sample = on_sample_](const typename Reader::Sample& sample) {
      heard_ = true;
      on_sample(sample);
    };
    owned_ =
        std::make_unique<Reader>(participant_, primary_.topic_name(), TopicQos::kRecordVolatile,
                                 heard, check_, Reader::kDefaultWriterReleaseS, &primary_);
    volatile_ = owned_.get();
    log_line(
        "%s: a writer offers VOLATILE durability only: recorded from now on by a VOLATILE "
        "reader",
        primary_.topic_name().c_str());
    return true;
  }

  Reader& primary() { return primary_; }
  // The VOLATILE reader's matches count once a sample has come through it, or kVolatileSettleS
  // after it was added: a writer in another participant matches it on its side only once it has
  // read the reader's announcement, which nothing here can see, and sends it nothing before. A
  // lockstep run that started at once recorded none of a Cyclone writer's 2000 wrenches in one
  // run of ForeignControllerTest, and one that waited a fixed 0.5 s none in one CI run. A
  // controller that answers the state a lockstep plant publishes while it holds t = 0 (as
  // rov_controller does) is heard at once; one that does not, after the settle time, which spans
  // Fast DDS's default 3 s announcement period (an announcement lost once is sent again within it).
  // The same holds for the TRANSIENT_LOCAL reader's writers in other processes: a lockstep run
  // whose plant started on the reader's side of the match alone recorded wrench_cmd, thrust_cmd
  // and controller_status from 3.5 s of sim time on, in one of about 30 runs of
  // ComposedLoopTest.MonitorOutsideTheContainerRecordsAsSeparateProcesses (a container's
  // writers had not matched the outside monitor yet). Each loop topic has samples while the
  // plant holds t = 0, so they count once one has come, or kVolatileSettleS after this started.
  int matched_both_ways() const {
    const Reader* second = volatile_;
    int primary = primary_.matched_both_ways();
    if (!primary_heard_ && std::chrono::steady_clock::now() - created_ <
                               std::chrono::duration<double>(kVolatileSettleS)) {
      primary -= primary_.remote_writers();
    }
    const bool settled =
        second != nullptr && (heard_ || std::chrono::steady_clock::now() - volatile_since_ >=
                                            std::chrono::duration<double>(kVolatileSettleS));
    return primary + (settled ? second->matched_both_ways() : 0);
  }
  int writers() const {
    const Reader* second = volatile_;
    return primary_.writers() + (second ? second->writers() : 0);
  }
  std::uint64_t rejected() const {
    const Reader* second = volatile_;
    return primary_.rejected() + (second ? second->rejected() : 0);
  }
  bool take_in_batches(double batch_s) { return primary_.take_in_batches(batch_s); }

 private:
  DdsParticipant& participant_;
  typename Reader::Callback on_sample_;
  typename Reader::Check check_;
  Reader primary_;
  static constexpr double kVolatileSettleS = 3.5;         // [s, wall] see matched_both_ways()
  std::chrono::steady_clock::time_point volatile_since_;  // set before volatile_ is
  std::unique_ptr<Reader> owned_;                         // the VOLATILE reader, once added
  std::atomic<const Reader*> volatile_{nullptr};          // the same, for the other threads
  std::atomic<bool> heard_{false};                        // a sample came through volatile_
  std::atomic<bool> primary_heard_{false};                // one came through primary_
  const std::chrono::steady_clock::time_point created_;
};

}  // namespace rovsim
