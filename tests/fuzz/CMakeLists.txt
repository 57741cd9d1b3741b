# libFuzzer targets for the scene parsers (SHADOWLAB_FUZZ=ON, clang): scripts/fuzz.sh builds
# and runs them for a bounded time with a seed corpus.
foreach(target fuzz_gltf fuzz_obj fuzz_scene_file)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE shadowlab_scene)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
