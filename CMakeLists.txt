cmake_minimum_required(VERSION 3.20)
project(vehsim VERSION 0.1.0 LANGUAGES C)

# vehsim: a C core (no Lua inside), thin Lua bindings, and the `vehsim`
# executable that embeds Lua 5.4. See README.md and ../shared/DESIGN.md.

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VEHSIM_WERROR "Treat warnings as errors" OFF)
option(VEHSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# POSIX (readlink, mkstemp, clock_gettime, strnlen) on top of strict C11
add_compile_definitions(_POSIX_C_SOURCE=200809L)
add_compile_options(-Wall -Wextra)
if(VEHSIM_WERROR)
  add_compile_options(-Werror)
endif()
if(VEHSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
pkg_check_modules(LAPACK REQUIRED IMPORTED_TARGET lapack)  # dgeev: modes (linear.c)
find_library(LFS_LIBRARY NAMES lua5.4-filesystem liblua5.4-filesystem.so.0
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
if(NOT LFS_LIBRARY)
  message(FATAL_ERROR "LuaFileSystem for Lua 5.4 not found: apt-get install lua-filesystem")
endif()
find_library(READLINE_LIBRARY NAMES readline)
find_path(READLINE_INCLUDE_DIR readline/readline.h)
if(NOT READLINE_LIBRARY OR NOT READLINE_INCLUDE_DIR)
  message(FATAL_ERROR "GNU readline not found: apt-get install libreadline-dev")
endif()

# ---- core: plain C, no Lua --------------------------------------------------
file(GLOB VEHSIM_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.c)
add_library(vehsim_core STATIC ${VEHSIM_CORE_SOURCES})
target_include_directories(vehsim_core PUBLIC ${PROJECT_SOURCE_DIR}/src/core)
find_package(Threads REQUIRED)
target_link_libraries(vehsim_core PUBLIC PkgConfig::FFTW PkgConfig::NLOPT PkgConfig::LAPACK Threads::Threads m)
set_target_properties(vehsim_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# the FRF's complex arithmetic: textbook formulas, no C99 Annex G NaN/inf recovery
# (its operands are finite; 2-4x faster). GCC's flag; clang before 18 has none.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/linear.c PROPERTIES
  COMPILE_OPTIONS $<$<C_COMPILER_ID:GNU>:-fcx-limited-range>)

# The model's evaluation, scalar (model.c) and across lock-step lanes
# (model_lanes.c): no fused multiply-add contraction in either, so that a lane
# and the scalar run do the same roundings (bit-identical results, issue 18);
# sqrt without errno and no FP traps assumed (neither changes a value) so that
# the lanes' selects and sqrt vectorise; their loops at -O3, `omp simd` pragmas
# only (-fopenmp-simd: no OpenMP run time). model.c at -O3 too: the scalar
# step 3-6 % faster for 3 and 4 axles (bench_sim bare, alternated; -O3 changes
# no rounding, and -march=x86-64-v3 there was slower, 1.0-1.3x). clang says
# (-Wpass-failed) when an `omp simd` loop stays scalar, as in the -O1 fuzz
# build: a matter of speed there, never of a value, so not an error.
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/model.c PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;$<$<NOT:$<CONFIG:Debug>>:-O3>")
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/core/model_lanes.c PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno;-fno-trapping-math;-fopenmp-simd;$<$<NOT:$<CONFIG:Debug>>:-O3>;$<$<C_COMPILER_ID:Clang>:-Wno-pass-failed>")

# ---- Lua bindings + executable ----------------------------------------------
file(GLOB VEHSIM_BINDING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/lua/*.c)
add_library(vehsim_lua STATIC ${VEHSIM_BINDING_SOURCES})
target_include_directories(vehsim_lua PUBLIC ${PROJECT_SOURCE_DIR}/src/lua)
target_link_libraries(vehsim_lua PUBLIC vehsim_core PkgConfig::LUA)
set_target_properties(vehsim_lua PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(vehsim_lua PRIVATE VEHSIM_VERSION="${PROJECT_VERSION}")

# Where the executable looks for lua/vehsim/*.lua: first beside itself in the
# build tree (the source lua/ directory), then the install prefix.
set(VEHSIM_LUA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/vehsim/lua)
configure_file(src/vehsim_config.h.in ${PROJECT_BINARY_DIR}/vehsim_config.h @ONLY)

add_executable(vehsim src/main.c)
target_include_directories(vehsim PRIVATE ${PROJECT_BINARY_DIR} ${READLINE_INCLUDE_DIR})
target_link_libraries(vehsim PRIVATE vehsim_lua ${LFS_LIBRARY} ${READLINE_LIBRARY})
set_target_properties(vehsim PROPERTIES ENABLE_EXPORTS ON)

# ---- MPI: studies distributed over the ranks of a job (issue 16) -------------
# VEHSIM_MPI=AUTO (default) builds with MPI when FindMPI finds it, ON requires
# it, OFF never. Only the executable links it: src/mpi/ is the transport
# (mpi_link.c over MPI, or mpi_link_none.c: one process) and its Lua binding;
# the core, the libraries and the stock-Lua module vehsim.so stay MPI-free.
set(VEHSIM_MPI AUTO CACHE STRING "Build with MPI: ON, OFF or AUTO (when found)")
set_property(CACHE VEHSIM_MPI PROPERTY STRINGS ON OFF AUTO)
set(VEHSIM_WITH_MPI OFF)
if(NOT VEHSIM_MPI STREQUAL "OFF")
  if(VEHSIM_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS C)
  else()
    find_package(MPI QUIET COMPONENTS C)
  endif()
  if(MPI_C_FOUND)
    set(VEHSIM_WITH_MPI ON)
  endif()
endif()
if(VEHSIM_WITH_MPI)
  add_library(vehsim_mpi STATIC src/mpi/l_mpi.c src/mpi/mpi_link.c)
  target_link_libraries(vehsim_mpi PUBLIC MPI::MPI_C vehsim_lua)
  message(STATUS "vehsim: MPI ${MPI_C_VERSION} (mpirun: ${MPIEXEC_EXECUTABLE})")
else()
  add_library(vehsim_mpi STATIC src/mpi/l_mpi.c src/mpi/mpi_link_none.c)
  target_link_libraries(vehsim_mpi PUBLIC vehsim_lua)
  message(STATUS "vehsim: without MPI (one process)")
endif()
target_include_directories(vehsim_mpi PUBLIC ${PROJECT_SOURCE_DIR}/src/mpi)
target_link_libraries(vehsim PRIVATE vehsim_mpi)

install(TARGETS vehsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lua/vehsim DESTINATION ${VEHSIM_LUA_INSTALL_DIR})
install(DIRECTORY vehicles routes scripts data DESTINATION ${CMAKE_INSTALL_DATADIR}/vehsim)
# the user guide beside the data: help() at the prompt reads docs/reference.md
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DATADIR}/vehsim PATTERN "*.lua" EXCLUDE)

# ---- tests ------------------------------------------------------------------
include(CTest)
if(BUILD_TESTING)
  # The folder holding data/roads/: the measured OpenCRG files the tests read
  # (shipped in this repository with their licences).
  set(VEHSIM_SHARED_DIR "${PROJECT_SOURCE_DIR}" CACHE PATH
      "Folder containing data/roads/ (real road files for tests)")
  file(GLOB VEHSIM_C_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/c/test_*.c)
  foreach(src ${VEHSIM_C_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE vehsim_core)
    target_compile_definitions(${name} PRIVATE
      VS_SHARED_DIR="${VEHSIM_SHARED_DIR}" VS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME c.${name} COMMAND ${name})
    set_tests_properties(c.${name} PROPERTIES LABELS "c;unit")
  endforeach()

  file(GLOB VEHSIM_LUA_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/lua/test_*.lua)
  foreach(src ${VEHSIM_LUA_TESTS})
    get_filename_component(name ${src} NAME_WE)
    add_test(NAME lua.${name} COMMAND vehsim ${src}
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(lua.${name} PROPERTIES LABELS "lua"
      ENVIRONMENT "VEHSIM_SHARED_DIR=${VEHSIM_SHARED_DIR};VEHSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};VEHSIM_TEST_OUT=${PROJECT_BINARY_DIR}/test-out")
  endforeach()

  file(GLOB VEHSIM_SHELL_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cli/test_*.sh)
  foreach(src ${VEHSIM_SHELL_TESTS})
    get_filename_component(name ${src} NAME_WE)
    if(name MATCHES "^test_mpi" AND NOT VEHSIM_WITH_MPI)
      continue()  # the MPI tests need mpirun and a vehsim built with MPI
    endif()
    add_test(NAME cli.${name} COMMAND bash ${src} $<TARGET_FILE:vehsim>
             WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    set_tests_properties(cli.${name} PROPERTIES LABELS "cli"
      ENVIRONMENT "VEHSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};VEHSIM_SHARED_DIR=${VEHSIM_SHARED_DIR}")
  endforeach()
endif()

# ---- benchmarks (print figures, never fail on time) -------------------------
file(GLOB VEHSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/bench_*.c)
foreach(src ${VEHSIM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE vehsim_core)
endforeach()

# ---- further parts, each in its own file ------------------------------------
# cmake/library.cmake: shared/static libraries, installed headers, pkg-config,
# the loadable Lua module, the man page; cmake/fuzz.cmake: libFuzzer harnesses
# (VEHSIM_FUZZ=ON) and the valgrind test label.
include(cmake/library.cmake OPTIONAL)
include(cmake/fuzz.cmake OPTIONAL)
include(cmake/docs.cmake OPTIONAL)   # the user guide's figures (target docs) and its reference test
