#include "server/CoreBudget.h"

#include <algorithm>
#include <stdexcept>

namespace rmpd {

CoreBudget::CoreBudget(unsigned cores) : cores_(cores) {
  if (cores_ == 0) throw std::invalid_argument("a server needs at least one core to plan with");
}

CoreBudget::Grant CoreBudget::acquire(unsigned wanted) {
  const std::lock_guard lock(mutex_);
  const unsigned free = inUse_ >= cores_ ? 0 : cores_ - inUse_;
  const unsigned granted = std::max(1u, std::min(wanted, free));
  inUse_ += granted;
  return Grant(this, granted, free);
}

unsigned CoreBudget::inUse() const {
  const std::lock_guard lock(mutex_);
  return inUse_;
}

void CoreBudget::release(unsigned cores) {
  const std::lock_guard lock(mutex_);
  inUse_ -= std::min(inUse_, cores);
}

CoreBudget::Grant::Grant(Grant&& other) noexcept
    : budget_(other.budget_), cores_(other.cores_), freeBefore_(other.freeBefore_) {
  other.budget_ = nullptr;
}

CoreBudget::Grant::~Grant() {
  if (budget_ != nullptr) budget_->release(cores_);
}

}  // namespace rmpd
