// A file of the server's persisted scene store, as SceneStore::loadPersisted() reads it at start:
// decoded, then validated before it is offered to the builder.

#include <cstddef>
#include <cstdint>
#include <exception>

#include "common/files/SceneStoreFile.h"
#include "tests/fuzz/FuzzFixtures.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rmpd::VersionedScene scene = rmpd::decodeStoredScene(rmpd::fuzz::textOf(data, size), "'fuzz.scene'");
    scene.description.validate();
  } catch (const std::exception& e) {
    rmpd::fuzz::requireMessage(e);
  }
  return 0;
}
