# cmake/library.cmake — vehsim where users already work (included by CMakeLists.txt).
#
#   libvehsim.so / libvehsim.a   the core (src/core, plain C, no Lua) for C users,
#                                headers in include/vehsim/, pkg-config "vehsim"
#   libvehsim_lua.so             the Lua bindings + vehsim_load_vehicle_file(): C
#                                programs that read vehicle files (Lua chunks) without
#                                a Lua of their own; pkg-config "vehsim-lua"
#   vehsim.so                    the Lua module for a stock lua5.4: luaopen_vehsim_core
#                                (the bindings) and luaopen_vehsim (the whole `vs`)
#   vehsim.1                     the man page
#
# Nothing is compiled twice: the core objects (target vehsim_core) and the binding
# objects (vehsim_lua) that the vehsim executable links are the objects of the
# libraries and of the module.
#
# Stock Lua scheme (package.searchers: preload, Lua path, C path, all-in-one):
#   <prefix>/share/lua/5.4/vehsim/*.lua     init.lua and the Lua layer, + config.lua
#   <prefix>/lib/lua/5.4/vehsim.so           (Debian: lib/<arch>/lua/5.4 for prefix /usr)
#   <prefix>/share/vehsim/                   vehicles/, routes/, data/roads/, scripts/
# `require "vehsim"` finds vehsim/init.lua on package.path; its `require "vehsim.core"`
# finds no vehsim/core.lua nor vehsim/core.so and ends in the all-in-one searcher:
# luaopen_vehsim_core in vehsim.so. If only package.cpath reaches the install,
# `require "vehsim"` loads vehsim.so itself, whose luaopen_vehsim runs the same
# init.lua. vehsim/config.lua (generated) tells init.lua where the data is.

string(REGEX MATCH "^[0-9]+\\.[0-9]+" VEHSIM_LUA_ABI "${LUA_VERSION}")
if(NOT VEHSIM_LUA_ABI)
  set(VEHSIM_LUA_ABI 5.4)
endif()
set(VEHSIM_INSTALL_LMOD "${CMAKE_INSTALL_DATADIR}/lua/${VEHSIM_LUA_ABI}" CACHE STRING
    "Where the Lua modules vehsim/*.lua go for a stock Lua (relative to the prefix, or absolute)")
set(VEHSIM_INSTALL_CMOD "${CMAKE_INSTALL_LIBDIR}/lua/${VEHSIM_LUA_ABI}" CACHE STRING
    "Where the C module vehsim.so goes for a stock Lua (relative to the prefix, or absolute)")
set(VEHSIM_INSTALL_DATA "${CMAKE_INSTALL_DATADIR}/vehsim")  # as CMakeLists.txt installs it

# absolute form (for messages and the last-resort lookup) and the path from one
# install folder to another (for lookups relative to a shared object)
function(vehsim_full out dir)
  if(IS_ABSOLUTE "${dir}")
    set(${out} "${dir}" PARENT_SCOPE)
  else()
    set(${out} "${CMAKE_INSTALL_PREFIX}/${dir}" PARENT_SCOPE)
  endif()
endfunction()
function(vehsim_relative out from to)
  if(NOT IS_ABSOLUTE "${from}" AND NOT IS_ABSOLUTE "${to}")
    set(from "/PREFIX/${from}")   # both below the same prefix: independent of it
    set(to "/PREFIX/${to}")
  else()
    vehsim_full(from "${from}")
    vehsim_full(to "${to}")
  endif()
  file(RELATIVE_PATH rel "${from}" "${to}")
  if(rel STREQUAL "")
    set(rel ".")
  endif()
  set(${out} "${rel}" PARENT_SCOPE)
endfunction()
vehsim_full(VEHSIM_LMOD_FULL "${VEHSIM_INSTALL_LMOD}")
vehsim_relative(VEHSIM_LMOD_FROM_CMOD "${VEHSIM_INSTALL_CMOD}" "${VEHSIM_INSTALL_LMOD}")
vehsim_relative(VEHSIM_LMOD_FROM_LIBDIR "${CMAKE_INSTALL_LIBDIR}" "${VEHSIM_INSTALL_LMOD}")

# ---- the core as a C library: libvehsim.so.0 and libvehsim.a ----------------
add_library(vehsim_shared SHARED $<TARGET_OBJECTS:vehsim_core>)
add_library(vehsim_static STATIC $<TARGET_OBJECTS:vehsim_core>)
foreach(t vehsim_shared vehsim_static)
  target_link_libraries(${t} PUBLIC PkgConfig::FFTW PkgConfig::NLOPT PkgConfig::LAPACK Threads::Threads m)
  target_include_directories(${t} INTERFACE
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/core> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vehsim>)
  set_target_properties(${t} PROPERTIES OUTPUT_NAME vehsim LINKER_LANGUAGE C)
