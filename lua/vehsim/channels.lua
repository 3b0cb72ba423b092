-- vehsim.channels — what each channel of a run is: its unit and its name in words,
-- in one place (docs/reference.md "Runs" lists the channels).
--
--   channels.unit(name)     "m/s^2" for "cg.az": plain ASCII, for CSV headers and text
--                           reports ("" when dimensionless or unknown; "1" for area_factor)
--   channels.name(name)     "CG vertical acceleration", "Axle 1 total damper force" (the id
--                           itself when unknown)
--   channels.label(name)    "CG vertical acceleration (m/s²)": an axis label
--   channels.unit_text(u)   a unit as pictures print it: "m/s^2" -> "m/s²", "deg" -> "°"
--   channels.components     what a characteristic's axes are, per component (spring,
--                           damper, bumpstop, tyre, tyre_damping): { what, x (the abscissa's
--                           words), unit, force (words), slope (unit of dF/dx) }; a damper's
--                           abscissa is its rate in m/s. component_names lists them in order.
--
-- A channel id is <object>.<quantity>: the object cg, pitch, a measuring point
-- (mp1, driver, ...), wheel<i> or axle<i>; axle channels are totals over the axle's
-- wheels (a component's own force is the characteristic's, vs.plot.operating_range).
local M = {}

-- quantity -> { unit, words }; "rate" depends on the object (pitch or an axle).
local QUANTITY = {
  z = { "m", "vertical displacement" },
  vz = { "m/s", "vertical velocity" },
  az = { "m/s^2", "vertical acceleration" },
  angle = { "rad", "pitch angle" },
  acc = { "rad/s^2", "pitch acceleration" },
  deflection = { "m", "suspension deflection" },
  tyre_deflection = { "m", "tyre deflection" },
  tyre_rate = { "m/s", "tyre deflection rate" },
  force = { "N", "tyre force" },
  spring_force = { "N", "spring force" },
  damper_force = { "N", "damper force" },
  bumpstop_force = { "N", "bump stop force" },
  force_angle = { "rad", "tyre force direction φ" },
  area_factor = { "1", "contact area factor" },
}
local PITCH_RATE = { "rad/s", "pitch rate" }
local AXLE_RATE = { "m/s", "suspension deflection rate" }

local function parts(name)
  if type(name) ~= "string" then return nil end
  local object, quantity = name:match "^(.-)%.([%w_]+)$"
  if not object then return nil end
  local q = QUANTITY[quantity]
  if quantity == "rate" then q = object == "pitch" and PITCH_RATE or AXLE_RATE end
  return object, q
end

function M.unit(name)
  if name == "time" then return "s" end
  local _, q = parts(name)
  return q and q[1] or ""
end

-- "CG", "body", "wheel 2", "axle 1", "MP1"
local function object_words(object)
  if object == "cg" then return "CG" end
  if object == "pitch" then return "body" end
  local kind, i = object:match "^(%a+)(%d+)$"
  if kind == "wheel" then return "wheel " .. i end
  if kind == "axle" then return "axle " .. i end
  return object:upper()
end

function M.name(name)
  if name == "time" then return "time" end
  local object, q = parts(name)
  if not q then return tostring(name) end
  local total = object:match "^axle%d+$" and q[1] == "N" -- a force of the axle's wheels together
  local words = object_words(object) .. (total and " total " or " ") .. q[2]
  return (words:gsub("^%l", string.upper))
end

local SUPERSCRIPT = { ["0"] = "⁰", ["1"] = "¹", ["2"] = "²", ["3"] = "³", ["4"] = "⁴", ["5"] = "⁵",
                      ["6"] = "⁶", ["7"] = "⁷", ["8"] = "⁸", ["9"] = "⁹", ["-"] = "⁻" }

function M.unit_text(u)
  u = tostring(u)
  u = u:gsub("%^(%-?%d+)(%.?%d*)", function(int, frac)
    if frac ~= "" then return nil end -- m/s^1.75 stays as written
    return (int:gsub(".", SUPERSCRIPT))
  end)
  return (u:gsub("%f[%a]deg%f[%A]", "°"))
end

function M.label(name)
  local u = M.unit(name)
  local words = M.name(name)
  if u == "" or u == "1" then return words end
  return string.format("%s (%s)", words, M.unit_text(u))
end

M.components = {
  spring = { what = "spring", x = "deflection", unit = "m", force = "spring force", slope = "N/m" },
  bumpstop = { what = "bump stop", x = "deflection", unit = "m", force = "bump stop force", slope = "N/m" },
  damper = { what = "damper", x = "rate", unit = "m/s", force = "damper force", slope = "N·s/m" },
  tyre = { what = "tyre", x = "deflection", unit = "m", force = "tyre force", slope = "N/m" },
  tyre_damping = { what = "tyre damping", x = "deflection rate", unit = "m/s", force = "tyre damping force",
                   slope = "N·s/m" },
}
M.component_names = { "spring", "damper", "bumpstop", "tyre", "tyre_damping" }

return M
