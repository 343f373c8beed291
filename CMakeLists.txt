cmake_minimum_required(VERSION 3.21)
project(advgl VERSION 0.1.0 DESCRIPTION "Programming with OpenGL: Advanced Rendering, as a C11 library"
        LANGUAGES C)

include(GNUInstallDirs)
include(CTest)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(ADVGL_WERROR "Treat warnings as errors" OFF)
set(ADVGL_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")
option(ADVGL_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(ADVGL_WERROR)
  add_compile_options(-Werror)
endif()
# POSIX (mkstemp, posix_spawn, clock_gettime) on top of strict C11.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(ADVGL_SANITIZE)
  add_compile_options(-fsanitize=${ADVGL_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ADVGL_SANITIZE})
endif()

if(ADVGL_FUZZ)
  # Coverage instrumentation for the library; the fuzz targets link -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
# Every external library once: advgl_dependency(PREFIX MODULE [GL]) finds pkg-config MODULE
# (PkgConfig::PREFIX for the layers below) and adds it to advgl.pc's Requires and to the link
# lists of the installed libraries (ADVGL_LINK) and, unless GL, of advgl_nogl (ADVGL_NOGL_LINK).
set(ADVGL_PC_REQUIRES "")
set(ADVGL_LINK "")
set(ADVGL_NOGL_LINK "")
macro(advgl_dependency prefix module)
  pkg_check_modules(${prefix} REQUIRED IMPORTED_TARGET ${module})
  string(APPEND ADVGL_PC_REQUIRES " ${module}")
  list(APPEND ADVGL_LINK ${${prefix}_LIBRARIES})
  if(NOT "${ARGN}" STREQUAL "GL")
    list(APPEND ADVGL_NOGL_LINK ${${prefix}_LIBRARIES})
  endif()
endmacro()
advgl_dependency(EPOXY epoxy GL)
advgl_dependency(GLFW glfw3 GL)
advgl_dependency(SPNG spng)
advgl_dependency(CGLM cglm)             # header-only: nothing to link
advgl_dependency(ASSIMP assimp)         # mesh import/export (advgl_io)
advgl_dependency(GLU glu GL)            # the polygon tessellator (advgl_gl)
advgl_dependency(JANSSON jansson)       # scene files (advgl_io)
advgl_dependency(ZLIB zlib)             # deflate tiles read (advgl_io)
advgl_dependency(TIFF libtiff-4)        # tiled (Big)TIFF files (advgl_io)
advgl_dependency(DEFLATE libdeflate)    # deflating TIFF tiles (advgl_io)
advgl_dependency(FREETYPE freetype2)    # glyphs, advances, kerning, SDF glyphs (advgl_io)
advgl_dependency(FONTCONFIG fontconfig) # finding a font file by family name (advgl_io)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)                              # the TIFF writer's threads
find_library(MATH_LIBRARY m REQUIRED)

set(ADVGL_GEN_DIR ${CMAKE_BINARY_DIR}/generated)
file(MAKE_DIRECTORY ${ADVGL_GEN_DIR})

# Embed every GLSL file of DIR into the target; declarations go to generated/HEADER.
function(advgl_embed_glsl target dir header)
  file(GLOB glsl CONFIGURE_DEPENDS ${dir}/*.vert ${dir}/*.frag ${dir}/*.geom ${dir}/*.glsl)
  if(NOT glsl)
    return()
  endif()
  get_filename_component(stem ${header} NAME_WE)
  set(out_c ${ADVGL_GEN_DIR}/${stem}.c)
  set(out_h ${ADVGL_GEN_DIR}/${header})
  add_custom_command(OUTPUT ${out_c} ${out_h}
    COMMAND ${CMAKE_COMMAND} -DOUT_C=${out_c} -DOUT_H=${out_h} "-DFILES=${glsl}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_glsl.cmake
    DEPENDS ${glsl} ${PROJECT_SOURCE_DIR}/cmake/embed_glsl.cmake
    COMMENT "Embedding GLSL from ${dir}" VERBATIM)
  target_sources(${target} PRIVATE ${out_c} ${out_h})
  target_include_directories(${target} PRIVATE ${ADVGL_GEN_DIR})
endfunction()

# One layer of DESIGN.md: an object library of src/DIR/*.c. GL_FREE layers get a
# force-included header that poisons GL, EGL and GLFW names, so a GL include there is a
# build error.
function(advgl_layer name dir)
  cmake_parse_arguments(L "GL_FREE" "" "USES" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${dir}/*.c)
  add_library(${name} OBJECT ${srcs})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                     PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${L_USES})
  if(L_GL_FREE)
    target_compile_options(${name} PRIVATE -include ${PROJECT_SOURCE_DIR}/cmake/no_gl.h)
  endif()
endfunction()

advgl_layer(advgl_core     core     GL_FREE)
advgl_layer(advgl_geom     geom     GL_FREE USES advgl_core PkgConfig::CGLM ${MATH_LIBRARY})
advgl_layer(advgl_image    image    GL_FREE USES advgl_core ${MATH_LIBRARY})
advgl_layer(advgl_io       io       GL_FREE USES advgl_geom advgl_image PkgConfig::SPNG PkgConfig::ASSIMP
                                   PkgConfig::JANSSON PkgConfig::ZLIB PkgConfig::TIFF PkgConfig::DEFLATE
                                   PkgConfig::FREETYPE PkgConfig::FONTCONFIG
                                   Threads::Threads)
advgl_layer(advgl_gl       gl       USES advgl_geom advgl_image PkgConfig::EPOXY PkgConfig::GLU)
advgl_layer(advgl_platform platform USES advgl_gl PkgConfig::EPOXY PkgConfig::GLFW)
advgl_layer(advgl_driver   driver   USES advgl_gl advgl_platform advgl_io)
advgl_embed_glsl(advgl_gl ${PROJECT_SOURCE_DIR}/src/gl/shaders advgl_gl_shaders.h)

set(ADVGL_LAYERS advgl_core advgl_geom advgl_image advgl_io advgl_platform advgl_gl advgl_driver)
set(ADVGL_OBJECTS "")
foreach(l IN LISTS ADVGL_LAYERS)
  list(APPEND ADVGL_OBJECTS $<TARGET_OBJECTS:${l}>)
endforeach()

# The GL-free layers alone, for CPU tests and tools that must not need GL.
add_library(advgl_nogl STATIC $<TARGET_OBJECTS:advgl_core> $<TARGET_OBJECTS:advgl_geom>
            $<TARGET_OBJECTS:advgl_image> $<TARGET_OBJECTS:advgl_io>)
target_include_directories(advgl_nogl PUBLIC ${PROJECT_SOURCE_DIR}/include ${CGLM_INCLUDE_DIRS})
target_link_libraries(advgl_nogl PUBLIC ${ADVGL_NOGL_LINK} pthread m)

# The installed libraries: every layer in one static and one shared library.
add_library(advgl STATIC ${ADVGL_OBJECTS})
add_library(advgl_shared SHARED ${ADVGL_OBJECTS})
set_target_properties(advgl_shared PROPERTIES OUTPUT_NAME advgl VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR})
foreach(t advgl advgl_shared)
  target_include_directories(${t} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${t} PUBLIC ${ADVGL_LINK} pthread m)
  target_include_directories(${t} PUBLIC ${CGLM_INCLUDE_DIRS} ${EPOXY_INCLUDE_DIRS})
endforeach()

# Demos: every demos/*.c defines `const adv_demo adv_demo_<file stem>`; the registry is
# generated from the file list, so a new demo is one new file.
file(GLOB ADVGL_DEMO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/*.c)
set(ADV_DEMO_DECLS "")
set(ADV_DEMO_ENTRIES "")
set(ADVGL_DEMO_NAMES "")
foreach(src IN LISTS ADVGL_DEMO_SOURCES)
  get_filename_component(n ${src} NAME_WE)
  list(APPEND ADVGL_DEMO_NAMES ${n})
  string(APPEND ADV_DEMO_DECLS "extern const adv_demo adv_demo_${n};\n")
  string(APPEND ADV_DEMO_ENTRIES "    &adv_demo_${n},\n")
endforeach()
configure_file(cmake/demo_registry.c.in ${ADVGL_GEN_DIR}/demo_registry.c @ONLY)
# demos/common: helpers several demos share (not demos themselves, so not registered).
file(GLOB ADVGL_DEMO_COMMON CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/demos/common/*.c)
add_library(advgl_demos STATIC ${ADVGL_DEMO_SOURCES} ${ADVGL_DEMO_COMMON}
            ${ADVGL_GEN_DIR}/demo_registry.c)
target_include_directories(advgl_demos PRIVATE ${PROJECT_SOURCE_DIR}/demos/common)
target_link_libraries(advgl_demos PUBLIC advgl)
advgl_embed_glsl(advgl_demos ${PROJECT_SOURCE_DIR}/demos/shaders demo_shaders.h)

# The command-line tool, at build/advgl.
file(GLOB ADVGL_TOOL_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tools/*.c)
add_executable(advgl_cli ${ADVGL_TOOL_SOURCES})
set_target_properties(advgl_cli PROPERTIES OUTPUT_NAME advgl RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(advgl_cli PRIVATE advgl_demos advgl)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
add_subdirectory(bench EXCLUDE_FROM_ALL)

# ---- install: headers, libadvgl.a, libadvgl.so, advgl, CMake package, pkg-config --------
install(DIRECTORY include/advgl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS advgl advgl_shared EXPORT advglTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS advgl_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT advglTargets NAMESPACE advgl:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/advgl)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/advglConfig.cmake.in ${CMAKE_BINARY_DIR}/advglConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/advgl)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/advglConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/advglConfig.cmake ${CMAKE_BINARY_DIR}/advglConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/advgl)
# Relocatable: the prefix is found from the .pc file's own location.
file(RELATIVE_PATH ADVGL_PC_TO_PREFIX ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig
     ${CMAKE_INSTALL_PREFIX})
configure_file(cmake/advgl.pc.in ${CMAKE_BINARY_DIR}/advgl.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/advgl.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
