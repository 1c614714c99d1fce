// A client built from the wire contract as it was before PlanFeedback
// (compat/rmpd_before_feedback.idl): Cyclone's C API and that IDL's generated types only, nothing of
// today's idl/. It sends one PlanRequest on `domain` for `scene` as client `client-id` and prints the
// status of the PlanResult it receives: what ServiceStreaming's old-client test checks.
//
//   rmpd-test-old-client DOMAIN CLIENT_ID SCENE
// Exit status: 0 with a result (printed "status N"), 1 with none within 30 s, 2 on a DDS failure.
#include <dds/dds.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <thread>

#include "tests/integration/compat/rmpd_before_feedback.h"

namespace {

dds_qos_t* topicQos() {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_data_representation_id_t xcdr2[] = {DDS_DATA_REPRESENTATION_XCDR2};
  dds_qset_data_representation(qos, 1, xcdr2);
  return qos;
}

bool waitFor(const std::function<bool()>& done, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: rmpd-test-old-client DOMAIN CLIENT_ID SCENE\n");
    return 2;
  }
  const auto domain = static_cast<dds_domainid_t>(std::atoi(argv[1]));
  const std::string clientId = argv[2];
  const std::string partition = "rmpd.client." + clientId;

  const dds_entity_t participant = dds_create_participant(domain, nullptr, nullptr);
  if (participant < 0) return 2;
  dds_qos_t* qos = topicQos();
  const dds_entity_t requests = dds_create_topic(participant, &rmpd_wire_PlanRequest_desc, "rmpd_PlanRequest", qos, nullptr);
  const dds_entity_t results = dds_create_topic(participant, &rmpd_wire_PlanResult_desc, "rmpd_PlanResult", qos, nullptr);
  dds_qos_t* subscriberQos = dds_create_qos();
  const char* partitions[] = {partition.c_str()};
  dds_qset_partition(subscriberQos, 1, partitions);
  const dds_entity_t subscriber = dds_create_subscriber(participant, subscriberQos, nullptr);
  const dds_entity_t reader = dds_create_reader(subscriber, results, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(participant, requests, qos, nullptr);
  dds_delete_qos(subscriberQos);
  dds_delete_qos(qos);
  if (requests < 0 || results < 0 || subscriber < 0 || reader < 0 || writer < 0) return 2;

  // As rmpd.idl asks: the request writer matched before the first write.
  const bool matched = waitFor(
      [&] {
        dds_publication_matched_status_t status;
        return dds_get_publication_matched_status(writer, &status) == DDS_RETCODE_OK && status.current_count > 0;
      },
      std::chrono::seconds(20));
  if (!matched) return 1;
  std::this_thread::sleep_for(std::chrono::seconds(1));  // every server's reader, as rmpd::Client waits

  rmpd_wire_PlanRequest request{};
  request.client_id = const_cast<char*>(clientId.c_str());
  request.request_id = 1;
  request.scene = argv[3];
  request.planner = const_cast<char*>("");
  request.server = const_cast<char*>("");
  request.instances = 1;
  request.time_budget_s = 10.0;
  request.post_process = true;
  if (dds_write(writer, &request) != DDS_RETCODE_OK) return 2;

  void* samples[1] = {nullptr};
  dds_sample_info_t info;
  int status = -1;
  waitFor(
      [&] {
        const dds_return_t n = dds_take(reader, samples, &info, 1, 1);
        if (n > 0 && info.valid_data) status = static_cast<int>(static_cast<rmpd_wire_PlanResult*>(samples[0])->status);
        if (n > 0) dds_return_loan(reader, samples, n);
        return status >= 0;
      },
      std::chrono::seconds(30));
  dds_delete(participant);
  if (status < 0) return 1;
  std::printf("status %d\n", status);
  return 0;
}
