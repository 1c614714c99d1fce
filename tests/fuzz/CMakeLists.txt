# Fuzz targets, one for every parser of outside input (README.md here). Each is one source that
# defines LLVMFuzzerTestOneInput. In the ordinary build all are linked into test_fuzz_replay, which
# runs each one's seeds (corpus/<target>/) and the inputs that once failed (regressions/<target>/) as
# a GoogleTest; in the fuzz build (RMPD_FUZZ=ON with clang, deploy/fuzz.sh) each with libFuzzer, and a
# CTest test fuzzes it for RMPD_FUZZ_SECONDS.

set(RMPD_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz test of the fuzz build fuzzes its target, seconds")

add_library(rmpd_fuzz_fixtures STATIC FuzzFixtures.cpp)
target_include_directories(rmpd_fuzz_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_fuzz_fixtures PUBLIC rmpd::bitmap PRIVATE rmpd_warnings)

add_custom_target(rmpd-fuzz-all)
if(NOT RMPD_FUZZ)
  add_executable(test_fuzz_replay CorpusReplayTest.cpp)
  target_link_libraries(test_fuzz_replay PRIVATE rmpd_fuzz_fixtures GTest::gtest_main rmpd_warnings)
  target_compile_definitions(test_fuzz_replay PRIVATE RMPD_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(test_fuzz_replay DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endif()

# rmpd_add_fuzz_target(NAME SOURCE [SOURCES more.cpp ...] LIBS lib ...)
function(rmpd_add_fuzz_target name source)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "SOURCES;LIBS")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  if(RMPD_FUZZ)
    set(target rmpd-fuzz-${name})
    add_executable(${target} ${source} ${arg_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    add_dependencies(rmpd-fuzz-all ${target})
    # New inputs go to a corpus of the build's own; the seeds and the regressions are read only.
    set(work ${CMAKE_BINARY_DIR}/fuzz/corpus/${name})
    set(findings ${CMAKE_BINARY_DIR}/fuzz/findings)
    file(MAKE_DIRECTORY ${work} ${findings})
    set(inputs ${work} ${corpus})
    if(EXISTS ${regressions})
      list(APPEND inputs ${regressions})
    endif()
    add_test(NAME fuzz.${name}
             COMMAND ${target} -max_total_time=${RMPD_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -print_final_stats=1 -artifact_prefix=${findings}/${name}- ${inputs})
    math(EXPR limit "${RMPD_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT ${limit})
    target_link_libraries(${target} PRIVATE rmpd_fuzz_fixtures ${arg_LIBS} rmpd_warnings)
  else()
    # One replay executable for all targets: each target's entry point is renamed, so that six of
    # them can live in one program (CorpusReplayTest.cpp).
    set(target test_fuzz_replay)
    target_sources(${target} PRIVATE ${source} ${arg_SOURCES})
    set_source_files_properties(${source} PROPERTIES COMPILE_DEFINITIONS LLVMFuzzerTestOneInput=rmpdFuzz_${name})
    target_link_libraries(${target} PRIVATE ${arg_LIBS})
  endif()
endfunction()

rmpd_add_fuzz_target(bitmap_image BitmapImageFuzzer.cpp LIBS rmpd::bitmap)
rmpd_add_fuzz_target(ompl_app_config OmplAppConfigFuzzer.cpp LIBS rmpd::problems)
rmpd_add_fuzz_target(scene_manifest SceneManifestFuzzer.cpp LIBS rmpd::files)
rmpd_add_fuzz_target(stored_scene StoredSceneFuzzer.cpp LIBS rmpd::files)
rmpd_add_fuzz_target(wire_scene WireSceneFuzzer.cpp LIBS rmpd::idl rmpd_idl_wire)
# The server's request checks alone, not the whole rmpd::server (which the fuzz build would compile).
rmpd_add_fuzz_target(plan_request PlanRequestFuzzer.cpp SOURCES ${PROJECT_SOURCE_DIR}/server/RequestValidator.cpp
                     LIBS rmpd::idl rmpd_idl_wire rmpd::problems rmpd::planners)

if(NOT RMPD_FUZZ)
  add_executable(rmpd-fuzz-seeds SeedWriter.cpp)
  target_link_libraries(rmpd-fuzz-seeds PRIVATE rmpd::files rmpd::idl rmpd_idl_wire rmpd::problems rmpd_warnings)
endif()
