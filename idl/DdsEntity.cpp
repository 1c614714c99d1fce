#include "idl/DdsEntity.h"

#include <utility>

#include "idl/DdsError.h"

namespace rmpd::dds {

DdsEntity::DdsEntity(dds_entity_t handle, const char* what) : handle_(checkEntity(handle, what)) {}

DdsEntity::~DdsEntity() { reset(); }

DdsEntity::DdsEntity(DdsEntity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}

DdsEntity& DdsEntity::operator=(DdsEntity&& other) noexcept {
  if (this != &other) {
    reset();
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void DdsEntity::reset() {
  if (handle_ > 0) {
    // ALREADY_DELETED is expected when a parent was deleted first; nothing else can fail here and a
    // destructor cannot throw, so the result is deliberately ignored.
    (void)dds_delete(handle_);
  }
  handle_ = 0;
}

}  // namespace rmpd::dds
