-- vehsim — the `vs` namespace: the C engine ("vehsim.core") with a Lua face.
--
-- local vs = require "vehsim"
-- vs.characteristic{ x = {...6}, c = {...6} }, vs.characteristic.linear(k, span)
-- vs.route{ x = {...}, y = {...} }, vs.route.load(path), vs.route.crg(path, opts)
-- vs.vehicle{ name, body, points, axles }, vs.vehicle.load(path)   (vehicle.lua)
-- vs.plot.characteristic(ch, file), vs.plot.route(rt, file)
local core = require "vehsim.core"

local vs = { version = core.version, core = core, wall_clock = core.wall_clock }

-- A table of functions that can also be called as a constructor:
-- vs.route{...} is vs.route.new{...}.
local function callable(functions)
  return setmetatable(functions, {
    __call = function(self, ...) return self.new(...) end,
  })
end

-- The folder with vehsim's data: routes/, vehicles/, data/roads/. $VEHSIM_DATA_DIR
-- if set; else DIR for DIR/lua/vehsim/init.lua (the repository root when run from
-- a checkout, share/vehsim for the vehsim program's install); else what the
-- install wrote in vehsim/config.lua beside this file (the modules installed for
-- a stock lua5.4 in share/lua/5.4: the data is in share/vehsim); else ".".
local module_dir = debug.getinfo(1, "S").source:match "^@(.*)/vehsim/init%.lua$"
local function installed_data_dir()
  local chunk = module_dir and loadfile(module_dir .. "/vehsim/config.lua", "t")
  local ok, config = pcall(chunk or error)
  return ok and type(config) == "table" and config.data_dir or nil
end
local env_data_dir = os.getenv "VEHSIM_DATA_DIR"
vs.data_dir = env_data_dir ~= "" and env_data_dir
  or module_dir and module_dir:match "^(.*)/lua$" or installed_data_dir() or "."
local fail = require("vehsim.util").fail -- errors name the user's line, past our own frames

vs.characteristic = callable(core.characteristic)
vs.route = callable(core.route)

-- The names shipped in data_dir/FOLDER: its NAME.lua files (not NAME.geo.lua,
-- a vehicle's outline), sorted, for the message of an unknown name.
local function shipped_names(folder)
  local ok, lfs = pcall(require, "lfs")
  local names = {}
  if ok then
    local dir_ok, iter, state = pcall(lfs.dir, vs.data_dir .. "/" .. folder)
    for file in dir_ok and iter or function() end, state do
      names[#names + 1] = file:match "^([%w_]+)%.lua$"
    end
  end
  table.sort(names)
  return names
end

-- "no route 'x' (cannot open DIR/routes/x.lua); available: a, b, c"
local function unknown_name(kind, folder, name, err)
  local names = shipped_names(folder)
  local shown = type(name) == "string" and "'" .. name .. "'" or tostring(name)
  return string.format("no %s %s (%s)%s", kind, shown, tostring(err),
                       #names > 0 and "; available: " .. table.concat(names, ", ") or "")
end

-- vs.route.named "belgian_paving": a route shipped in routes/NAME.lua (see
-- each file's header for what it is and where it comes from). Cached.
local named_routes = {}
function vs.route.named(name)
  if type(name) ~= "string" then fail("vs.route.named: give a route name (routes/NAME.lua), got %s", type(name)) end
  if not named_routes[name] then
    local path = type(name) == "string" and vs.data_dir .. "/routes/" .. name .. ".lua"
    -- route files use `vs`: this namespace, also when it is no global (stock lua5.4)
    local chunk, err = nil, "a name is a string of letters, digits and _"
    if path and name:match "^[%w_]+$" then
      chunk, err = loadfile(path, "bt", setmetatable({ vs = vs }, { __index = _G }))
    end
    if not chunk and not err:match "^cannot open" and path and name:match "^[%w_]+$" then
      fail("%s", err) -- a broken route file: its own file:line, after the caller's
    end
    if not chunk then fail("%s", unknown_name("route", "routes", name, err)) end
    named_routes[name] = chunk()
  end
  return named_routes[name]
end
vs.sandbox = require "vehsim.sandbox"   -- vs.sandbox.load(path, kind), vs.sandbox.limits
vs.vehicle = require "vehsim.vehicle"   -- vs.vehicle(t), vs.vehicle.load(path)

-- vs.vehicle.named "demo4x4": a vehicle shipped in vehicles/NAME.lua, loaded
-- afresh each time (a vehicle can be changed with v:set; a route cannot).
function vs.vehicle.named(name)
  local path = type(name) == "string" and name:match "^[%w_]+$" and vs.data_dir .. "/vehicles/" .. name .. ".lua"
  local f, err = nil, "a name is a string of letters, digits and _"
  if path then
    f, err = io.open(path)
    err = err and "cannot open " .. err
  end
  if not f then fail("%s", unknown_name("vehicle", "vehicles", name, err)) end
  f:close()
  return vs.vehicle.load(path)
end

local simulation = require "vehsim.simulation"
vs.simulate = simulation.simulate
vs.equilibrium = simulation.equilibrium
vs.simulate_many = simulation.simulate_many
vs.workers = simulation.workers
vs.legacy = require "vehsim.legacy"
local ride = require "vehsim.comfort"
vs.comfort, vs.spectrum = ride.comfort, ride.spectrum

-- vs.plot is composed here, in one place: plot.lua's figures (xy, map,
-- characteristic, route, ...) and those of its companion files, each of which
-- returns its own functions
vs.plot = require "vehsim.plot"
local function compose(part) for name, fn in pairs(part) do vs.plot[name] = fn end end
compose(require "vehsim.plot_run")     -- run (time histories), channel_unit
compose(require "vehsim.plot_more")    -- operating_range, spectrum, wrap
compose(require "vehsim.plot_linear")  -- frf, modes, ride_spectrum
local tyre = require "vehsim.tyre"      -- tyre contact rig tests and their plots
vs.tyre = tyre.tyre
compose(tyre.plot)                     -- tyre_sweep, tyre_spokes, tyre_spokes_run
vs.show = require("vehsim.show").show
vs.is = require("vehsim.util").is         -- vs.is(x, "run"): the one type table (vehsim.util.types)
vs.report = require "vehsim.report"
require "vehsim.run"  -- every run method beyond the binding's: run:vdv, run:report, run:csv, ...
vs.animation = require "vehsim.animation"; vs.animate = vs.animation.animate  -- side-view GIFs
vs.minimize = require "vehsim.minimize"  -- vs.minimize{ f =, x0 =, ... } (docs/reference.md)
local linear = require "vehsim.linear"  -- linearised vehicle: modes, FRFs, spectral ride values
vs.linearise, vs.modes, vs.frf, vs.ride_spectrum = linear.linearise, linear.modes, linear.frf, linear.ride_spectrum
local study = require "vehsim.study"
vs.optimise, vs.optimize = study.optimise, study.optimise -- suspension studies over scenarios
vs.sweep, vs.multistart = study.sweep, study.multistart   -- design-space maps, several starts
vs.mpi = require("vehsim.distribute").public -- rank, size, host, available (docs/cluster.md)

return vs
