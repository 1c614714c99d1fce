#include "common/core/SpaceKind.h"

namespace rmpd {

std::string toString(SpaceKind kind) {
  switch (kind) {
    case SpaceKind::R2:
      return "R2";
    case SpaceKind::SE2:
      return "SE2";
    case SpaceKind::SE3:
      return "SE3";
    case SpaceKind::JOINTS:
      return "joints";
  }
  return "unknown";
}

std::optional<SpaceKind> spaceKindFromString(std::string_view text) {
  if (text == "R2" || text == "r2") return SpaceKind::R2;
  if (text == "SE2" || text == "se2") return SpaceKind::SE2;
  if (text == "SE3" || text == "se3") return SpaceKind::SE3;
  if (text == "joints" || text == "JOINTS") return SpaceKind::JOINTS;
  return std::nullopt;
}

std::size_t stateDimension(SpaceKind kind) {
  switch (kind) {
    case SpaceKind::R2:
      return 2;
    case SpaceKind::SE2:
      return 3;
    case SpaceKind::SE3:
      return 7;
    case SpaceKind::JOINTS:
      return 0;
  }
  return 0;
}

std::size_t translationDimension(SpaceKind kind) {
  switch (kind) {
    case SpaceKind::SE3:
      return 3;
    case SpaceKind::JOINTS:
      return 0;
    case SpaceKind::R2:
    case SpaceKind::SE2:
      break;
  }
  return 2;
}

}  // namespace rmpd
