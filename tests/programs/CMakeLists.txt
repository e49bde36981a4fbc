# Teaching programs, built exactly as a student builds them
# (cc prog.c -lGL -lGLU -lglut -lm) against fixedgl's libGL.so.1 and
# libglut.so.3, and run headless: each test runs a program for a few frames on
# fixedgl and checks the PNGs (not blank, the right count). Every program is
# also built against the system libraries and compared with Mesa frame by frame
# by fixedgl-compare (tools/tests: tools_student_compare_NAME).
find_library(FIXEDGL_PROGRAMS_GLU NAMES GLU)
if(NOT FIXEDGL_PROGRAMS_GLU)
  message(WARNING "tests/programs: libGLU not found (Debian: libglu1-mesa-dev); teaching programs disabled")
  return()
endif()

set(FIXEDGL_PROGRAMS_OUT ${CMAKE_CURRENT_BINARY_DIR}/frames)
set(FIXEDGL_PROGRAMS_DRIVER ${CMAKE_CURRENT_LIST_DIR}/run_program.cmake)
set(FIXEDGL_PROGRAMS_TOOL "")
if(TARGET fixedgl_glut_frames)
  set(FIXEDGL_PROGRAMS_TOOL $<TARGET_FILE:fixedgl_glut_frames>)
endif()

