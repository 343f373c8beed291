# bench_tile: the default scene is found in the source tree whatever the working directory.
target_compile_definitions(bench_tile PRIVATE "ADV_BENCH_SCENE_DIR=\"${PROJECT_SOURCE_DIR}/scenes\"")
