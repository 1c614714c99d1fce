#pragma once

#include <mutex>

namespace rmpd {

/** The cores a server plans with, shared by its worker threads: a request's planner instances each
 * take one for as long as the request plans, so that requests planned at once do not oversubscribe
 * the machine (a randomised planner's instances racing on shared cores only slow each other down).
 * A request is always granted at least one core, so with more worker threads than cores the
 * oversubscription is at most one instance per worker. Thread safe. */
class CoreBudget {
 public:
  /** What one request holds; gives its cores back when destroyed. */
  class Grant {
   public:
    Grant(Grant&& other) noexcept;
    Grant& operator=(Grant&&) = delete;
    Grant(const Grant&) = delete;
    Grant& operator=(const Grant&) = delete;
    ~Grant();

    unsigned cores() const { return cores_; }
    /// The cores that were free when it was granted (before taking its own).
    unsigned freeBefore() const { return freeBefore_; }

   private:
    friend class CoreBudget;
    Grant(CoreBudget* budget, unsigned cores, unsigned freeBefore)
        : budget_(budget), cores_(cores), freeBefore_(freeBefore) {}
    CoreBudget* budget_;
    unsigned cores_;
    unsigned freeBefore_;
  };

  /** `cores` >= 1; throws std::invalid_argument otherwise. */
  explicit CoreBudget(unsigned cores);

  /** Up to `wanted` cores, as many as are free, and at least one. */
  Grant acquire(unsigned wanted);

  unsigned cores() const { return cores_; }
  unsigned inUse() const;

 private:
  void release(unsigned cores);

  const unsigned cores_;
  mutable std::mutex mutex_;
  unsigned inUse_ = 0;  ///< may exceed cores_ by the one-core minimum of each grant
};

}  // namespace rmpd
