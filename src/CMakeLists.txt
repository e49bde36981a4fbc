# libfixedgl: the engine and the fgl::Context C++ API. The drop-in C ABIs
# (libGL.so.1, libOSMesa.so.8 in shim/) link it, so every gl* entry point in a
# process reaches the same per-thread current context.
add_library(fixedgl SHARED
  core/context.cpp
  core/derived_state.cpp
  core/engine.cpp
  core/engine_arrays.cpp
  core/engine_light.cpp
  core/engine_pixels.cpp
  core/engine_query.cpp
  core/engine_state.cpp
  clip/clipper.cpp
  fragment/blend.cpp
  lighting/lighting.cpp
  primitive/assembly.cpp
  raster/line_setup.cpp
  raster/point_setup.cpp
  raster/shade.cpp
  raster/triangle_setup.cpp
  transform/matrix.cpp
  vertex/exact_processor.cpp
  vertex/vertex_processor.cpp
)
target_include_directories(fixedgl
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(fixedgl PUBLIC cxx_std_20)
set_target_properties(fixedgl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
# Internal headers for the shim libraries and white-box tests.
add_library(fixedgl_internal INTERFACE)
target_include_directories(fixedgl_internal INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fixedgl_internal INTERFACE fixedgl)
