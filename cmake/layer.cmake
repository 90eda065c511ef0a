# ndacatch_layer(<layer> DEPS <targets...> [PRIVATE_DEPS <...>] [SYSTEM_INCLUDES <dirs...>])
#
# One static library per layer folder: ndacatch_<layer> from every
# cpp/src/<layer>/*.cpp, its headers in cpp/include/ndacatch/<layer>/. DEPS are
# the layers (or libraries) below it that its headers expose; PRIVATE_DEPS and
# SYSTEM_INCLUDES stay inside it. Each layer is installed and exported as
# ndacatch::ndacatch_<layer> (cmake/install.cmake).
function(ndacatch_layer layer)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS;SYSTEM_INCLUDES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/src/${layer}/*.cpp)
  add_library(ndacatch_${layer} STATIC ${sources})
  target_include_directories(ndacatch_${layer} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include> $<INSTALL_INTERFACE:include>)
  if(ARG_SYSTEM_INCLUDES)
    target_include_directories(ndacatch_${layer} SYSTEM PRIVATE ${ARG_SYSTEM_INCLUDES})
  endif()
  target_link_libraries(ndacatch_${layer} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(ndacatch_${layer} PRIVATE -Wall -Wextra -Wpedantic)
  # The C++ library for programs of its users (component "dev", kept out of the wheel).
  install(TARGETS ndacatch_${layer} EXPORT ndacatchTargets ARCHIVE DESTINATION lib COMPONENT dev)
  set_property(GLOBAL APPEND PROPERTY NDACATCH_LAYERS ${layer})  # tests/cpp walks these
endfunction()
