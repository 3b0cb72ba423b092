-- vehsim.gif — joining animated GIFs drawn in parts: vs.animate has several gnuplot
-- processes draw consecutive runs of frames at once (libgd's GIF terminal spends ~15 ms a
-- frame; one process is one core), then joins their files here.
--
--   gif.join(parts)  -> bytes: the first part's header and loop extension, then every
--                       part's frames in order, each with its own control extension (delay)
--   gif.parse(bytes) -> { head, gct, gct_bits, app = { application extensions },
--                         frames = { { ext, desc, rest, has_lct } } }
--
-- The GIF89a layout: "GIF89a", the logical screen descriptor (7 bytes; its flags say whether
-- a global colour table of 3·2^(n+1) bytes follows), then blocks: 0x21 extensions (label,
-- sub-blocks: 0xF9 graphic control = delay and transparency, 0xFF application = the
-- NETSCAPE2.0 loop count), 0x2C images (a 10-byte descriptor whose flags say whether a local
-- colour table follows, the LZW code size, sub-blocks), 0x3B the end. A part's frames
-- may use that part's global colour table: joined after the first part, they are given it
-- as their local one. Each part's first frame is whole (libgd's "optimize" only makes the
-- later frames of a part differences from the one before), so the joined frames compose
-- as the one-process file's do.
local M = {}

local function bad(fmt, ...) error("GIF: " .. string.format(fmt, ...), 0) end

-- the position after a run of data sub-blocks (each a length byte and its bytes; 0 ends)
local function skip_sub_blocks(s, pos)
  while true do
    local n = s:byte(pos)
    if not n then bad("truncated at byte %d", pos) end
    pos = pos + 1 + n
    if n == 0 then return pos end
  end
end

local function table_size(flags) return 3 * (1 << ((flags & 7) + 1)) end

function M.parse(s)
  if s:sub(1, 6) ~= "GIF89a" and s:sub(1, 6) ~= "GIF87a" then bad("not a GIF file") end
  if #s < 13 then bad("truncated header") end
  local flags = s:byte(11)
  local pos = 14
  local gct = ""
  if flags & 0x80 ~= 0 then
    gct = s:sub(pos, pos + table_size(flags) - 1)
    pos = pos + table_size(flags)
  end
  local out = { head = s:sub(1, pos - 1), gct = gct, gct_bits = flags & 7, app = {}, frames = {} }
  local pending = {} -- extensions before an image belong to it (its graphic control)
  while true do
    local b = s:byte(pos)
    if b == 0x3B then break
    elseif b == 0x21 then
      local label = s:byte(pos + 1)
      local stop = skip_sub_blocks(s, pos + 2)
      if label == 0xFF then out.app[#out.app + 1] = s:sub(pos, stop - 1)
      else pending[#pending + 1] = s:sub(pos, stop - 1) end
      pos = stop
    elseif b == 0x2C then
      if pos + 10 > #s then bad("truncated image descriptor at byte %d", pos) end
      local iflags = s:byte(pos + 9)
      local data = pos + 10
      if iflags & 0x80 ~= 0 then data = data + table_size(iflags) end
      local stop = skip_sub_blocks(s, data + 1) -- after the LZW code size byte
      out.frames[#out.frames + 1] = { ext = table.concat(pending), desc = s:sub(pos, pos + 9),
                                      rest = s:sub(pos + 10, stop - 1), has_lct = iflags & 0x80 ~= 0 }
      pending = {}
      pos = stop
    elseif b == nil then bad("no end (0x3B) after %d frames", #out.frames)
    else bad("unexpected byte 0x%02x at %d", b, pos) end
  end
  return out
end

function M.join(parts)
  local first = M.parse(parts[1])
  local out = { first.head, table.concat(first.app) }
  for k, bytes in ipairs(parts) do
    local part = k == 1 and first or M.parse(bytes)
    if part.head:sub(7, 10) ~= first.head:sub(7, 10) then bad("part %d has another screen size", k) end
    for _, fr in ipairs(part.frames) do
      out[#out + 1] = fr.ext
      if fr.has_lct or part.gct == first.gct then
        out[#out + 1] = fr.desc .. fr.rest
      else -- its colours are its part's global table: given to it as its own
        local flags = (fr.desc:byte(10) & 0x78) | 0x80 | part.gct_bits
        out[#out + 1] = fr.desc:sub(1, 9) .. string.char(flags) .. part.gct .. fr.rest
      end
    end
  end
  out[#out + 1] = ";"
  return table.concat(out)
end

return M
