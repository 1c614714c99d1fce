#include "idl/DdsError.h"

namespace rmpd::dds {

DdsError::DdsError(const std::string& what, dds_return_t code)
    : std::runtime_error(what + ": " + dds_strretcode(code)), code_(code) {}

dds_return_t check(dds_return_t result, const char* what) {
  if (result < 0) throw DdsError(what, result);
  return result;
}

dds_entity_t checkEntity(dds_entity_t entity, const char* what) {
  if (entity < 0) throw DdsError(what, entity);
  return entity;
}

}  // namespace rmpd::dds
