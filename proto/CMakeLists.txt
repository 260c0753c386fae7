# Code generation happens here, once: one library per .proto file.
set(TTR_GEN_DIR ${PROJECT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${TTR_GEN_DIR})

# ttr_proto_library(NAME lib PROTO ttr/v1/x.proto [GRPC] DEPS other_proto_libs)
function(ttr_proto_library)
  cmake_parse_arguments(A "GRPC" "NAME;PROTO" "DEPS" ${ARGN})
  get_filename_component(stem ${A_PROTO} NAME_WE)
  get_filename_component(dir ${A_PROTO} DIRECTORY)
  set(out ${TTR_GEN_DIR}/${dir}/${stem}.pb.cc ${TTR_GEN_DIR}/${dir}/${stem}.pb.h)
  set(args --cpp_out=${TTR_GEN_DIR})
  if(A_GRPC)
    list(APPEND out ${TTR_GEN_DIR}/${dir}/${stem}.grpc.pb.cc ${TTR_GEN_DIR}/${dir}/${stem}.grpc.pb.h)
    list(APPEND args --grpc_out=${TTR_GEN_DIR} --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN})
  endif()
  add_custom_command(
    OUTPUT ${out}
    COMMAND protobuf::protoc ARGS ${args} -I ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/${A_PROTO}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${A_PROTO}
    COMMENT "protoc ${A_PROTO}")
  set_property(DIRECTORY APPEND PROPERTY TTR_GENERATED ${out})
  list(FILTER out INCLUDE REGEX "\\.cc$")
  add_library(${A_NAME} STATIC ${out})
  target_include_directories(${A_NAME} PUBLIC ${TTR_GEN_DIR})
  target_link_libraries(${A_NAME} PUBLIC protobuf::libprotobuf gRPC::grpc++ ${A_DEPS})
  ttr_use_pch(${A_NAME} base)  # The generated code: third-party headers only.
endfunction()

ttr_proto_library(NAME ttr_common_proto PROTO ttr/v1/common.proto)
ttr_proto_library(NAME ttr_captioning_proto PROTO ttr/v1/captioning.proto GRPC DEPS ttr_common_proto)
ttr_proto_library(NAME ttr_language_proto PROTO ttr/v1/language.proto GRPC DEPS ttr_common_proto)
ttr_proto_library(NAME ttr_grounding_proto PROTO ttr/v1/grounding.proto GRPC DEPS ttr_common_proto)
ttr_proto_library(NAME ttr_dialogue_proto PROTO ttr/v1/dialogue.proto GRPC DEPS ttr_common_proto)
ttr_proto_library(NAME ttr_session_proto PROTO ttr/v1/session.proto GRPC DEPS ttr_common_proto ttr_grounding_proto)

# Client-only copies of the standard gRPC contracts (never linked into servers).
ttr_proto_library(NAME grpc_health_client_proto PROTO grpc/health/v1/health.proto GRPC)
ttr_proto_library(NAME grpc_reflection_client_proto PROTO grpc/reflection/v1alpha/reflection.proto GRPC)

# Every generated header and source: the precompiled headers of cmake/ttr_build_speed.cmake
# include the generated headers, so they are generated before anything compiles.
get_property(generated DIRECTORY PROPERTY TTR_GENERATED)
add_custom_target(ttr_proto_gen DEPENDS ${generated})

add_library(ttr_protos INTERFACE)
target_link_libraries(ttr_protos INTERFACE ttr_common_proto ttr_captioning_proto
  ttr_language_proto ttr_grounding_proto ttr_dialogue_proto ttr_session_proto)
