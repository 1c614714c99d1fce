#include "idl/DdsWaitSet.h"

#include <algorithm>
#include <type_traits>

#include "idl/DdsError.h"

namespace rmpd::dds {

WaitSet::WaitSet(const Participant& participant) : WaitSet(participant.handle()) {}

WaitSet::WaitSet(dds_entity_t participant)
    : waitSet_(dds_create_waitset(checkEntity(participant, "dds_get_participant")), "dds_create_waitset") {}

static_assert(std::is_same_v<WaitToken, dds_attach_t>);

void WaitSet::attach(dds_entity_t entity, WaitToken token) {
  check(dds_waitset_attach(waitSet_.handle(), entity, token), "dds_waitset_attach");
  attached_.push_back(entity);
}

void WaitSet::detach(dds_entity_t entity) {
  check(dds_waitset_detach(waitSet_.handle(), entity), "dds_waitset_detach");
  attached_.erase(std::remove(attached_.begin(), attached_.end(), entity), attached_.end());
}

std::vector<WaitToken> WaitSet::wait(std::chrono::nanoseconds timeout) {
  std::vector<WaitToken> triggered(std::max<std::size_t>(attached_.size(), 1));
  const dds_return_t n = check(
      dds_waitset_wait(waitSet_.handle(), triggered.data(), triggered.size(), static_cast<dds_duration_t>(timeout.count())),
      "dds_waitset_wait");
  triggered.resize(std::min(static_cast<std::size_t>(n), triggered.size()));
  return triggered;
}

GuardCondition::GuardCondition(const Participant& participant)
    : condition_(dds_create_guardcondition(participant.handle()), "dds_create_guardcondition") {}

void GuardCondition::trigger() { check(dds_set_guardcondition(condition_.handle(), true), "dds_set_guardcondition"); }

bool GuardCondition::take() {
  bool triggered = false;
  check(dds_take_guardcondition(condition_.handle(), &triggered), "dds_take_guardcondition");
  return triggered;
}

ReadCondition::ReadCondition(dds_entity_t reader)
    : condition_(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition") {}

}  // namespace rmpd::dds
