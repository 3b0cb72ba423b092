# cmake/fuzz.cmake — robustness: libFuzzer harnesses, their regression test,
# and the valgrind test label. Included from CMakeLists.txt.
#
#   VEHSIM_FUZZ=ON (needs clang: CC=clang cmake -S . -B build-fuzz -DVEHSIM_FUZZ=ON)
#     builds fuzz_road_text, fuzz_crg, fuzz_vehicle and fuzz_gnuplot_text (fuzz/*.c) with
#     -fsanitize=fuzzer,address,undefined against the core sources compiled
#     with the same sanitizers. Run them with `./run fuzz [seconds]`.
#   Always (when testing): replay_<harness>, the same harness sources built as
#     plain programs, and the CTest tests fuzz.regress.<harness>, which feed
#     every file of fuzz/regressions/<harness>/ and fuzz/corpus/<harness>/
#     through the readers (under ASan/UBSan in build-asan). Label "fuzz".
#   When valgrind is installed and the build is not sanitized: CTest tests
#     labelled "valgrind" (valgrind --leak-check=full --error-exitcode=1) on
#     the executable's main paths. Only those: ctest -L valgrind; everything
#     else: ctest -LE valgrind.

option(VEHSIM_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
set(VEHSIM_FUZZ_HARNESSES road_text crg vehicle gnuplot_text)

if(VEHSIM_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VEHSIM_FUZZ=ON needs clang (libFuzzer): configure with CC=clang "
                        "in a fresh build directory, e.g. build-fuzz/ (./run fuzz does)")
  endif()
  set(VEHSIM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined
      -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
  add_library(vehsim_core_fuzz STATIC ${VEHSIM_CORE_SOURCES})
  target_include_directories(vehsim_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/src/core)
  target_compile_options(vehsim_core_fuzz PRIVATE ${VEHSIM_FUZZ_FLAGS})
  target_link_libraries(vehsim_core_fuzz PUBLIC PkgConfig::FFTW PkgConfig::NLOPT Threads::Threads m)
  add_custom_target(fuzz)
  foreach(h ${VEHSIM_FUZZ_HARNESSES})
    add_executable(fuzz_${h} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${h}.c)
    target_compile_definitions(fuzz_${h} PRIVATE VEHSIM_LIBFUZZER)
    target_compile_options(fuzz_${h} PRIVATE ${VEHSIM_FUZZ_FLAGS})
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${h} PRIVATE vehsim_core_fuzz)
    add_dependencies(fuzz fuzz_${h})
  endforeach()
endif()

if(BUILD_TESTING)
  foreach(h ${VEHSIM_FUZZ_HARNESSES})
    add_executable(replay_${h} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${h}.c)
    target_link_libraries(replay_${h} PRIVATE vehsim_core)
    add_test(NAME fuzz.regress.${h}
             COMMAND replay_${h} ${PROJECT_SOURCE_DIR}/fuzz/regressions/${h}
                                 ${PROJECT_SOURCE_DIR}/fuzz/corpus/${h})
    set_tests_properties(fuzz.regress.${h} PROPERTIES LABELS "fuzz;unit")
  endforeach()

  find_program(VALGRIND_PROGRAM valgrind)
  if(VALGRIND_PROGRAM AND NOT VEHSIM_SANITIZE)
    set(vg ${VALGRIND_PROGRAM} --leak-check=full --error-exitcode=1 --errors-for-leak-kinds=definite,possible
           --quiet --suppressions=${PROJECT_SOURCE_DIR}/tests/data/hostile/valgrind.supp)
    set(vg_script ${PROJECT_SOURCE_DIR}/tests/data/hostile/valgrind_paths.lua)
    set(vg_out ${PROJECT_BINARY_DIR}/test-out/valgrind)
    add_test(NAME valgrind.eval COMMAND ${vg} $<TARGET_FILE:vehsim> -e "print(1)")
    foreach(what simulate crg plot errors)
      add_test(NAME valgrind.${what} COMMAND ${vg} $<TARGET_FILE:vehsim> ${vg_script} ${what} ${vg_out})
    endforeach()
    set_tests_properties(valgrind.eval valgrind.simulate valgrind.crg valgrind.plot valgrind.errors
      PROPERTIES LABELS "valgrind" TIMEOUT 600
      ENVIRONMENT "VEHSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};VEHSIM_SHARED_DIR=${VEHSIM_SHARED_DIR};VEHSIM_WORKERS=2")
  endif()
endif()
