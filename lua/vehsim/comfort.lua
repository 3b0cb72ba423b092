-- vehsim.comfort — ride comfort (docs/theory/ride-comfort.md) on plain data and on runs.
--
-- On plain data (w: "Wb", "Wk", "Wd", "Wc", "We", "Wj", "Wf", or nil / "none"):
--   vs.comfort.weight(samples, dt, w)           -> weighted samples (exact W(f), FFT)
--   vs.comfort.rms(samples, dt, w), .vdv, .crest, .peak
--   vs.comfort.mtvv(samples, dt, w [, { tau = 1, integration = "exponential"|"linear" }])
--   vs.comfort.running_rms(samples, dt, w [, opts]) -> array
--   vs.comfort.evdv(samples, dt, w)  or  vs.comfort.evdv(rms, duration)   1.4·a_w·T^¼
--   vs.comfort.vdv4h(samples, dt, w [, t0 = 14400])  VDV extrapolated from T = #samples·dt
--   vs.comfort.vdv_exposure(vdv, t1 [, t0 = 14400])  VDV·(t0/t1)^¼
--   vs.comfort.combine{ v1, v2, ... }          (Σ vᵢ⁴)^¼
--   vs.comfort.response(w, f) -> |W(f)|, arg W(f) (rad);  vs.comfort.weightings()
--   vs.spectrum.amplitude(samples, dt [, { window = "none"|"hann", detrend = "none"|"mean" }])
--   vs.spectrum.psd(samples, dt [, { segment = n, overlap = 0.5, window = "hann", detrend = "mean" }])
--     -> { f = {...}, value = {...}, df =, enbw =, segment =, overlap =, averages =, window = }
--
-- The run methods over these (run:vdv, run:psd, ...) are in run.lua.
local core = require "vehsim.core"

local C = core.comfort
local comfort = {}
for k, f in pairs(C) do comfort[k] = f end

local FOUR_HOURS = 14400

function comfort.vdv4h(samples, dt, w, t0)
  local v = C.vdv(samples, dt, w)
  return C.vdv_exposure(v, #samples * dt, t0 or FOUR_HOURS)
end

local spectrum = {}
for k, f in pairs(core.spectrum) do spectrum[k] = f end

return { comfort = comfort, spectrum = spectrum }
