#include "common/tools/PlanEventStream.h"

#include <limits>
#include <utility>

namespace rmpd {

namespace {

PlanEvent eventOf(unsigned instance, PlanEvent::Kind kind, std::uint64_t collisionChecks) {
  PlanEvent event;
  event.instance = instance;
  event.kind = kind;
  event.collisionChecks = collisionChecks;
  return event;
}

}  // namespace

PlanEventStream::PlanEventStream(PlanObserver observer, Objective objective, unsigned instances,
                                 Clock::time_point begin)
    : observer_(std::move(observer)),
      objective_(objective),
      instances_(instances),
      begin_(begin),
      best_(std::numeric_limits<double>::infinity()) {}

void PlanEventStream::firstSolution(unsigned instance, std::uint64_t collisionChecks) {
  if (!active()) return;
  PlanEvent event = eventOf(instance, PlanEvent::Kind::FIRST_SOLUTION, collisionChecks);
  const std::lock_guard lock(mutex_);
  emit(event);
}

void PlanEventStream::stageDone(unsigned instance, const std::string& stage, Path path, double length, double qsmt,
                                std::uint64_t collisionChecks) {
  if (!active()) return;
  PlanEvent event = eventOf(instance, PlanEvent::Kind::STAGE_DONE, collisionChecks);
  event.stage = stage;
  const std::lock_guard lock(mutex_);
  const double value = objective_ == Objective::SMOOTHNESS ? qsmt : length;
  if (value < best_) {
    best_ = value;
    event.path = std::move(path);
    event.length = length;
    event.qsmt = qsmt;
  }
  emit(event);
}

void PlanEventStream::finished(unsigned instance, std::uint64_t collisionChecks) {
  if (!active()) return;
  PlanEvent event = eventOf(instance, PlanEvent::Kind::INSTANCE_FINISHED, collisionChecks);
  const std::lock_guard lock(mutex_);
  ++solved_;
  emit(event);
}

void PlanEventStream::failed(unsigned instance, const std::string& message, std::uint64_t collisionChecks) {
  if (!active()) return;
  PlanEvent event = eventOf(instance, PlanEvent::Kind::INSTANCE_FAILED, collisionChecks);
  event.message = message;
  const std::lock_guard lock(mutex_);
  emit(event);
}

void PlanEventStream::emit(PlanEvent& event) {
  event.elapsed = std::chrono::duration<double>(Clock::now() - begin_).count();
  event.instancesSolved = solved_;
  event.instances = instances_;
  try {
    observer_(event);
  } catch (...) {
    // The observer's failure is its own: planning goes on.
  }
}

}  // namespace rmpd
