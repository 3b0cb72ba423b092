-- vehsim.prompt — what the vehsim program's prompt adds to Lua: tab completion
-- and help().
--
--   local prompt = require "vehsim.prompt"
--   prompt.complete "vs.sim"        --> { "vs.simulate", "vs.simulate_many" }
--   prompt.complete "run:ch"        --> { "run:channel", "run:channels" }  (run a global Run)
--   prompt.help(vs.simulate)        prints the entry of docs/reference.md
--   prompt.help "run:channels"      the same by name; help "Routes" prints a section
--
-- The vehsim program calls complete() from readline's completion hook and sets the
-- global `help`. Completion only reads tables (next, rawget, metatables); it never
-- calls a function of the user's, so pressing Tab cannot run anything.
local M = {}

-- ---- completion -----------------------------------------------------------------

local KEYWORDS = {
  "and", "break", "do", "else", "elseif", "end", "false", "for", "function", "goto", "if",
  "in", "local", "nil", "not", "or", "repeat", "return", "then", "true", "until", "while",
}

-- The table a value's methods and fields come from: its metatable's `methods`
-- (vehicles, runs: their __index is a function for properties) or its __index table.
local function index_table(value)
  local mt = getmetatable(value)
  if type(mt) ~= "table" then return nil end
  if type(rawget(mt, "methods")) == "table" then return rawget(mt, "methods") end
  local index = rawget(mt, "__index")
  return type(index) == "table" and index or nil
end

-- Field names of a value reachable without running code: a table's own keys, then
-- through its metatables' __index tables (for classes such as Report), to depth 8.
local function field_names(value, want_methods)
  local names, seen, depth = {}, {}, 0
  local t = type(value) == "table" and value or index_table(value)
  while t and not seen[t] and depth < 8 do
    seen[t], depth = true, depth + 1
    for k, x in next, t do
      if type(k) == "string" and k:match "^[%a_][%w_]*$" and not k:match "^__" then
        if not want_methods or type(x) == "function" then names[k] = true end
      end
    end
    t = index_table(t)
  end
  return names
end

-- Resolve "a.b.c" from env with raw reads and metatable __index tables only.
local function resolve(chain, env)
  local value = env
  for part in chain:gmatch "[^%.]+" do
    local t = value
    local x
    while t ~= nil and x == nil do
      if type(t) == "table" then x = rawget(t, part) end
      if x == nil then
        local index = index_table(t)
        if index == t then break end
        t = index
      end
    end
    if x == nil then return nil end
    value = x
  end
  return value
end

