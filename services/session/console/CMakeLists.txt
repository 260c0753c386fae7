# The operator console (console.h): pages from www/ compiled in (re-run on edit),
# the handler, and the flags that attach it to a server's metrics listener.
set(TTR_CONSOLE_FILES)
foreach(asset index.html login.html console.js console.css)
  string(TOUPPER ${asset} var)
  string(REPLACE "." "_" var ${var})
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/www/${asset} TTR_CONSOLE_${var})
  list(APPEND TTR_CONSOLE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/www/${asset})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${TTR_CONSOLE_FILES})
configure_file(console_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/console_assets.cc @ONLY)

ttr_cc_library(NAME session_console
  SRCS console.cc ${CMAKE_CURRENT_BINARY_DIR}/console_assets.cc
  DEPS session_lib ttr_common_authorization ttr_common_metrics protobuf::libprotobuf absl::strings
       absl::statusor)
ttr_cc_library(NAME session_console_flags SRCS console_flags.cc
  DEPS session_console session_service ttr_common_server ttr_common_authorization absl::flags
       spdlog::spdlog)
