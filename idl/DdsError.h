#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>

namespace rmpd::dds {

/** A Cyclone DDS call failed. what() names the call and Cyclone's own reason (dds_strretcode). */
class DdsError : public std::runtime_error {
 public:
  DdsError(const std::string& what, dds_return_t code);
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

/** Every dds_* result goes through one of these: a negative value throws DdsError naming `what`. */
dds_return_t check(dds_return_t result, const char* what);
dds_entity_t checkEntity(dds_entity_t entity, const char* what);

}  // namespace rmpd::dds
