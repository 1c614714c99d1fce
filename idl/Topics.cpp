#include "idl/Topics.h"

#include <algorithm>

#include "idl/WireConversions.h"

namespace rmpd::dds {

namespace {

std::string literalPartition(const std::string& prefix, const std::string& clientId) {
  std::string partition = prefix + clientId;
  std::replace_if(partition.begin(), partition.end(), [](char c) { return c == '*' || c == '?' || c == '['; }, '_');
  return partition;
}

}  // namespace

std::string resultPartition(const std::string& clientId) { return literalPartition("rmpd.client.", clientId); }

std::string requestPartition(const std::string& clientId) { return literalPartition("rmpd.request.", clientId); }

bool mayActFor(const std::vector<std::string>& partitions, const std::string& clientId) {
  return partitions.size() == 1 && (partitions.front().empty() || partitions.front() == requestPartition(clientId));
}

bool hasPartitionWildcard(const std::string& clientId) {
  return clientId.find_first_of("*?[") != std::string::npos;
}

template <>
const char* topicName<msg::Scene>() {
  return "rmpd_Scene";
}
template <>
const char* topicName<msg::PlanRequest>() {
  return "rmpd_PlanRequest";
}
template <>
const char* topicName<msg::PlanResult>() {
  return "rmpd_PlanResult";
}
template <>
const char* topicName<msg::PlanFeedback>() {
  return "rmpd_PlanFeedback";
}
template <>
const char* topicName<msg::Cancel>() {
  return "rmpd_Cancel";
}
template <>
const char* topicName<msg::Claim>() {
  return "rmpd_Claim";
}
template <>
const char* topicName<msg::ServerStatus>() {
  return "rmpd_ServerStatus";
}

// A scene can be several MB: a writer may block while earlier fragments are acknowledged.
template <>
Qos topicQos<msg::Scene>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(10)).transientLocal().keepLast(1));
}
template <>
Qos topicQos<msg::PlanRequest>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(1)).volatileDurability().keepAll());
}
template <>
Qos topicQos<msg::PlanResult>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(1)).volatileDurability().keepAll());
}
// The latest events of a request: a slow reader loses old progress, never the writer's time.
template <>
Qos topicQos<msg::PlanFeedback>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(1)).volatileDurability().keepLast(64));
}
template <>
Qos topicQos<msg::Cancel>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(1)).volatileDurability().keepAll());
}
template <>
Qos topicQos<msg::Claim>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(1)).volatileDurability().keepAll());
}
template <>
Qos topicQos<msg::ServerStatus>() {
  return std::move(Qos().xcdr2().reliable(DDS_SECS(1)).transientLocal().keepLast(1).manualByTopicLiveliness(DDS_MSECS(kStatusLease.count())));
}

template <class M>
Topic<M>::Topic(const Participant& participant)
    : topic_(dds_create_topic(participant.handle(), wire::Traits<M>::descriptor(), topicName<M>(), topicQos<M>().get(),
                              nullptr),
             "dds_create_topic") {}

template class Topic<msg::Scene>;
template class Topic<msg::PlanRequest>;
template class Topic<msg::PlanResult>;
template class Topic<msg::PlanFeedback>;
template class Topic<msg::Cancel>;
template class Topic<msg::Claim>;
template class Topic<msg::ServerStatus>;

}  // namespace rmpd::dds
