# Files at rest: the protobuf schema (scene_store.proto), the scene store's file format and the
# .pbtxt scene manifest. Protobuf is the format of files; the wire (idl/) reads none.

# Generated code is not ours: compiled apart, without rmpd_warnings, included as SYSTEM.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/proto)
add_library(rmpd_files_proto STATIC)
protobuf_generate(TARGET rmpd_files_proto LANGUAGE cpp PROTOS scene_store.proto
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/proto)
target_include_directories(rmpd_files_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/proto)
target_link_libraries(rmpd_files_proto PUBLIC protobuf::libprotobuf)
set_target_properties(rmpd_files_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(rmpd_files
  QueryProto.cpp
  SceneManifest.cpp
  SceneStoreFile.cpp
)
add_library(rmpd::files ALIAS rmpd_files)
target_include_directories(rmpd_files PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rmpd_files
  PUBLIC rmpd::core
  PRIVATE rmpd_files_proto rmpd::arms rmpd::geometry rmpd::problems rmpd_warnings)
