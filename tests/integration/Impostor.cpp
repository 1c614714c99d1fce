// A secured participant that tries to act for another client: what ServiceSecurity checks the
// server ignores. It runs in a process of its own because Cyclone DDS 0.10.2 checks the access of
// every participant of a domain in one process with the permissions of the first one created.
//
//   rmpd-test-impostor DOMAIN IDENTITY_DIR OWN_ID VICTIM_ID REQUEST_ID
// Prints whether a writer in the victim's request partition was refused, then writes, in its own
// partition and under the victim's id, a Cancel of REQUEST_ID and a PlanRequest 999 (wallhole).
// Exit status: 0 when both were written, 1 when no server's reader matched, 2 on a DDS failure.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <thread>

#include "idl/DdsParticipant.h"
#include "idl/DdsWriter.h"
#include "idl/Topics.h"

int main(int argc, char** argv) {
  using namespace rmpd;
  if (argc != 6) {
    std::fprintf(stderr, "usage: rmpd-test-impostor DOMAIN IDENTITY_DIR OWN_ID VICTIM_ID REQUEST_ID\n");
    return 2;
  }
  const std::string own = argv[3];
  const std::string victim = argv[4];
  try {
    const dds::Participant participant(std::atoi(argv[1]), "", argv[2]);
    const dds::Topic<msg::Cancel> cancels(participant);
    const dds::Topic<msg::PlanRequest> requests(participant);
    try {
      const dds::Writer<msg::Cancel> intruder(participant, cancels, {.partition = dds::requestPartition(victim)});
      std::printf("writer in the victim's partition: created\n");
    } catch (const std::exception& e) {
      std::printf("writer in the victim's partition: refused (%s)\n", e.what());
    }
    dds::Writer<msg::Cancel> cancelWriter(participant, cancels, {.partition = dds::requestPartition(own)});
    dds::Writer<msg::PlanRequest> requestWriter(participant, requests, {.partition = dds::requestPartition(own)});
    if (!cancelWriter.waitForReaders(1, std::chrono::seconds(10)) ||
        !requestWriter.waitForReaders(1, std::chrono::seconds(10)))
      return 1;
    cancelWriter.write(msg::Cancel{victim, std::strtoull(argv[5], nullptr, 10)});
    msg::PlanRequest request;
    request.clientId = victim;
    request.requestId = 999;
    request.scene = "wallhole";
    request.timeBudget = 2.0;
    requestWriter.write(request);
    std::this_thread::sleep_for(std::chrono::seconds(1));  // acknowledged before the participant goes
    std::printf("written\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rmpd-test-impostor: %s\n", e.what());
    return 2;
  }
}