# fixedgl_program(NAME FRAMES [EVENTS file] [BLANK_BEFORE k] [LIBS lib...] [FIXEDGL_ONLY])
#   LIBS: more libraries, linked before -lGL (e.g. GLEW); FIXEDGL_ONLY: no Mesa run
#   (for programs whose checks are about fixedgl's own libGL, not pixels).
function(fixedgl_program name frames)
  cmake_parse_arguments(P "FIXEDGL_ONLY" "EVENTS;BLANK_BEFORE" "LIBS" ${ARGN})
  add_executable(prog_${name} ${CMAKE_CURRENT_LIST_DIR}/${name}.c)
  set_target_properties(prog_${name} PROPERTIES OUTPUT_NAME ${name}
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(prog_${name} PRIVATE ${P_LIBS} fixedgl_gl ${FIXEDGL_PROGRAMS_GLU} fixedgl_glut m)
  set(events "")
  if(P_EVENTS)
    set(events -DEVENTS=${CMAKE_CURRENT_LIST_DIR}/${P_EVENTS})
  endif()
  set(blank "")
  if(P_BLANK_BEFORE)
    set(blank -DBLANK_BEFORE=${P_BLANK_BEFORE})
  endif()
  add_test(NAME glut_program_${name}
    COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:prog_${name}> -DOUT=${FIXEDGL_PROGRAMS_OUT}/fixedgl/${name}
            -DFRAMES=${frames} ${events} ${blank} -DTOOL=${FIXEDGL_PROGRAMS_TOOL} -P ${FIXEDGL_PROGRAMS_DRIVER})
  set_tests_properties(glut_program_${name} PROPERTIES LABELS "glut;programs" TIMEOUT 120
    FIXTURES_SETUP glut_frames_fixedgl_${name})
  # The comparison with Mesa is tools/tests' job: the program is built there
  # against the system libraries, as a student builds it, and fixedgl-compare
  # runs it on fixedgl and on Mesa (tools_student_compare_NAME).
  if(NOT P_FIXEDGL_ONLY)
    set_property(GLOBAL APPEND PROPERTY FIXEDGL_TEACHING_PROGRAMS "${name}|${frames}|${P_EVENTS}")
  endif()
endfunction()

fixedgl_program(hello 2)
fixedgl_program(spin_cube 6)
fixedgl_program(smooth 2)
fixedgl_program(lit_sphere 2)
fixedgl_program(teapot_grid 2)
fixedgl_program(moving_light 8)
fixedgl_program(robot_arm 10 EVENTS robot_arm.events)
fixedgl_program(stroke_text 4)
fixedgl_program(shapes 3)
fixedgl_program(planet 7 EVENTS planet.events)
fixedgl_program(click_points 7 EVENTS click_points.events)
fixedgl_program(subwindows 4)
fixedgl_program(cube 2)
fixedgl_program(model_transforms 5 EVENTS model_transforms.events)
fixedgl_program(material_grid 2)
fixedgl_program(color_material 5 EVENTS color_material.events)
fixedgl_program(teapot_materials 4)
fixedgl_program(scene 4 EVENTS scene.events)
fixedgl_program(projected_shadow 6)
fixedgl_program(subdivided_sphere 6 EVENTS subdivided_sphere.events)
fixedgl_program(clip_planes 5)
fixedgl_program(lines_stipple 2)
fixedgl_program(glu_quadrics 4)

# A GLEW program (-lGLEW -lGL -lglut): GLEW loads against fixedgl's libGL (it
# needs glXGetProcAddressARB, glXQueryVersion, glXGetClientString) and glewInit
# does not crash; the program checks the GLEW_* flags against GL_VERSION and
# GL_EXTENSIONS itself. fixedgl only: GLEW's answers depend on the GL's strings,
# which differ from Mesa's by design.
find_library(FIXEDGL_PROGRAMS_GLEW NAMES GLEW)
if(FIXEDGL_PROGRAMS_GLEW)
  fixedgl_program(glew_init 2 LIBS ${FIXEDGL_PROGRAMS_GLEW} FIXEDGL_ONLY)
else()
  message(WARNING "tests/programs: libGLEW not found (Debian: libglew-dev); glew_init disabled")
endif()

# Bitmap text (glutBitmapCharacter: glRasterPos + glBitmap).
fixedgl_program(bitmap_text 2)

# Tier 2 teaching programs (docs: ../shared/research/teaching-code-api.md §4.2)
# that fixedgl already draws identically to Mesa on every frame.
fixedgl_program(fog 6 EVENTS fog.events)               # GL_EXP / GL_EXP2 / GL_LINEAR fog, keys
fixedgl_program(alpha 5 EVENTS alpha.events)           # blending, drawing order
fixedgl_program(alpha3d 7 EVENTS alpha3d.events)       # translucent over opaque, glDepthMask
fixedgl_program(stencil 5 EVENTS stencil.events)       # a diamond stencil mask, EQUAL / NOTEQUAL
fixedgl_program(torus 6 EVENTS torus.events)           # a display-list torus, list rebuilt
fixedgl_program(font 5 EVENTS font.events)             # glBitmap font, a list per character, glCallLists
fixedgl_program(bezcurve 6 EVENTS bezcurve.events)     # glMap1f, glEvalCoord1f, glEvalMesh1
fixedgl_program(bezsurf 5 EVENTS bezsurf.events)       # glMap2f, wire iso-lines
fixedgl_program(bezmesh 6 EVENTS bezmesh.events)       # lit patch: GL_AUTO_NORMAL, glEvalMesh2 fill/line/point
fixedgl_program(surface 6 EVENTS surface.events)       # GLU NURBS surface, fill / outline, tolerance
fixedgl_program(trim 5 EVENTS trim.events)             # trimmed GLU NURBS surface (pwl + NURBS trim loops)
fixedgl_program(tess 7 EVENTS tess.events)             # GLU tessellator: holes, self-intersecting star, combine
fixedgl_program(checker 5 EVENTS checker.events)       # glTexImage2D, NEAREST/LINEAR filters, REPEAT/CLAMP, DECAL/MODULATE
fixedgl_program(mipmap 6 EVENTS mipmap.events)         # mip levels one by one, every *_MIPMAP_* min filter
fixedgl_program(texbind 5 EVENTS texbind.events)       # texture objects, glTexSubImage2D, GL_REPLACE
fixedgl_program(accanti 5 EVENTS accanti.events)       # accumulation buffer: jittered antialiasing
fixedgl_program(dof 5 EVENTS dof.events)               # accumulation buffer: depth of field
fixedgl_program(image 6 EVENTS image.events)           # glDrawPixels, glPixelZoom, glCopyPixels
fixedgl_program(picksquare 6 EVENTS picksquare.events) # selection: name stack, hit records
fixedgl_program(pickdepth 5 EVENTS pickdepth.events)   # selection: hit records with depth ranges
fixedgl_program(feedback 4 EVENTS feedback.events)     # feedback: GL_3D_COLOR, glPassThrough
fixedgl_program(aaline 6 EVENTS aaline.events)         # GL_LINE_SMOOTH with SRC_ALPHA blending, widths, toggled

# Tier 2 teaching programs waiting for a feature that is not implemented yet:
# NOT registered as tests. Each entry is "name|frames|feature it waits for";
# every one has a name.events script. When the feature lands and
#   fixedgl-compare --frames N --events name.events -- ./name
# reports 0 differing pixels on every frame, move the entry up as
# fixedgl_program(name N EVENTS name.events).
set(FIXEDGL_PENDING_PROGRAMS
  # texgen: frames 0-4 and 6 are identical; frame 5 (the sphere map's first
  # frame) has 1 pixel of 72000 one step off (R 101 vs Mesa's 102, linear
  # filtering): not yet understood, so not registered.
  "texgen|7|textures: glTexImage1D, glTexGen OBJECT_LINEAR / EYE_LINEAR / SPHERE_MAP")

# The headless back end's error handling: bad settings stop the program with a
# clear message and a non-zero exit (2).
set(_bad_env
  "frames|FIXEDGL_GLUT_FRAMES=abc|FIXEDGL_GLUT_FRAMES='abc'"
  "size|FIXEDGL_GLUT_SIZE=640by480|FIXEDGL_GLUT_SIZE='640by480'"
  "backend|FIXEDGL_GLUT_BACKEND=vulkan|FIXEDGL_GLUT_BACKEND='vulkan'"
  "output|FIXEDGL_GLUT_OUTPUT=/proc/fixedgl-no-such-folder|cannot create the folder"
  "events|FIXEDGL_GLUT_EVENTS=${CMAKE_CURRENT_LIST_DIR}/bad.events|bad.events:2: unknown special key 'NOPE'")
foreach(case IN LISTS _bad_env)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 what)
  list(GET parts 1 setting)
  list(GET parts 2 message)
  add_test(NAME glut_headless_rejects_bad_${what}
    COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:prog_hello> -DFRAMES=1 -DENV=${setting} -DEXPECT_RC=2
            "-DEXPECT_ERR=${message}" -P ${FIXEDGL_PROGRAMS_DRIVER})
  set_tests_properties(glut_headless_rejects_bad_${what} PROPERTIES LABELS "glut" TIMEOUT 60)
