# The loaders under fuzzing (README "Sanitizers and fuzzing"): one harness <target>_fuzz.cpp per
# loader, its seed inputs in corpus/<target>/ and every input a fuzz run found a bug with in
# regressions/<target>/.
#   Every build: uavnav_fuzz_replay_<target> (the harness with replay_main.cpp) runs every seed
#                and regression input once: ctest fuzz_replay/<target>.
#   UAVNAV_FUZZ (the fuzz preset, clang): uavnav_fuzz_<target> is a libFuzzer binary; ctest
#                fuzz/<target> (label fuzz) fuzzes it for UAVNAV_FUZZ_SECONDS.
set(UAVNAV_FUZZ_SECONDS 30 CACHE STRING
    "Seconds each target fuzzes under ctest -L fuzz (the environment variable of the same name overrides)")

set(FUZZ_TARGETS scenario env_config supervisor_config training_config bench_config sweep_config
                 checkpoint recording map_file)
set(FUZZ_LINK_scenario uavnav::planning)  # the layout generator's path check is OMPL's
set(FUZZ_LINK_checkpoint uavnav::policy)
set(FUZZ_LINK_map_file uavnav::geometry)  # OctoMap and mesh files (docs/map_files.md)
set(FUZZ_LINK_env_config uavnav::hybrid)
set(FUZZ_LINK_supervisor_config uavnav::hybrid)
foreach(target ${FUZZ_TARGETS})
  if(NOT DEFINED FUZZ_LINK_${target})
    set(FUZZ_LINK_${target} uavnav::experiments)
  endif()
  if(NOT TARGET ${FUZZ_LINK_${target}})
    continue()
  endif()
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})

  add_executable(uavnav_fuzz_replay_${target} ${target}_fuzz.cpp replay_main.cpp)
  target_link_libraries(uavnav_fuzz_replay_${target} PRIVATE ${FUZZ_LINK_${target}} uavnav_warnings)
  add_test(NAME fuzz_replay/${target} COMMAND uavnav_fuzz_replay_${target} ${seeds} ${regressions})
  set_tests_properties(fuzz_replay/${target} PROPERTIES LABELS fuzz_replay)

  if(UAVNAV_FUZZ)
    add_executable(uavnav_fuzz_${target} ${target}_fuzz.cpp)
    target_link_libraries(uavnav_fuzz_${target} PRIVATE ${FUZZ_LINK_${target}} uavnav_warnings)
    target_link_options(uavnav_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz/${target}
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:uavnav_fuzz_${target}>
              ${CMAKE_CURRENT_BINARY_DIR}/${target} ${UAVNAV_FUZZ_SECONDS} ${seeds} ${regressions})
    # No TIMEOUT property: libFuzzer stops itself after the fuzzing time (-max_total_time), and
    # a fixed property would cut off longer runs asked for through the environment (ctest's
    # default limit, 1500 s, or --timeout still applies).
    set_tests_properties(fuzz/${target} PROPERTIES LABELS fuzz)
  endif()
endforeach()

# The checkpoint seeds, written by the library's own writer (not a test); run it again after a
# format change: uavnav_fuzz_make_checkpoint_seeds <source>/tests/fuzz/corpus/checkpoint. The
# recording seed is the first 3 steps of `uavnav eval --controller straight --record` on
# paper_test (the arrays cut to 3 entries a step, "steps": 2); the version 2 seed likewise of
# `--scenario configs/scenarios/generated_test.yaml --episodes 1 --seed 1000009`.
add_executable(uavnav_fuzz_make_checkpoint_seeds make_checkpoint_seeds.cpp)
target_link_libraries(uavnav_fuzz_make_checkpoint_seeds PRIVATE uavnav::policy uavnav_warnings)
