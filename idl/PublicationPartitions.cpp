#include "idl/PublicationPartitions.h"

#include <algorithm>
#include <array>

#include "idl/DdsError.h"

namespace rmpd::dds {

namespace {

/** A QoS's partitions; the default partition when it names none. */
std::vector<std::string> partitionsOf(const dds_qos_t* qos) {
  std::uint32_t count = 0;
  char** names = nullptr;
  std::vector<std::string> partitions;
  if (qos != nullptr && dds_qget_partition(qos, &count, &names)) {
    for (std::uint32_t i = 0; i < count; ++i) {
      partitions.emplace_back(names[i]);
      dds_free(names[i]);
    }
    dds_free(names);
  }
  if (partitions.empty()) partitions.emplace_back("");
  return partitions;
}

}  // namespace

PublicationPartitions::PublicationPartitions(const Participant& participant, std::vector<std::string> topicNames)
    : topicNames_(std::move(topicNames)),
      reader_(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr),
              "dds_create_reader(DCPSPublication)") {}

void PublicationPartitions::refresh(Clock::time_point now) {
  constexpr std::size_t kBatch = 64;
  for (;;) {
    std::array<void*, kBatch> samples{};
    std::array<dds_sample_info_t, kBatch> infos{};
    const dds_return_t n = check(dds_take(reader_.handle(), samples.data(), infos.data(), kBatch, kBatch),
                                 "dds_take(DCPSPublication)");
    for (dds_return_t i = 0; i < n; ++i) {
      const dds_sample_info_t& info = infos[static_cast<std::size_t>(i)];
      const auto* endpoint = static_cast<const dds_builtintopic_endpoint_t*>(samples[static_cast<std::size_t>(i)]);
      const bool alive = info.instance_state == DDS_IST_ALIVE;
      if (info.valid_data) {
        if (std::find(topicNames_.begin(), topicNames_.end(), endpoint->topic_name) == topicNames_.end()) continue;
        writers_[info.instance_handle] = Writer{partitionsOf(endpoint->qos), !alive, now};
      } else if (const auto it = writers_.find(info.instance_handle); it != writers_.end() && !alive && !it->second.gone) {
        it->second.gone = true;
        it->second.goneAt = now;
      }
    }
    if (n > 0) (void)dds_return_loan(reader_.handle(), samples.data(), n);
    if (n < static_cast<dds_return_t>(kBatch)) break;
  }
  forgetLongGone(now);
}

void PublicationPartitions::forgetLongGone(Clock::time_point now) {
  std::erase_if(writers_, [&](const auto& entry) { return entry.second.gone && now - entry.second.goneAt > kGoneMemory; });
}

const std::vector<std::string>* PublicationPartitions::of(dds_instance_handle_t publication) const {
  const auto it = writers_.find(publication);
  return it == writers_.end() ? nullptr : &it->second.partitions;
}

}  // namespace rmpd::dds