-- The completions of `word`, the text before the cursor back to the last
-- character that cannot be part of a name: sorted, each the whole word.
function M.complete(word, env)
  env = env or _G
  local chain, sep, partial = word:match "^([%a_][%w_%.]*)([%.:])([%a_]?[%w_]*)$"
  local candidates = {}
  if chain then
    if chain:match "%.%." or chain:match "%.$" then return {} end
    local value = resolve(chain, env)
    if value == nil then return {} end
    for k in pairs(field_names(value, sep == ":")) do
      candidates[#candidates + 1] = chain .. sep .. k
    end
    chain = chain .. sep
  else
    partial = word:match "^([%a_]?[%w_]*)$"
    if not partial then return {} end
    chain = ""
    for k in pairs(field_names(env, false)) do candidates[#candidates + 1] = k end
    for _, k in ipairs(KEYWORDS) do candidates[#candidates + 1] = k end
  end
  local out, prefix = {}, chain .. partial
  for _, c in ipairs(candidates) do
    if c:sub(1, #prefix) == prefix then out[#out + 1] = c end
  end
  table.sort(out)
  -- a global and a keyword of the same name, once
  local unique = {}
  for _, c in ipairs(out) do
    if unique[#unique] ~= c then unique[#unique + 1] = c end
  end
  return unique
end

-- ---- help ------------------------------------------------------------------------

-- Which method tables the reference's object prefixes (run:, v:, ...) stand for.
local function method_tables()
  local registry = debug.getregistry()
  local function from_registry(name)
    local mt = registry[name]
    return type(mt) == "table" and (rawget(mt, "methods") or rawget(mt, "__index")) or nil
  end
  local report, study = require "vehsim.report", require "vehsim.study"
  return {
    run = from_registry "vehsim.run", v = from_registry "vehsim.vehicle",
    rt = from_registry "vehsim.route", ch = from_registry "vehsim.characteristic",
    rep = report.Report, cmp = report.Compare, best = study.Best,
  }
end

-- The name a reference code span documents: `vs.route.crg(path, opts)` -> vs.route.crg,
-- `rt:height(x)` -> rt:height (as docs/check_reference.lua reads them).
local function span_name(span)
  local name = span:match "^(vs%.[%a_][%w_%.]*)" or span:match "^([%a_]+:[%a_][%w_]*)"
  return name and (name:gsub("%.$", ""))
end

local function reference_path()
  local vs = package.loaded.vehsim
  return (vs and vs.data_dir or ".") .. "/docs/reference.md"
end

-- Parse reference.md into sections (by "## " heading) and entries: a paragraph
-- opening with a bold code span (**`vs.simulate(...)`**), or a table row whose
-- first cell holds code spans (| `rt:start()`, `rt:finish()` | ... |).
-- A table row's cells, split at the unescaped pipes (`a \| b` in a cell is one
-- cell, shown as "a | b"), trimmed.
local function row_cells(line)
  local cells = {}
  for cell in line:gsub("\\|", "\1"):gmatch "|([^|]*)" do
    cells[#cells + 1] = (cell:match "^%s*(.-)%s*$":gsub("\1", "|"))
  end
  return cells
end

local function parse_reference(text)
  local sections, entries, section, header = {}, {}, nil, nil
  local paragraph
  local function add(names, lines, kind)
    local entry = { section = section, lines = lines, kind = kind, header = header }
    for _, name in ipairs(names) do
      entries[name] = entries[name] or {}
      table.insert(entries[name], entry)
    end
  end
  -- a paragraph's names once it is complete: its code span may run across lines
  local function close_paragraph()
    if not paragraph then return end
    local joined = table.concat(paragraph, "\n")
    local names = { span_name(joined:match "^%*%*`([^`]+)`" or "") }
    local also = joined:match "^%*%*`[^`]+`%*%*%s*%(also%s+(.-)%)"
    for span in (also or ""):gmatch "`([^`]+)`" do names[#names + 1] = span_name(span) end
    add(names, paragraph, "paragraph")
    paragraph = nil
  end
  for line in (text .. "\n"):gmatch "(.-)\n" do
    local title = line:match "^##%s+(.-)%s*$"
    if title then
      close_paragraph()
      section = { title = title, lines = { line } }
      sections[#sections + 1] = section
      header = nil
    elseif section then
      table.insert(section.lines, line)
      if line:match "^%s*$" then
        close_paragraph()
      elseif line:match "^|" then
        close_paragraph()
        local cells = row_cells(line)
        if cells[#cells] == "" then cells[#cells] = nil end
        if line:match "^|%s*%-%-%-" then
          -- the separator under a table's header row
        elseif not cells[1]:match "`" then
          header = cells
        else
          local names = {}
          for span in cells[1]:gmatch "`([^`]+)`" do names[#names + 1] = span_name(span) end
          if #names > 0 then add(names, { line }, "row") end
        end
      elseif paragraph then
        table.insert(paragraph, line)
      elseif line:match "^%*%*`" then
        paragraph = { line }
      end
    end
  end
  close_paragraph()
  return sections, entries
end

local reference -- { sections =, entries =, path = } once read
local function load_reference()
  if reference then return reference end
  local path = reference_path()
  local f, err = io.open(path)
  if not f then error("help: cannot read the reference (" .. err .. "); is vs.data_dir right?", 3) end
  local text = f:read "a"
  f:close()
  local sections, entries = parse_reference(text)
  reference = { sections = sections, entries = entries, path = path }
  return reference
end

-- The documented names of a value: vs.* names resolved from the global
-- namespace, and object methods through method_tables().
local function names_of(value, entries)
  local found, tables = {}, nil
  for name in pairs(entries) do
    local prefix, method = name:match "^([%a_]+):([%a_][%w_]*)$"
    local x
    if prefix then
      tables = tables or method_tables()
      local t = tables[prefix]
      x = t and t[method]
    else
      x = resolve(name, _G)
    end
    if x ~= nil and rawequal(x, value) then found[#found + 1] = name end
  end
  table.sort(found)
  return found
end

-- Markdown to the terminal: code spans and bold marks dropped, rows as "name: text".
local function plain(s) return (s:gsub("%*%*", ""):gsub("`", "")) end
local function format_entry(entry)
  if entry.kind == "paragraph" then
    local out = {}
    for i, line in ipairs(entry.lines) do out[i] = plain(line) end
    return table.concat(out, "\n")
  end
  local cells = row_cells(entry.lines[1])
  local out = { plain(cells[1]) }
  for i = 2, #cells do
    if cells[i] ~= "" then
      local label = entry.header and entry.header[i]
      out[#out + 1] = "  " .. (label and label ~= "" and label .. ": " or "") .. plain(cells[i])
    end
  end
  return table.concat(out, "\n")
end

local function section_titles(ref)
  local titles = {}
  for i, s in ipairs(ref.sections) do titles[i] = s.title end
  return titles
end

-- help(x): the reference entry of a documented value or name; help "Section" the
-- whole section; help() what there is.
function M.help(what)
  local ref = load_reference()
  local out = {}
  if what == nil then
    out[1] = "help(name) prints a function's entry of the reference (" .. ref.path .. "):"
    out[2] = "  help(vs.simulate)   help \"run:vdv4h\"   help \"Routes\" (a whole section)"
    out[3] = "Sections: " .. table.concat(section_titles(ref), ", ")
    io.write(table.concat(out, "\n"), "\n")
    return
  end
  local names
  if type(what) == "string" then
    local key = what:gsub("%(.*$", "")
    if ref.entries[key] then names = { key } end
    if not names then
      for _, s in ipairs(ref.sections) do
        if s.title:lower() == what:lower() then
          io.write(plain(table.concat(s.lines, "\n")):gsub("%s+$", ""), "\n")
          return
        end
      end
    end
  end
  names = names or names_of(what, ref.entries)
  if #names == 0 then
    for _, lib in ipairs { "_G", "string", "table", "math", "io", "os", "coroutine", "utf8", "debug", "package" } do
      for k, x in pairs(_G[lib] or {}) do
        if rawequal(x, what) and what ~= nil and type(what) ~= "string" then
          error(string.format("help: %s%s is Lua's own: see the Lua 5.4 manual, "
                              .. "https://www.lua.org/manual/5.4/", lib == "_G" and "" or lib .. ".", k), 2)
        end
      end
    end
    error(string.format("help: %s is not documented in %s (help() lists the sections)",
                        type(what) == "string" and string.format("%q", what) or tostring(what),
                        ref.path), 2)
  end
  local printed = {}
  for _, name in ipairs(names) do
    for _, entry in ipairs(ref.entries[name]) do
      if not printed[entry] then
        printed[entry] = true
        out[#out + 1] = format_entry(entry) .. "\n  (" .. ref.path:match "[^/]*/[^/]*$" ..
                        ", " .. entry.section.title .. ")"
      end
    end
  end
  io.write(table.concat(out, "\n\n"), "\n")
end

return M
