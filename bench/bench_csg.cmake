# bench_csg: the peer is OpenCSG (Debian libopencsg-dev), a C++ library reached through
# bench/csg_opencsg.cpp. OpenCSG calls GL through GLEW, whose runtime (libglew2.2) comes with
# it but without headers or a libGLEW.so link, so the versioned file is named; the peer's
# compatibility context is EGL, its GL calls go to GLVND's libGL. Without OpenCSG the bench
# runs advgl alone. The CPU ray caster of the tests is the reference for both.
find_library(OPENCSG_LIBRARY opencsg)
find_path(OPENCSG_INCLUDE_DIR opencsg.h)
find_library(GLEW_RUNTIME NAMES GLEW libGLEW.so.2.2)
pkg_check_modules(BENCH_CSG_GL QUIET IMPORTED_TARGET gl egl)
target_sources(bench_csg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/csg_opencsg.cpp
                                 ${PROJECT_SOURCE_DIR}/tests/common/csg_raycast.c)
target_include_directories(bench_csg PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_definitions(bench_csg PRIVATE "ADV_BENCH_SCENE_DIR=\"${PROJECT_SOURCE_DIR}/scenes\"")
if(OPENCSG_LIBRARY AND OPENCSG_INCLUDE_DIR AND GLEW_RUNTIME AND BENCH_CSG_GL_FOUND)
  target_include_directories(bench_csg PRIVATE ${OPENCSG_INCLUDE_DIR})
  target_link_libraries(bench_csg PRIVATE ${OPENCSG_LIBRARY} ${GLEW_RUNTIME} PkgConfig::BENCH_CSG_GL)
else()
  message(STATUS "bench_csg: OpenCSG, GLEW's runtime or GL/EGL not found; the bench runs advgl alone")
  target_compile_definitions(bench_csg PRIVATE ADV_BENCH_NO_OPENCSG=1)
endif()
