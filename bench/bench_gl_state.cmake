# bench_gl_state measures the internal save/restore mechanism (src/gl/gl_state.c) directly.
target_include_directories(bench_gl_state PRIVATE ${PROJECT_SOURCE_DIR}/src/gl)
