# bench_dewarp: the peer is OpenCV (libopencv-dev, C++, which gl.dewarp needs too), through
# gl.dewarp's shim tests/gl/dewarp_opencv.cpp.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
target_sources(bench_dewarp PRIVATE ${PROJECT_SOURCE_DIR}/tests/gl/dewarp_opencv.cpp)
target_include_directories(bench_dewarp SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(bench_dewarp PRIVATE opencv_core opencv_imgproc opencv_calib3d)
