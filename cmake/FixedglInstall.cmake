# Install rules for the library symlinks, the public header, the CMake package
# and the pkg-config files (included from tools/CMakeLists.txt, after every
# library target exists; the libraries' own install(TARGETS) sit next to their
# definitions in src/, shim/ and shim/glut/). Layout under the prefix P:
#   P/lib/fixedgl/        libfixedgl, libGL.so.1 (+ libOpenGL.so.0), libOSMesa.so.8,
#                         libglut.so.3 (+ libglut.so.3.12): a private folder, so they
#                         never shadow the system libGL; each finds the others by $ORIGIN
#   P/lib/fixedgl/mesa/   the same GLUT over the system Mesa + the libGL/libOpenGL stubs
#   P/include/fixedgl/    context.hpp (the fgl::Context API)
#   P/lib/cmake/fixedgl/  find_package(fixedgl): fixedgl::fixedgl, fixedgl::GL,
#                         fixedgl::OSMesa, fixedgl::glut
#   P/lib/pkgconfig/      fixedgl.pc (the Context API), fixedgl-gl.pc (libGL; its folder
#                         also has libglut and libOSMesa)
# The library folder relative to the prefix is FIXEDGL_INSTALL_PRIVATE_LIBDIR.
include(CMakePackageConfigHelpers)

set(_priv ${FIXEDGL_INSTALL_PRIVATE_LIBDIR})
set(_cmakedir ${CMAKE_INSTALL_LIBDIR}/cmake/fixedgl)

# The libraries themselves are installed by install(TARGETS ... EXPORT fixedglTargets)
# next to their definitions (src/, shim/, shim/glut/): CMake's install-time RPATH
# rewrite only matches the build RPATH in the directory that made the target.
set_target_properties(fixedgl PROPERTIES EXPORT_NAME fixedgl)
set_target_properties(fixedgl_gl PROPERTIES EXPORT_NAME GL)
set_target_properties(fixedgl_osmesa PROPERTIES EXPORT_NAME OSMesa)
if(TARGET fixedgl_glut)
  set_target_properties(fixedgl_glut PROPERTIES EXPORT_NAME glut)
endif()

# The build makes these names as POST_BUILD symlinks; the install makes them
# again (a relative link, so the prefix stays relocatable; DESTDIR honoured).
install(CODE "
  set(_d \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_priv}\")
  message(STATUS \"Installing: \${_d}/libOpenGL.so.0 -> libGL.so.1\")
  file(CREATE_LINK libGL.so.1 \"\${_d}/libOpenGL.so.0\" SYMBOLIC)
")
if(TARGET fixedgl_glut)
  install(CODE "
    set(_d \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_priv}\")
    message(STATUS \"Installing: \${_d}/libglut.so.3.12 -> $<TARGET_FILE_NAME:fixedgl_glut>\")
    file(CREATE_LINK $<TARGET_FILE_NAME:fixedgl_glut> \"\${_d}/libglut.so.3.12\" SYMBOLIC)
  ")
endif()

# The Mesa side (present when the build found the system libOSMesa); its DT_RPATH
# names the system library folder, which is the same after install.
if(TARGET fixedgl_glut_mesa)
  install(CODE "
    set(_d \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_priv}/mesa\")
    message(STATUS \"Installing: \${_d}/libglut.so.3.12 -> $<TARGET_FILE_NAME:fixedgl_glut_mesa>\")
    file(CREATE_LINK $<TARGET_FILE_NAME:fixedgl_glut_mesa> \"\${_d}/libglut.so.3.12\" SYMBOLIC)
  ")
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/fixedgl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")

# CMake package: relocatable (paths relative to the config file's location).
install(EXPORT fixedglTargets NAMESPACE fixedgl:: DESTINATION ${_cmakedir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/fixedglConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/fixedglConfig.cmake
  INSTALL_DESTINATION ${_cmakedir}
  PATH_VARS FIXEDGL_INSTALL_PRIVATE_LIBDIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/fixedglConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/fixedglConfig.cmake ${PROJECT_BINARY_DIR}/cmake/fixedglConfigVersion.cmake
  DESTINATION ${_cmakedir})

# pkg-config: written at install time, so `cmake --install --prefix P` gets
# absolute paths to P (a relative ${pcfiledir} prefix would put a relative
# rpath into a program when PKG_CONFIG_PATH is relative). DESTDIR is not part of them.
set(_pcdir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
foreach(pc fixedgl fixedgl-gl)
  install(CODE "
    set(FIXEDGL_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
    set(FIXEDGL_PC_INCLUDEDIR \"${CMAKE_INSTALL_INCLUDEDIR}\")
    set(FIXEDGL_PC_LIBDIR \"${_priv}\")
    set(FIXEDGL_PC_VERSION \"${PROJECT_VERSION}\")
    set(_pc \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${_pcdir}/${pc}.pc\")
    message(STATUS \"Installing: \${_pc}\")
    configure_file(\"${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in\" \"\${_pc}\" @ONLY)
  ")
endforeach()
