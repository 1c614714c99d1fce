#pragma once

#include <dds/dds.h>

namespace rmpd::dds {

/** Owns one Cyclone entity handle and deletes it (and so its children) on destruction. Move-only.
 * Deleting a participant deletes everything created under it, so members owned by a Participant's
 * user must be destroyed first (declare them after the Participant). */
class DdsEntity {
 public:
  DdsEntity() = default;
  /** Takes ownership of `handle`; throws DdsError naming `what` when it is negative. */
  DdsEntity(dds_entity_t handle, const char* what);
  ~DdsEntity();
  DdsEntity(DdsEntity&& other) noexcept;
  DdsEntity& operator=(DdsEntity&& other) noexcept;
  DdsEntity(const DdsEntity&) = delete;
  DdsEntity& operator=(const DdsEntity&) = delete;

  dds_entity_t handle() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }
  void reset();

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace rmpd::dds
