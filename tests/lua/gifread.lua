-- gifread — the tests' own GIF reader (independent of vehsim.gif, which it checks):
-- the blocks of a GIF89a file, the frames' delays, and the pictures shown, decoded
-- (LZW) and composed frame upon frame as a viewer does.
--
-- local gifread = require "gifread"
-- local g = gifread.read(bytes) -> nil, why | { width, height, loops (NETSCAPE count or nil),
--     applications (their count), frames = { { delay (1/100 s), disposal, transparent (index or nil),
--     x, y, w, h, interlaced, colours (3-byte strings, 0-based), code_size, data } } }
-- gifread.pictures(g, wanted) -> { [k] = the screen after frame k, one 3-byte colour per pixel
--     (a string of width·height·3 bytes) } for the frames k in `wanted` (a set; nil: every one)
local M = {}

local function colour_table(s, p, flags)
  local n = 1 << ((flags & 7) + 1)
  local t = {}
  for i = 0, n - 1 do t[i] = s:sub(p + 3 * i, p + 3 * i + 2) end
  return t, p + 3 * n
end

-- the bytes of a run of data sub-blocks from p, and the position after its 0 terminator
local function sub_blocks(s, p)
  local out = {}
  while true do
    local n = s:byte(p)
    if not n then return nil end
    if n == 0 then return table.concat(out), p + 1 end
    out[#out + 1] = s:sub(p + 1, p + n)
    p = p + 1 + n
  end
end

local function u16(s, p) return s:byte(p) + 256 * s:byte(p + 1) end

function M.read(s)
  if s:sub(1, 6) ~= "GIF89a" then return nil, "not GIF89a" end
  local g = { width = u16(s, 7), height = u16(s, 9), frames = {}, applications = 0 }
  local flags = s:byte(11)
  g.background = s:byte(12)
  local p = 14
  if flags & 0x80 ~= 0 then g.colours, p = colour_table(s, p, flags) end
  local control = {}
  while true do
    local b = s:byte(p)
    if b == 0x3B then return g
    elseif b == 0x21 then
      local label = s:byte(p + 1)
      local data, after = sub_blocks(s, p + 2)
      if not data then return nil, "truncated extension" end
      if label == 0xF9 then
        local packed = data:byte(1)
        control = { delay = u16(data, 2), disposal = (packed >> 2) & 7,
                    transparent = packed & 1 == 1 and data:byte(4) or nil }
      elseif label == 0xFF then
        g.applications = g.applications + 1
        if data:sub(1, 11) == "NETSCAPE2.0" then g.loops = u16(data, 13) end -- after the sub-block id 1
      end
      p = after
    elseif b == 0x2C then
      local f = { x = u16(s, p + 1), y = u16(s, p + 3), w = u16(s, p + 5), h = u16(s, p + 7),
                  delay = control.delay, disposal = control.disposal, transparent = control.transparent }
      local iflags = s:byte(p + 9)
      f.interlaced = iflags & 0x40 ~= 0
      p = p + 10
      if iflags & 0x80 ~= 0 then f.colours, p = colour_table(s, p, iflags) else f.colours = g.colours end
      f.code_size = s:byte(p)
      f.data, p = sub_blocks(s, p + 1)
      if not f.data then return nil, "truncated image" end
      g.frames[#g.frames + 1] = f
      control = {}
    else
      return nil, string.format("unexpected byte 0x%02x at %d", b or -1, p)
    end
  end
end

-- LZW (GIF's variant: codes LSB first, the width grows at 2^width, at most 12 bits)
local function decode(data, m)
  local clear, stop = 1 << m, (1 << m) + 1
  local base = {}
  for i = 0, clear - 1 do base[i] = string.char(i) end
  local dict, size, next_code, prev = setmetatable({}, { __index = base }), m + 1, stop + 1, nil
  local out, acc, bits, pos = {}, 0, 0, 1
  while true do
    while bits < size do
      local byte = data:byte(pos)
      if not byte then return table.concat(out) end
      acc, bits, pos = acc | (byte << bits), bits + 8, pos + 1
    end
    local code = acc & ((1 << size) - 1)
    acc, bits = acc >> size, bits - size
    if code == clear then
      dict, size, next_code, prev = setmetatable({}, { __index = base }), m + 1, stop + 1, nil
    elseif code == stop then
      return table.concat(out)
    else
      local entry = code < next_code and dict[code] or (code == next_code and prev and prev .. prev:sub(1, 1))
      if not entry then error("bad LZW code " .. code) end
      out[#out + 1] = entry
      if prev and next_code < 4096 then
        dict[next_code] = prev .. entry:sub(1, 1)
        next_code = next_code + 1
        if next_code == 1 << size and size < 12 then size = size + 1 end
      end
      prev = entry
    end
  end
end

function M.pictures(g, wanted)
  local W, H = g.width, g.height
  local bg = g.colours and g.colours[g.background] or "\0\0\0"
  local screen = {}
  for i = 1, W * H do screen[i] = bg end
  local out = {}
  for k, f in ipairs(g.frames) do
    assert(not f.interlaced, "interlaced frames are not read here")
    assert(f.disposal ~= 3, "disposal 3 (restore previous) is not read here")
    local pixels = decode(f.data, f.code_size)
    assert(#pixels >= f.w * f.h, string.format("frame %d: %d pixels for %d×%d", k, #pixels, f.w, f.h))
    for row = 0, f.h - 1 do
      local base = (f.y + row) * W + f.x
      for col = 0, f.w - 1 do
        local index = pixels:byte(row * f.w + col + 1)
        if index ~= f.transparent then screen[base + col + 1] = f.colours[index] end
      end
    end
    if not wanted or wanted[k] then out[k] = table.concat(screen) end
    if f.disposal == 2 then -- back to the background where this frame was
      for row = 0, f.h - 1 do
        for col = 0, f.w - 1 do screen[(f.y + row) * W + f.x + col + 1] = bg end
      end
    end
  end
  return out
end

return M