endforeach()
set_target_properties(vehsim_shared PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# ---- what the libraries below share: finding the Lua layer at run time ------
# (dladdr: relative to the installed .so, then the source tree, then the prefix)
add_library(vehsim_lua_dir OBJECT src/lib/lua_dir.c)
set_target_properties(vehsim_lua_dir PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(vehsim_lua_dir PUBLIC
  VEHSIM_SOURCE_LUA_DIR="${PROJECT_SOURCE_DIR}/lua" VEHSIM_LMOD_FULL="${VEHSIM_LMOD_FULL}")
target_include_directories(vehsim_lua_dir PUBLIC ${PROJECT_SOURCE_DIR}/src/lib)

# ---- libvehsim_lua.so: bindings + vehsim_load_vehicle_file for C programs ----
add_library(vehsim_lua_shared SHARED
  src/lib/vehicle_file.c $<TARGET_OBJECTS:vehsim_lua> $<TARGET_OBJECTS:vehsim_lua_dir>)
target_compile_definitions(vehsim_lua_shared PRIVATE
  VEHSIM_LMOD_FROM_LIBDIR="${VEHSIM_LMOD_FROM_LIBDIR}"
  $<TARGET_PROPERTY:vehsim_lua_dir,INTERFACE_COMPILE_DEFINITIONS>)
target_include_directories(vehsim_lua_shared PRIVATE ${PROJECT_SOURCE_DIR}/src/lib ${PROJECT_SOURCE_DIR}/src/lua)
target_include_directories(vehsim_lua_shared INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/lib> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/vehsim>)
target_link_libraries(vehsim_lua_shared PUBLIC vehsim_shared PRIVATE PkgConfig::LUA ${CMAKE_DL_LIBS})
set_target_properties(vehsim_lua_shared PROPERTIES OUTPUT_NAME vehsim_lua
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  INSTALL_RPATH "$ORIGIN")

# ---- vehsim.so: the Lua module for a stock lua5.4 ----------------------------
# Self-contained (core and binding objects inside, only luaopen_* exported) so
# that it loads from any Lua tree (luarocks deploys it on its own); it links no
# Lua library: the interpreter that loads it provides the Lua API. -z nodelete:
# lua_close dlcloses C modules, but this one starts worker threads and FFTW keeps
# global state, so it (and libfftw3 with it) stays loaded until the process ends.
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/vehsim_module.map
     CONTENT "{ global: luaopen_vehsim; luaopen_vehsim_core; local: *; };\n")
add_library(vehsim_module MODULE
  src/lib/module.c $<TARGET_OBJECTS:vehsim_lua> $<TARGET_OBJECTS:vehsim_core>
  $<TARGET_OBJECTS:vehsim_lua_dir>)
target_compile_definitions(vehsim_module PRIVATE
  VEHSIM_LMOD_FROM_CMOD="${VEHSIM_LMOD_FROM_CMOD}"
  $<TARGET_PROPERTY:vehsim_lua_dir,INTERFACE_COMPILE_DEFINITIONS>)
target_include_directories(vehsim_module PRIVATE ${PROJECT_SOURCE_DIR}/src/lib
  ${PROJECT_SOURCE_DIR}/src/lua ${PROJECT_SOURCE_DIR}/src/core ${LUA_INCLUDE_DIRS})
target_link_libraries(vehsim_module PRIVATE PkgConfig::FFTW PkgConfig::NLOPT PkgConfig::LAPACK Threads::Threads m
  ${CMAKE_DL_LIBS} "-Wl,--version-script=${PROJECT_BINARY_DIR}/vehsim_module.map" -Wl,-z,nodelete)
set_target_properties(vehsim_module PROPERTIES OUTPUT_NAME vehsim PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lua-cmod
  LINK_DEPENDS ${PROJECT_BINARY_DIR}/vehsim_module.map)
# `vehsim --lua-path`: where a stock lua5.4 finds this install's (or this build's) modules
target_compile_definitions(vehsim PRIVATE VEHSIM_LMOD="${VEHSIM_INSTALL_LMOD}"
  VEHSIM_CMOD="${VEHSIM_INSTALL_CMOD}" VEHSIM_BUILD_CMOD_DIR="$<TARGET_FILE_DIR:vehsim_module>"
  VEHSIM_BUILD_EXE_DIR="$<TARGET_FILE_DIR:vehsim>")
add_dependencies(vehsim vehsim_module)

# the data folder, as seen from the Lua modules' folder (relative when both are
# below the prefix, so the install tree can be moved)
if(NOT IS_ABSOLUTE "${VEHSIM_INSTALL_LMOD}")
  vehsim_relative(_rel "${VEHSIM_INSTALL_LMOD}" "${VEHSIM_INSTALL_DATA}")
  set(_ups 0)
  while(_rel MATCHES "^\\.\\./(.*)$")
    set(_rel "${CMAKE_MATCH_1}")
    math(EXPR _ups "${_ups} + 1")
  endwhile()
  set(VEHSIM_CONFIG_DATA_DIR
"local dir = debug.getinfo(1, \"S\").source:match \"^@(.*)/vehsim/config%.lua$\"
for _ = 1, ${_ups} do dir = dir and dir:match \"^(.*)/[^/]*$\" end
return { data_dir = dir and dir .. \"/${_rel}\" }")
else()
  vehsim_full(_data "${VEHSIM_INSTALL_DATA}")
  set(VEHSIM_CONFIG_DATA_DIR "return { data_dir = \"${_data}\" }")
endif()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/lua-config/vehsim/config.lua CONTENT
"-- vehsim/config.lua — written by CMake for this install: where vehsim's data
-- (vehicles/, routes/, data/roads/) is. init.lua reads it when it is not inside a
-- DIR/lua/vehsim folder; $VEHSIM_DATA_DIR overrides it.
@VEHSIM_CONFIG_DATA_DIR@
" @ONLY)

# ---- pkg-config -------------------------------------------------------------
# Written at install time, so that `cmake --install --prefix P` gives a .pc for P.
foreach(d LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${d}}")
    set(VEHSIM_PC_${d} "${CMAKE_INSTALL_${d}}")
  else()
    set(VEHSIM_PC_${d} "\${prefix}/${CMAKE_INSTALL_${d}}")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/pkgconfig/vehsim.pc.in CONTENT
"prefix=%PREFIX%
libdir=@VEHSIM_PC_LIBDIR@
includedir=@VEHSIM_PC_INCLUDEDIR@

Name: vehsim
Description: Pitch-plane vehicle suspension simulation: the C core
Version: @PROJECT_VERSION@
Requires.private: fftw3, nlopt, lapack
Libs: -L\${libdir} -lvehsim
Libs.private: -lm -lpthread
Cflags: -I\${includedir}
" @ONLY)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/pkgconfig/vehsim-lua.pc.in CONTENT
"prefix=%PREFIX%
libdir=@VEHSIM_PC_LIBDIR@
includedir=@VEHSIM_PC_INCLUDEDIR@

Name: vehsim-lua
Description: vehsim's Lua bindings, and vehsim_load_vehicle_file for C programs
Version: @PROJECT_VERSION@
Requires: vehsim = @PROJECT_VERSION@
Requires.private: lua5.4
Libs: -L\${libdir} -lvehsim_lua
Cflags: -I\${includedir}
" @ONLY)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(VEHSIM_PC_DEST "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
else()
  set(VEHSIM_PC_DEST "\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig")
endif()
# (one folder per prefix: tests install into several prefixes at once; file(INSTALL)
# adds $DESTDIR itself)
install(CODE "
  string(MD5 prefix_hash \"\${CMAKE_INSTALL_PREFIX}\")
  foreach(pc vehsim vehsim-lua)
    file(READ \"${PROJECT_BINARY_DIR}/pkgconfig/\${pc}.pc.in\" text)
    string(REPLACE \"%PREFIX%\" \"\${CMAKE_INSTALL_PREFIX}\" text \"\${text}\")
    file(WRITE \"${PROJECT_BINARY_DIR}/pkgconfig/\${prefix_hash}/\${pc}.pc\" \"\${text}\")
    file(INSTALL DESTINATION \"${VEHSIM_PC_DEST}\" TYPE FILE
         FILES \"${PROJECT_BINARY_DIR}/pkgconfig/\${prefix_hash}/\${pc}.pc\")
  endforeach()")

# ---- install ----------------------------------------------------------------
install(TARGETS vehsim_shared vehsim_static vehsim_lua_shared
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Every core header is public except the internal ones below (the layers under
# vs_optim_minimize: its evaluation layer, the methods' entry points, the vector
# helpers); tests/install/c_example.sh checks that none of these is installed.
set(VEHSIM_PRIVATE_HEADERS optim_eval.h optim_vec.h optim_lfopc.h optim_dynq.h optim_nlopt.h)
file(GLOB VEHSIM_PUBLIC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/core/*.h)
foreach(h ${VEHSIM_PRIVATE_HEADERS})
  list(REMOVE_ITEM VEHSIM_PUBLIC_HEADERS ${PROJECT_SOURCE_DIR}/src/core/${h})
endforeach()
install(FILES ${VEHSIM_PUBLIC_HEADERS} src/lib/vehicle_file.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vehsim)
install(TARGETS vehsim_module LIBRARY DESTINATION ${VEHSIM_INSTALL_CMOD})
install(DIRECTORY lua/vehsim DESTINATION ${VEHSIM_INSTALL_LMOD})
install(FILES ${PROJECT_BINARY_DIR}/lua-config/vehsim/config.lua DESTINATION ${VEHSIM_INSTALL_LMOD}/vehsim)
install(FILES man/vehsim.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES examples/simulate_vdv.c DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

# ---- tests ------------------------------------------------------------------
if(BUILD_TESTING)
  find_program(VEHSIM_STOCK_LUA NAMES lua5.4)
  set(VEHSIM_STAGE ${PROJECT_BINARY_DIR}/test-install)
  if(VEHSIM_SANITIZE)
    # the stock interpreter is not instrumented: the sanitizer runtimes must be
    # loaded before it (LD_PRELOAD), and programs built against the install
    # need the same -fsanitize flags
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so
                    OUTPUT_VARIABLE _ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(VEHSIM_TEST_PRELOAD "${_asan}:${_ubsan}")
    set(VEHSIM_TEST_CFLAGS "-fsanitize=address,undefined -fno-omit-frame-pointer")
  else()
    set(VEHSIM_TEST_PRELOAD "")
    set(VEHSIM_TEST_CFLAGS "")
  endif()
  set(_env
    "VEHSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "VEHSIM_STAGE=${VEHSIM_STAGE}"
    "VEHSIM_BUILD_DIR=${PROJECT_BINARY_DIR}" "VEHSIM_LUA=${VEHSIM_STOCK_LUA}"
    "VEHSIM_CC=${CMAKE_C_COMPILER}" "VEHSIM_CMAKE=${CMAKE_COMMAND}" "VEHSIM_TEST_CFLAGS=${VEHSIM_TEST_CFLAGS}"
    "VEHSIM_TEST_PRELOAD=${VEHSIM_TEST_PRELOAD}" "VEHSIM_SANITIZE=${VEHSIM_SANITIZE}"
    "VEHSIM_INSTALL_LMOD=${VEHSIM_INSTALL_LMOD}" "VEHSIM_INSTALL_CMOD=${VEHSIM_INSTALL_CMOD}"
    "VEHSIM_INSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}" "VEHSIM_INSTALL_DATADIR=${CMAKE_INSTALL_DATADIR}")

  # (1) install into a fresh prefix; the others use that tree
  add_test(NAME install.stage COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/stage.sh)
  set_tests_properties(install.stage PROPERTIES LABELS "install" FIXTURES_SETUP vehsim_stage
                       ENVIRONMENT "${_env}")
  # (2) a stock lua5.4 runs the demo with `require "vehsim"` from that tree
  add_test(NAME install.stock_lua COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/stock_lua.sh)
  # (3) the C example, built with pkg-config against that tree, prints a VDV
  add_test(NAME install.c_example COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/c_example.sh)
  # (4) the man page renders without warnings, in step with --help
  add_test(NAME install.man_page COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/man_page.sh)
  # (5) the installed program: help() from the installed reference, --lua-path for lua5.4
  add_test(NAME install.prompt_help COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/prompt_help.sh)
  # (6) the rockspec: `luarocks make` into a temporary tree (a copy of the source)
  add_test(NAME install.luarocks COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/luarocks.sh)
  set_tests_properties(install.luarocks PROPERTIES LABELS "install" ENVIRONMENT "${_env}"
                       SKIP_RETURN_CODE 77 TIMEOUT 600)
  set_tests_properties(install.stock_lua install.c_example install.man_page install.prompt_help PROPERTIES
                       LABELS "install" FIXTURES_REQUIRED vehsim_stage ENVIRONMENT "${_env}"
                       SKIP_RETURN_CODE 77)
endif()
