# libfixedgl: the engine and the fgl::Context C++ API. The drop-in C ABIs
# (libGL.so.1, libOSMesa.so.8 in shim/) link it, so every gl* entry point in a
# process reaches the same per-thread current context.
add_library(fixedgl SHARED
  core/context.cpp
  core/derived_state.cpp
  core/derived_texture.cpp
  core/engine.cpp
  core/engine_arrays.cpp
  core/engine_attrib.cpp
  core/engine_eval.cpp
  core/engine_fog.cpp
  core/engine_light.cpp
  core/engine_lists.cpp
  core/engine_pixels.cpp
  core/engine_query.cpp
  core/engine_raster.cpp
  core/engine_state.cpp
  core/engine_texture.cpp
  core/engine_select.cpp
  core/engine_accum.cpp
  framebuffer/accum.cpp
  select/feedback.cpp
  texture/texture_image.cpp
  texture/sampler.cpp
  pixels/pixel_transfer.cpp
  pixels/draw_pixels.cpp
  clip/clipper.cpp
  eval/casteljau.cpp
  eval/evaluator.cpp
  fragment/blend.cpp
  lists/display_list.cpp
  pixels/bitmap.cpp
  pixels/raster_pos.cpp
  lighting/host_features.cpp
  lighting/lighting.cpp
  lighting/lighting_fma.cpp
  lighting/lighting_nofma.cpp
  primitive/assembly.cpp
  raster/line_setup.cpp
  raster/point_setup.cpp
  raster/shade.cpp
  raster/shade_fma.cpp
  raster/shade_nofma.cpp
  raster/smooth_prims.cpp
  raster/triangle_setup.cpp
  transform/matrix.cpp
  vertex/exact_processor.cpp
  vertex/texcoords.cpp
  vertex/vertex_processor.cpp
)
target_include_directories(fixedgl
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(fixedgl PUBLIC cxx_std_20)
# The FMA variant of the pixel kernels is compiled for FMA + SSE4.1 hosts and
# selected at run time (raster/shade.cpp); -ffp-contract=off still forbids any
# fusion the code does not ask for.
set_source_files_properties(raster/shade_fma.cpp lighting/lighting_fma.cpp PROPERTIES COMPILE_OPTIONS "-mfma;-msse4.1")
set_target_properties(fixedgl PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0)
# Internal headers for the shim libraries and white-box tests.
add_library(fixedgl_internal INTERFACE)
target_include_directories(fixedgl_internal INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fixedgl_internal INTERFACE fixedgl)

# Install into the private lib/fixedgl folder (cmake/FixedglInstall.cmake, tools/README.md).
# install(TARGETS) stays in the directory that creates a target: only there does
# CMake's install-time RPATH rewrite match the build RPATH.
include(GNUInstallDirs)
install(TARGETS fixedgl EXPORT fixedglTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fixedgl
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
