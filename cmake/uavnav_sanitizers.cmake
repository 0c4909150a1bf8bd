# Sanitizer builds (README "Sanitizers and fuzzing"). ASan and UBSan must instrument every
# translation unit and link their runtime into every binary, so unlike the warnings they are set
# for the whole tree here (before any target is defined), not per target.
#   UAVNAV_SANITIZE  (preset sanitize): -fsanitize=address,undefined, no recovery: the first
#                    report aborts the test that hit it.
#   UAVNAV_FUZZ      (preset fuzz, clang): the same plus libFuzzer's coverage instrumentation
#                    (fuzzer-no-link); tests/fuzz links -fsanitize=fuzzer into its targets.
set(UAVNAV_SANITIZER_LINK_FLAGS "")
if(UAVNAV_SANITIZE OR UAVNAV_FUZZ)
  set(UAVNAV_SANITIZER_LINK_FLAGS -fsanitize=address,undefined)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(UAVNAV_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "UAVNAV_FUZZ needs clang (libFuzzer): configure with the fuzz preset "
                          "or -DCMAKE_CXX_COMPILER=clang++ (Debian: clang, libclang-rt-14-dev)")
    endif()
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
  add_link_options(${UAVNAV_SANITIZER_LINK_FLAGS})
endif()