endforeach()

# The GLUT's own tests (built in shim/glut/tests).
if(TARGET glut_shapes_test)
  add_test(NAME glut_shapes COMMAND glut_shapes_test)
  set_tests_properties(glut_shapes PROPERTIES LABELS "unit;glut" TIMEOUT 60)
endif()
if(TARGET glut_api_test)
  set(_api_env FIXEDGL_GLUT_FRAMES=8 FIXEDGL_GLUT_SCREEN=640x480 FIXEDGL_GLUT_QUIET=1
    FIXEDGL_GLUT_EVENTS=${FIXEDGL_GLUT_TESTS_DIR}/api_test.events)
  add_test(NAME glut_api COMMAND ${CMAKE_COMMAND} -E env ${_api_env} $<TARGET_FILE:glut_api_test>)
  set_tests_properties(glut_api PROPERTIES LABELS "unit;glut" TIMEOUT 60)
  if(TARGET fixedgl_glut_mesa)
    add_test(NAME glut_api_mesa COMMAND ${CMAKE_COMMAND} -E env ${_api_env} LD_LIBRARY_PATH=${FIXEDGL_LIB_DIR}/mesa
      GALLIUM_DRIVER=llvmpipe $<TARGET_FILE:glut_api_test>)
    set_tests_properties(glut_api_mesa PROPERTIES LABELS "unit;glut;mesa" TIMEOUT 60)
  endif()
endif()

# The GLUT's window back end (Xvfb screenshots and X input; shim/glut/tests).
include(${FIXEDGL_GLUT_TESTS_DIR}/window_tests.cmake)
