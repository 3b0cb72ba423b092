-- vehsim.show — how the prompt prints values.
--
-- Objects print through their __tostring (a route, a characteristic, later a
-- vehicle or an equilibrium report); plain tables print as readable Lua
-- constructors, nested, sorted by key, in full: a listing such as
-- run:channels() is never cut short, and long arrays of plain values are
-- packed several to a line.
local M = {}

local MAX_DEPTH = 4
local WIDTH = 78

local function is_identifier(s)
  return type(s) == "string" and s:match "^[%a_][%w_]*$" ~= nil
end

local function format_number(v)
  if math.type(v) == "integer" then return tostring(v) end
  return string.format("%.6g", v)
end

local function render(value, depth, seen)
  local t = type(value)
  if t == "number" then return format_number(value) end
  if t == "string" then return string.format("%q", value) end
  if t ~= "table" then return tostring(value) end
  local mt = getmetatable(value)
  if mt and mt.__tostring then return tostring(value) end
  if seen[value] then return "<cycle>" end
  if depth > MAX_DEPTH then return "{...}" end
  seen[value] = true

  local parts, n = {}, #value
  for i = 1, n do
    parts[#parts + 1] = render(value[i], depth + 1, seen)
  end

  local keys = {}
  for k in pairs(value) do
    if not (math.type(k) == "integer" and k >= 1 and k <= n) then keys[#keys + 1] = k end
  end
  table.sort(keys, function(a, b)
    if type(a) == type(b) and (type(a) == "string" or type(a) == "number") then return a < b end
    return type(a) < type(b)
  end)
  for _, k in ipairs(keys) do
    local key = is_identifier(k) and k or "[" .. render(k, depth + 1, seen) .. "]"
    parts[#parts + 1] = key .. " = " .. render(value[k], depth + 1, seen)
  end
  seen[value] = nil
  local flat = "{ " .. table.concat(parts, ", ") .. " }"
  if #parts == 0 then return "{}" end
  if #flat <= WIDTH then return flat end
  local indent = string.rep("  ", depth)
  if #keys == 0 and not flat:find("\n", 1, true) then
    -- an array of plain values: as many to a line as fit
    local lines, line = {}, indent .. " "
    for i, part in ipairs(parts) do
      local piece = " " .. part .. (i < #parts and "," or "")
      if #line + #piece > WIDTH and #line > #indent + 1 then
        lines[#lines + 1] = line
        line = indent .. " "
      end
      line = line .. piece
    end
    lines[#lines + 1] = line
    return "{\n" .. table.concat(lines, "\n") .. "\n" .. indent .. "}"
  end
  return "{\n" .. indent .. "  " .. table.concat(parts, ",\n" .. indent .. "  ") .. "\n" .. indent .. "}"
end

-- Render one value as text (used by the prompt, and handy in scripts).
function M.render(value) return render(value, 0, {}) end

-- Print the values of a prompt entry, tab-separated.
function M.show(...)
  local n = select("#", ...)
  local out = {}
  for i = 1, n do out[i] = M.render((select(i, ...))) end
  io.write(table.concat(out, "\t"), "\n")
end

return M
