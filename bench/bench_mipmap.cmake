# bench_mipmap: the peer is stb_image_resize (Debian: libstb-dev), header-only; the bench
# defines its implementation. Without it the bench runs advgl alone.
find_path(STB_IMAGE_RESIZE_INCLUDE_DIR stb/stb_image_resize.h)
if(STB_IMAGE_RESIZE_INCLUDE_DIR)
  target_include_directories(bench_mipmap PRIVATE ${STB_IMAGE_RESIZE_INCLUDE_DIR})
else()
  message(STATUS "bench_mipmap: stb_image_resize.h not found; the bench runs advgl alone")
  target_compile_definitions(bench_mipmap PRIVATE ADV_BENCH_NO_STB=1)
endif()
