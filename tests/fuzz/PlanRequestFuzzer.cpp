// A PlanRequest sample as a server's reader receives it, through the checks PlanService::plan()
// makes before it plans: the fields (RequestValidator), the start and goal against the scene's
// problem (a built-in SE3 scene, or the R2 bitmap for requests naming "narrow2d") and the options.

#include <cstddef>
#include <cstdint>
#include <exception>

#include "common/problems/ProblemBuilder.h"
#include "common/problems/SceneLoader.h"
#include "idl/CoreConversions.h"
#include "server/RequestValidator.h"
#include "tests/fuzz/FuzzFixtures.h"
#include "tests/fuzz/WireCdr.h"

namespace {

const rmpd::Problem& problemFor(const std::string& scene) {
  static const rmpd::ProblemPtr mesh = rmpd::buildProblem(rmpd::builtinScene("wallhole"));
  static const rmpd::ProblemPtr bitmap = rmpd::buildProblem(rmpd::builtinScene("narrow2d"));
  return scene == "narrow2d" ? *bitmap : *mesh;
}

}  // namespace

// Builds the two problems before fuzzing starts: under ASan the clearance field takes seconds, which
// libFuzzer's per-input timeout would otherwise count against the first input.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  (void)problemFor("");
  (void)problemFor("narrow2d");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using Traits = rmpd::wire::Traits<rmpd::msg::PlanRequest>;
  const auto sample = rmpd::fuzz::wireSampleFromCdr<rmpd::msg::PlanRequest>(data, size);
  if (!sample) return 0;
  try {
    const rmpd::msg::PlanRequest request = Traits::fromWire(*sample);
    const rmpd::RequestLimits limits{1, 64, 3600.0, 2};
    (void)rmpd::checkRequestFields(request, limits);
    (void)rmpd::resolvedInstances(request, limits);
    (void)rmpd::checkedQuery(request, problemFor(request.scene));
    (void)rmpd::planOptionsOf(request);
  } catch (const std::exception& e) {
    rmpd::fuzz::requireMessage(e);
    (void)Traits::keyOf(*sample);
  }
  return 0;
}
