-- vehsim-0.1.0-1.rockspec — vehsim for luarocks: `require "vehsim"` from any Lua 5.4.
--
--   luarocks make vehsim-0.1.0-1.rockspec          (in a checkout)
--   luarocks --lua-version 5.4 --tree DIR make --deps-mode none vehsim-0.1.0-1.rockspec
--                    (Debian: lua-filesystem from apt instead of a rock; tests/install/luarocks.sh)
--
-- The build is the project's own CMake build (cmake/library.cmake), told to put
-- the Lua layer in the rock's LUADIR and the C module vehsim.so in its LIBDIR:
--   vehsim/init.lua, vehsim/*.lua   require "vehsim" (the `vs` namespace)
--   vehsim/config.lua               where this rock keeps vehicles/, routes/, data/roads/
--   vehsim.so                       luaopen_vehsim_core (required by init.lua as
--                                   "vehsim.core") and luaopen_vehsim
-- The vehsim program, the man page, the C libraries (CMAKE_INSTALL_LIBDIR=clib,
-- kept out of LIBDIR, which is for Lua modules) and the data stay in the rock's
-- folder; the program is also deployed to the tree's bin/.
rockspec_format = "3.0"
package = "vehsim"
version = "0.1.0-1"

source = {
  -- vehsim has no published release or hosted repository yet: the rock is built
  -- from a checkout with `luarocks make`, which fetches nothing and builds the
  -- folder it is run in. This url is that folder (a relative path, no scheme).
  -- A release replaces it with its archive's URL (and md5) for `luarocks build`.
  url = ".",
}

description = {
  summary = "Pitch-plane vehicle suspension simulation and optimisation",
  detailed = [[
vehsim simulates a vehicle body on two to four axles (springs, dampers, bump
stops, tyres) over measured (OpenCRG) or generated roads, computes ride-comfort
measures (BS 6841 / ISO 2631 weightings, VDV) and optimises suspensions. The
engine is plain C; vehicles, roads and studies are Lua. local vs = require "vehsim".
]],
  -- no homepage: the project has no public page yet (README.md is its front page)
  license = "MIT", -- LICENSE; the road data in data/roads/ carries its own licences
  labels = { "simulation", "vehicle", "suspension", "ride-comfort" },
}

dependencies = {
  "lua >= 5.4, < 5.5",
  "luafilesystem >= 1.8",
}

external_dependencies = {
  FFTW3 = { header = "fftw3.h", library = "fftw3" },
  NLOPT = { header = "nlopt.h", library = "nlopt" },
  READLINE = { header = "readline/readline.h", library = "readline" }, -- the vehsim program's prompt
}

build = {
  type = "cmake",
  variables = {
    CMAKE_BUILD_TYPE = "Release",
    CMAKE_INSTALL_PREFIX = "$(PREFIX)",
    CMAKE_INSTALL_LIBDIR = "clib",
    VEHSIM_INSTALL_LMOD = "$(LUADIR)",
    VEHSIM_INSTALL_CMOD = "$(LIBDIR)",
    BUILD_TESTING = "OFF",
  },
}
