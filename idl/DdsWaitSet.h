#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "idl/DdsEntity.h"
#include "idl/DdsParticipant.h"

namespace rmpd::dds {

/** What wait() reports for an attached entity that triggered (Cyclone's dds_attach_t). */
using WaitToken = std::intptr_t;

/** A waitset: blocks a thread until an attached entity or condition triggers, or a timeout passes. */
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  /** `participant` is a participant's handle (e.g. from dds_get_participant). */
  explicit WaitSet(dds_entity_t participant);

  /** Attaches `entity`; wait() reports `token` when it triggers. */
  void attach(dds_entity_t entity, WaitToken token);
  void detach(dds_entity_t entity);
  /** The tokens of the entities that triggered; empty on timeout. */
  std::vector<WaitToken> wait(std::chrono::nanoseconds timeout);

  dds_entity_t handle() const { return waitSet_.handle(); }

 private:
  std::vector<dds_entity_t> attached_;
  DdsEntity waitSet_;
};

/** A condition other threads trigger to wake a waitset (e.g. at shutdown). */
class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);
  void trigger();
  /** Clears the trigger; true when it was set. */
  bool take();
  dds_entity_t handle() const { return condition_.handle(); }

 private:
  DdsEntity condition_;
};

/** Triggers while `reader` holds samples in any state: level-triggered, so nothing is missed when one
 * take() does not empty the reader. */
class ReadCondition {
 public:
  explicit ReadCondition(dds_entity_t reader);
  template <class R>
  explicit ReadCondition(const R& reader) : ReadCondition(reader.handle()) {}
  dds_entity_t handle() const { return condition_.handle(); }

 private:
  DdsEntity condition_;
};

}  // namespace rmpd::dds
