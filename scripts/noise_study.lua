-- scripts/noise_study.lua — how noisy is a simulated objective at the scale
-- of the finite-difference step ΔX? On the demo study (demo 4x4, Belgian
-- paving 30 km/h, mean of the four VDV(4h); X1 scales the compression
-- slopes, X2 = 1):
--   1. F along a small change of X1 around the baseline (X1 = 1 ± 0.02, and
--      ± 2e-4), each scan with its own least-squares quadratic: the residual
--      is the jitter σ_F of F at that scale (on the wide scan it includes
--      the quadratic's misfit);
--   2. the forward difference (F(1 + ΔX) − F(1))/ΔX for ΔX = 1e-6 .. 0.2,
--      against the slope of the fine scan's quadratic: its error beside the
--      model √2·σ_F/ΔX (noise) + ½|F''|·ΔX (truncation).
-- Writes noise_scan.png and noise_fd_step.png (docs/figures by default) and
-- prints the numbers docs/optimisation.md quotes.
-- Run: build/vehsim scripts/noise_study.lua [output-dir]
local here = (debug.getinfo(1, "S").source:match "^@(.*/)") or "./"
local out = arg and arg[1] or here .. "../docs/figures"
local demo = vs.vehicle.load(vs.data_dir .. "/vehicles/demo4x4.lua")
local tmp = os.tmpname()
os.remove(tmp)

-- The cases: the demo study, and for contrast the Okapi over the ditch bump
-- with the sector tyre (contact changes over a sharp obstacle, thesis
-- §3.6.2), X1 scaling its dampers' x3.
local cases = {
  { name = "demo 4x4, Belgian paving 30 km/h, point tyre; X1 = compression slopes", vehicle = demo,
    scenarios = { { route = "belgian_paving", speed = 30 } }, links = { 24, 25, 26, 87, 88, 89 } },
  { name = "Okapi 6x6, ditch bump 30 km/h, sector tyre; X1 = damper x3",
    vehicle = vs.vehicle.load(vs.data_dir .. "/vehicles/okapi6x6.lua"),
    scenarios = { { route = "ditch_bump", speed = 30, options = { tyre = "sector" } } }, links = { 20, 83, 146 } },
}
local case = cases[1]

-- F at X1 = each of `values` (the others 1), through vs.sweep: the study's own objective
local function F(values)
  local dir = tmp .. "-" .. tostring(#values) .. "-" .. tostring(values[1])
  local s = vs.sweep { vehicle = case.vehicle, scenarios = case.scenarios,
                       criteria = { { numbers = { 1, 2, 3, 4 }, weight = 0.25, abs = true } },
                       variables = { { links = case.links, values = values } },
                       output = dir, progress = false }
  os.execute("rm -rf '" .. dir .. "'")
  return s.f
end

-- least-squares quadratic a + b·t + c·t² through (t, y)
local function quadratic_fit(t, y)
  local S = {}
  for i = 0, 4 do S[i] = 0 end
  local r0, r1, r2 = 0, 0, 0
  for i = 1, #t do
    local p = 1
    for k = 0, 4 do S[k] = S[k] + p; p = p * t[i] end
    r0, r1, r2 = r0 + y[i], r1 + y[i] * t[i], r2 + y[i] * t[i] ^ 2
  end
  local A = { { S[0], S[1], S[2], r0 }, { S[1], S[2], S[3], r1 }, { S[2], S[3], S[4], r2 } }
  for k = 1, 3 do -- Gauss elimination, no pivoting needed (positive definite)
    for i = k + 1, 3 do
      local m = A[i][k] / A[k][k]
      for j = k, 4 do A[i][j] = A[i][j] - m * A[k][j] end
    end
  end
  local c = A[3][4] / A[3][3]
  local b = (A[2][4] - A[2][3] * c) / A[2][2]
  local a = (A[1][4] - A[1][2] * b - A[1][3] * c) / A[1][1]
  return a, b, c
end

local function study(ci)
  case = cases[ci]
  print("\n" .. case.name)
-- 1. the scans
local wide, fine = {}, {}
for i = -40, 40 do wide[#wide + 1] = 1 + i * 5e-4 end
for i = -20, 20 do fine[#fine + 1] = 1 + i * 1e-5 end
local fw, ff = F(wide), F(fine)
local tw = {}
for i, x in ipairs(wide) do tw[i] = x - 1 end
local a, b, c = quadratic_fit(tw, fw)
local ss, fit_w, fit_f = 0, {}, {}
for i = 1, #wide do
  fit_w[i] = a + b * tw[i] + c * tw[i] ^ 2
  ss = ss + (fw[i] - fit_w[i]) ^ 2
end
local sigma = math.sqrt(ss / (#wide - 3))
local tf = {}
for i, x in ipairs(fine) do tf[i] = x - 1 end
local af, bf, cf = quadratic_fit(tf, ff)
for i = 1, #fine do fit_f[i] = af + bf * tf[i] + cf * tf[i] ^ 2 end
local ssf = 0
for i = 1, #fine do ssf = ssf + (ff[i] - fit_f[i]) ^ 2 end
local sigma_fine = math.sqrt(ssf / (#fine - 3))
print(string.format("F(1) = %.6f; quadratic through X1 = 1 ± 0.02: F' = %.5f, F'' = %.4f", a, b, 2 * c))
print(string.format("jitter of F about a quadratic: %.3g (X1 = 1 ± 0.02, 81 points), %.3g (± 2e-4, 41 points; "
                    .. "slope there %.5f)", sigma, sigma_fine, bf))
sigma = math.max(sigma_fine, 1e-12) -- the noise proper: the fine scan's

-- 2. the forward difference against ΔX
local steps = { 1e-6, 3e-6, 1e-5, 3e-5, 1e-4, 3e-4, 1e-3, 3e-3, 0.01, 0.02, 0.05, 0.1, 0.2 }
local xs = { 1 }
for _, h in ipairs(steps) do xs[#xs + 1] = 1 + h end
local fs = F(xs)
local err, model = {}, {}
print(string.format("%10s %12s %12s %12s", "dX", "F'(FD)", "|error|", "model"))
for i, h in ipairs(steps) do
  local d = (fs[i + 1] - fs[1]) / h
  err[i] = math.max(math.abs(d - bf), 1e-9)
  model[i] = math.sqrt(2) * sigma / h + math.abs(c) * h
  print(string.format("%10.0e %12.5f %12.4g %12.4g", h, d, err[i], model[i]))
end
local best_h = math.sqrt(2 * math.sqrt(2) * sigma / math.abs(2 * c))
print(string.format("the model's best dX = sqrt(2·√2·σ/|F''|) = %.3g; relative gradient error there %.2g",
                    best_h, 2 * math.sqrt(2 * math.sqrt(2) * sigma * math.abs(c)) / math.abs(bf)))

  local rw, rf, tfs = {}, {}, {}
  for k = 1, #wide do rw[k] = fw[k] - fit_w[k] end
  for k = 1, #fine do rf[k], tfs[k] = ff[k] - fit_f[k], tf[k] * 100 end
  return { tw = tw, rw = rw, tf = tfs, rf = rf, steps = steps, err = err, model = model, sigma = sigma }
end

local res = { study(1), study(2) }
vs.plot.xy { file = out .. "/noise_scan.png", size = { 800, 500 },
             title = "F minus its least-squares quadratic along a small change of X1",
             xlabel = "X1 - 1 (fine scans: x 100)", ylabel = "residual of F",
             series = { { x = res[1].tw, y = res[1].rw, title = "demo, X1 = 1 +- 0.02", style = "linespoints" },
                        { x = res[1].tf, y = res[1].rf, title = "demo, X1 = 1 +- 2e-4 (x 100)", style = "lines" },
                        { x = res[2].tw, y = res[2].rw, title = "Okapi ditch, sector tyre, 1 +- 0.02", style = "linespoints" },
                        { x = res[2].tf, y = res[2].rf, title = "Okapi ditch, 1 +- 2e-4 (x 100)", style = "lines" } } }
vs.plot.xy { file = out .. "/noise_fd_step.png", size = { 800, 500 },
             title = "Error of the forward difference dF/dX1 against the step dX",
             xlabel = "dX", ylabel = "|FD - slope of the fine quadratic|",
             commands = { "set logscale x", "set logscale y", "set format y '%.0e'" },
             series = { { x = res[1].steps, y = res[1].err, title = "demo, measured", style = "linespoints" },
                        { x = res[1].steps, y = res[1].model, title = "demo, sqrt(2) sigma/dX + |F''| dX/2", style = "lines" },
                        { x = res[2].steps, y = res[2].err, title = "Okapi ditch, measured", style = "linespoints" },
                        { x = res[2].steps, y = res[2].model, title = "Okapi ditch, model", style = "lines" } } }
print("wrote " .. out .. "/noise_scan.png and noise_fd_step.png")
