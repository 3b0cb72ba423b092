-- vs.plot.operating_range (thesis Fig. 4.21) and vs.plot.spectrum: real PNGs, the used
-- range equals the channel's min/max through ratio and initial deflection, bad arguments.
package.path = arg[0]:match("(.*/)") .. "?.lua;" .. package.path
local T = require "testlib"

local function axle(spacing)
  return { unsprung_mass = 360, spacing = spacing, arm = { d = 0.8, e = 0.05 },
           spring = { ratio = 0.8, count = 2, initial = -0.12, characteristic = vs.characteristic.linear(280e3, 0.3) },
           damper = { ratio = 0.9, count = 2, characteristic = vs.characteristic.linear(8000, 3) },
           bumpstop = { ratio = 1.1, count = 1, initial = 0.05,
                        x = { -0.06, -0.04, -0.02, 0.05, 0.1, 0.15 }, c = { 4e6, 1.5e6, 0.3e6, 0, 0, 0 } },
           tyre = { radius = 0.6, initial = -0.058, count = 2, stiffness = vs.characteristic.linear(600e3, 0.2) } }
end
local v = vs.vehicle{ body = { mass = 13600, pitch_inertia = 45000, cg = { x = 1.7, h = 1.3 } },
                      points = { { name = "mp1", x = -0.3, h = 1.9 } }, axles = { axle(), axle(3.4) } }
local road = vs.route.half_round{ lead_in = 2, radius = 0.15, run_out = 10 }
local run = vs.simulate(v, road, { speed = 20, t_end = 3 })
local sim = run:vehicle()   -- the vehicle as simulated (spring initials after the equilibrium)

local dir = T.outdir("plot_more")
local function png_size(path)
  local f = assert(io.open(path, "rb"))
  local head = f:read(24)
  f:close()
  local function u32(i) local b1, b2, b3, b4 = head:byte(i, i + 3); return ((b1 * 256 + b2) * 256 + b3) * 256 + b4 end
  if not head or head:sub(1, 8) ~= "\137PNG\r\n\26\n" then return nil end
  return u32(17), u32(21)
end

local cases = {
  { "spring", "axle2.deflection", sim.axles[2].spring.ratio, sim.axles[2].spring.initial, 2 },
  { "bumpstop", "axle1.deflection", 1.1, 0.05, 1 },
  { "damper", "axle1.rate", 0.9, 0, 1 },
  { "tyre", "wheel1.tyre_deflection", 1, 0, 1 },
  { "tyre_damping", "wheel2.tyre_rate", 1, 0, 2 },
}
for _, c in ipairs(cases) do
  local component, channel, ratio, initial, i = table.unpack(c)
  local file, used = vs.plot.operating_range(run, i, component, dir .. "/" .. component .. ".png")
  local w, h = png_size(file)
  T.eq(w, 800, component .. ": a PNG, default width")
  T.eq(h, 700, component .. ": two panels, default height")
  local lo, hi = run:min(channel) * ratio + initial, run:max(channel) * ratio + initial
  T.near(used[1], lo, 1e-12, component .. ": used min = ratio·min + initial")
  T.near(used[2], hi, 1e-12, component .. ": used max = ratio·max + initial")
  T.eq(used.min, used[1], component .. ": used.min")
  T.eq(used.channel, channel, component .. ": channel")
end
T.ok(sim.axles[2].spring.initial ~= -0.12, "the spring's initial deflection is the equilibrium's")

-- one panel, a window
local file, used = vs.plot.operating_range(run, 1, "damper", dir .. "/damper_window.png",
                                           { histogram = false, t0 = 0.5, t1 = 1.5, size = { 640, 400 } })
local w, h = png_size(file)
T.eq(w, 640, "size option: width")
T.eq(h, 400, "size option: height")
T.near(used[2], 0.9 * run:max("axle1.rate", 0.5, 1.5), 1e-12, "windowed range")
local svg = io.open((vs.plot.operating_range(run, 1, "spring", dir .. "/spring.svg"))):read "a"
T.ok(svg:find("spring deflection (m)", 1, true), "SVG: x axis with unit")
T.ok(svg:find("force of one spring (N)", 1, true), "SVG: y axis with unit")
T.ok(svg:find("time (%)", 1, true), "SVG: histogram axis with unit")
T.ok(svg:find("range used:", 1, true), "SVG: the used range in the key")
local text

T.raises(function() vs.plot.operating_range(run, 3, "spring", dir .. "/x.png") end, "axle must be 1..2", "bad axle")
T.raises(function() vs.plot.operating_range(run, 1, "wing", dir .. "/x.png") end, "component must be", "bad component")
T.raises(function() vs.plot.operating_range(42, 1, "spring", dir .. "/x.png") end, "run must be", "not a run")

-- spectra (when the ride-comfort module provides vs.spectrum)
if vs.spectrum and vs.spectrum.amplitude then
  local f1, sp = vs.plot.spectrum(run, "cg.az", dir .. "/spectrum.png", { log = true })
  T.ok(png_size(f1), "amplitude spectrum PNG")
  T.ok(type(sp.f) == "table" and #sp.f > 10, "spectrum returned")
  vs.plot.spectrum(run, "cg.az", nil, { kind = "psd", output = function(s) text = s end })
  T.ok(text:find("PSD ((m/s²)²/Hz)", 1, true), "PSD axis unit")
  T.ok(text:find("frequency (Hz)", 1, true), "frequency axis unit")
  T.raises(function() vs.plot.spectrum(run, "cg.az", dir .. "/x.png", { kind = "cepstrum" }) end, "kind must be", "bad kind")
else
  T.raises(function() vs.plot.spectrum(run, "cg.az", dir .. "/x.png") end, "vs.spectrum", "no spectrum module")
end
T.done()
