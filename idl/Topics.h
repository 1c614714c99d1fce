#pragma once

#include <dds/dds.h>

#include <chrono>
#include <string>
#include <vector>

#include "idl/DdsEntity.h"
#include "idl/DdsParticipant.h"
#include "idl/DdsQos.h"
#include "idl/Messages.h"

/** How to use rmpd::idl (server and client alike)
 *
 *   rmpd::dds::Participant participant(domain, configFile);        // configFile "" = CYCLONEDDS_URI
 *   rmpd::dds::Topic<rmpd::msg::PlanRequest> requests(participant);  // name and QoS per topic below
 *   rmpd::dds::Writer<rmpd::msg::PlanRequest> writer(participant, requests);
 *   writer.waitForReaders(1, std::chrono::seconds(5));               // a server's reader is matched
 *   writer.write(request);                                           // converts msg -> wire
 *
 *   rmpd::dds::Topic<rmpd::msg::PlanResult> results(participant);
 *   rmpd::dds::ReaderOptions mine;
 *   mine.partitions = {rmpd::dds::resultPartition(clientId)};
 *   rmpd::dds::Reader<rmpd::msg::PlanResult> reader(participant, results, mine);
 *   rmpd::dds::WaitSet waitSet(participant);
 *   rmpd::dds::ReadCondition ready(reader);                         // triggers while samples wait
 *   waitSet.attach(ready.handle(), 1);
 *   for (auto& sample : reader.take()) if (sample.validData && sample.error.empty()) use(sample.message);
 *
 * Core conversions (SceneDescription, Query/PlanOptions, PlanOutcome, status mapping) are in
 * CoreConversions.h; the scene store's file format in SceneStoreFile.h; .pbtxt manifests in
 * SceneManifest.h. Nothing outside idl/ sees the generated C types.
 *
 * Topics and their deliberate QoS (set on the topic, so readers and writers inherit the same; every
 * topic XCDR2 only; everything else — transport, fragment sizes, buffers — is in
 * deploy/cyclonedds-*.xml):
 *   rmpd_Scene         RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per scene name. Late-joining servers
 *                      get every scene already published by a live writer (a client's, or another
 *                      server's: servers re-publish the scenes they hold).
 *   rmpd_PlanRequest   RELIABLE, VOLATILE, KEEP_ALL, in requestPartition(clientId) (servers read
 *                      every one, kEveryRequestPartition). A client must create its result reader first and
 *                      wait until its request writer matched every live server's reader before
 *                      its first write. Exactly one server plans each request (rmpd.idl, "Fleet").
 *   rmpd_PlanResult    RELIABLE, VOLATILE, KEEP_ALL, in partition resultPartition(clientId) only:
 *                      a client's subscriber joins its own partition and so never receives others'.
 *   rmpd_PlanFeedback  RELIABLE, VOLATILE, KEEP_LAST 64 per client, in the same partition as the
 *                      results: the events of a request planned with stream_feedback.
 *   rmpd_Cancel        RELIABLE, VOLATILE, KEEP_ALL, in requestPartition(clientId), as requests.
 *   Every key names a client, a server or a scene, never a request (rmpd.idl, "Instances").
 *   rmpd_Claim         RELIABLE, VOLATILE, KEEP_ALL: which server plans a request (server to server).
 *   rmpd_ServerStatus  RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1, liveliness MANUAL_BY_TOPIC with a
 *                      lease of kStatusLease (the server writes every kStatusPeriod). A server that
 *                      exits cleanly disposes its instance (DISPOSED); one that dies loses liveliness
 *                      and its instance becomes NOT_ALIVE_NO_WRITERS within the lease. */
namespace rmpd::dds {

inline constexpr std::chrono::milliseconds kStatusPeriod{1000};
inline constexpr std::chrono::milliseconds kStatusLease{3000};

/** "rmpd.client.<clientId>": the partition a client's results are published in. A client id may
 * not hold the partition wildcards '*', '?' and '[' (a reader of "rmpd.client.*" would receive
 * every client's results): servers answer such a request BAD_REQUEST, and that answer goes to the
 * partition with each wildcard replaced by '_', never to a wildcard partition. */
std::string resultPartition(const std::string& clientId);
bool hasPartitionWildcard(const std::string& clientId);

/** "rmpd.request.<clientId>" (wildcards replaced as above): the partition a client writes its
 * requests and cancels in. With DDS Security a client's permissions grant it its own only, so a
 * server knows who wrote a request or cancel from its writer's partitions (mayActFor). */
std::string requestPartition(const std::string& clientId);
/** What a server's request and cancel readers subscribe to: every client's request partition. */
inline constexpr const char* kEveryRequestPartition = "rmpd.request.*";
/** Whether a writer in `partitions` may send requests and cancels for `clientId`: when they are
 * requestPartition(clientId) alone, or the default partition alone (a client built before request
 * partitions, without DDS Security — whose permissions let no client write there). */
bool mayActFor(const std::vector<std::string>& partitions, const std::string& clientId);

template <class M>
const char* topicName();
/** The topic's QoS as documented above. */
template <class M>
Qos topicQos();

/** One topic of the participant, typed by its message. M is one of msg::Scene, msg::PlanRequest,
 * msg::PlanResult, msg::PlanFeedback, msg::Cancel, msg::Claim, msg::ServerStatus. */
template <class M>
class Topic {
 public:
  explicit Topic(const Participant& participant);
  dds_entity_t handle() const { return topic_.handle(); }
  const char* name() const { return topicName<M>(); }

 private:
  DdsEntity topic_;
};

}  // namespace rmpd::dds
