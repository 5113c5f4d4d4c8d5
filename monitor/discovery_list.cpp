#include "monitor/discovery_list.h"

#include <cstdio>
#include <mutex>
#include <sstream>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "common/dds_participant.h"
#include "common/log.h"
#include "monitor/discovery_graph.h"

namespace rovsim {

namespace {

using namespace eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

template <typename Guid>
std::string text(const Guid& guid) {
  std::ostringstream out;
  out << guid;
  return out.str();
}

// Turns Fast DDS's discovery callbacks (DDS threads) into DiscoveryGraph updates.
class DiscoveryListener : public DomainParticipantListener {
 public:
  void on_participant_discovery(DomainParticipant* self,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    const rtps::GuidPrefix_t& prefix = info.info.m_guid.guidPrefix;
    if (prefix == self->guid().guidPrefix) return;
    std::lock_guard<std::mutex> lock(mutex_);
    switch (info.status) {
      case rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT: {
        const auto& vendor = info.info.m_VendorId;
        graph_.participant_seen(text(prefix), {info.info.m_participantName.to_string(),
                                               dds_vendor_name(vendor[0], vendor[1])});
        break;
      }
      case rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT:
      case rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT:
        graph_.participant_lost(text(prefix));
        break;
    }
  }

  void on_subscriber_discovery(DomainParticipant* self, rtps::ReaderDiscoveryInfo&& info) override {
    endpoint(self, info.info, info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER, false);
  }

  void on_publisher_discovery(DomainParticipant* self, rtps::WriterDiscoveryInfo&& info) override {
    endpoint(self, info.info, info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER, true);
  }

  std::string render() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return render_discovery(graph_);
  }

 private:
  template <typename ProxyData>
  void endpoint(DomainParticipant* self, const ProxyData& data, bool removed, bool writer) {
    const rtps::GUID_t& guid = data.guid();
    if (guid.guidPrefix == self->guid().guidPrefix) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (removed) {
      graph_.endpoint_lost(text(guid));
    } else {
      graph_.endpoint_seen(text(guid), {text(guid.guidPrefix), data.topicName().to_string(),
                                        data.typeName().to_string(), writer});
    }
  }

  mutable std::mutex mutex_;
  DiscoveryGraph graph_;
};

}  // namespace

void add_list_options(CLI::App& app, ListOptions& options) {
  app.add_option("--for", options.for_s, "listen this many seconds before printing (default 3)")
      ->check(CLI::PositiveNumber);
}

int run_list(NodeContext& node, const ListOptions& options) {
  DiscoveryListener listener;
  {
    DdsParticipant participant(node.dds, node.name + " list", &listener);
    log_line("domain %d: listening to discovery for %.1f s", node.dds.domain_id, options.for_s);
    node.shutdown.wait_for(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.for_s)));
    std::fputs(listener.render().c_str(), stdout);
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace rovsim
