-- docs/check_links.lua — every link and every cited file of the user guide resolves
-- inside the repository.
--
-- Run: build/vehsim docs/check_links.lua [REPO_ROOT]   (CTest: cli.test_docs_links)
--
-- Over README.md and every docs/**/*.md:
-- 1. each markdown link [text](target) that is not a web address names a file or
--    folder of the repository (relative to the page; it may not leave the
--    repository), and a "#fragment" names a heading of the target page (GitHub's
--    anchors: lower case, punctuation dropped, spaces to hyphens);
-- 2. each file path cited in the text (src/core/model.c, tests/c/test_tyre.c,
--    scripts/demo.lua, `vehicles/okapi6x6.lua`, ...: a path under one of the
--    repository's top folders) exists, relative to the repository or to the page;
--    placeholders (NAME, DIR, *) are skipped;
-- 3. no page cites the project's internal specification (MODEL.md, OPTIMISER.md, …,
--    spec/), which users do not have: the theory is in docs/theory/.
-- Prints "N passed, M failed" and exits non-zero on failure, like tests/lua.
local lfs = require "lfs"
local here = debug.getinfo(1, "S").source:match "^@(.*)/[^/]*$" or "."
local root = arg and arg[1] or (here .. "/..")

package.path = here .. "/../tests/lua/?.lua;" .. package.path
local T = require "testlib" -- T.ok, T.done: "N passed, M failed" and the exit status
local function check(ok, message) T.ok(ok, message) end

local function exists(path) return lfs.attributes(path, "mode") ~= nil end
local function read(path)
  local f = assert(io.open(path))
  local text = f:read "a"
  f:close()
  return text
end

-- "a/b/../c" -> "a/c"; nil when the path climbs above its start
local function normalise(path)
  local parts = {}
  for part in path:gmatch "[^/]+" do
    if part == ".." then
      if #parts == 0 then return nil end
      parts[#parts] = nil
    elseif part ~= "." then
      parts[#parts + 1] = part
    end
  end
  return table.concat(parts, "/")
end

-- the pages: README.md and docs/**/*.md, as paths relative to the root
local pages = { "README.md" }
local function walk(dir)
  local names = {}
  for name in lfs.dir(root .. "/" .. dir) do
    if name:sub(1, 1) ~= "." then names[#names + 1] = name end
  end
  table.sort(names)
  for _, name in ipairs(names) do
    local rel = dir .. "/" .. name
    local mode = lfs.attributes(root .. "/" .. rel, "mode")
    if mode == "directory" then walk(rel)
    elseif name:match "%.md$" then pages[#pages + 1] = rel end
  end
end
walk "docs"

-- prose lines of a page: fenced code blocks are examples (their paths are checked
-- as citations, their brackets are not links)
local function split(text)
  local prose, code, fenced = {}, {}, false
  for line in (text .. "\n"):gmatch "(.-)\n" do
    if line:match "^%s*```" then fenced = not fenced
    elseif fenced then code[#code + 1] = line
    else prose[#prose + 1] = line end
  end
  return table.concat(prose, "\n"), table.concat(code, "\n")
end

-- GitHub's heading anchors
local anchors_of = {}
local function anchors(page)
  if anchors_of[page] then return anchors_of[page] end
  local set, count = {}, {}
  local prose = split(read(root .. "/" .. page))
  for line in (prose .. "\n"):gmatch "(.-)\n" do
    local title = line:match "^#+%s+(.-)%s*#*%s*$"
    if title then
      title = title:gsub("`", ""):gsub("%b[]%b()", function(link) return link:match "^%[(.-)%]" end)
      local slug = title:lower():gsub("[^%w%s_%-\128-\255]", "")
      -- drop the punctuation of UTF-8 (–, ·, ×, …) as GitHub does; keep letters
      slug = slug:gsub("\226\128[\144-\191]", ""):gsub("\195\151", ""):gsub("\194[\128-\191]", "")
      slug = slug:gsub("%s", "-")
      local n = count[slug]
      count[slug] = (n or -1) + 1
      set[n and (slug .. "-" .. (n + 1)) or slug] = true
    end
  end
  anchors_of[page] = set
  return set
end

local TOP = {}
for name in lfs.dir(root) do
  if name:sub(1, 1) ~= "." and lfs.attributes(root .. "/" .. name, "mode") == "directory"
     and not name:match "^build" and name ~= "out" then
    TOP[name] = true
  end
end

local SPEC = { "MODEL.md", "RIDE_COMFORT.md", "OPTIMISER.md", "SECTOR_TYRE.md", "CASES.md",
               "LEGACY_NUMBERS.md", "INTERFACE.md" }

local links, citations = 0, 0
for _, page in ipairs(pages) do
  local dir = page:match "^(.*)/[^/]*$" or ""
  local text = read(root .. "/" .. page)
  local prose, code = split(text)

  -- 1. links (code spans removed: `[x](y)` in code is no link)
  local bare = prose:gsub("`[^`]*`", "")
  for target in bare:gmatch "%b[]%(([^)%s]+)%)" do
    if not target:match "^%a[%w+.-]*:" then -- http:, https:, mailto:
      links = links + 1
      local file, fragment = target:match "^([^#]*)#?(.*)$"
      local rel = file == "" and page or normalise((dir ~= "" and dir .. "/" or "") .. file)
      local ok = rel ~= nil and exists(root .. "/" .. rel)
      check(ok, string.format("%s: link (%s): %s", page, target,
                              rel and "no such file in the repository" or "leaves the repository"))
      if ok and fragment ~= "" then
        check(rel:match "%.md$" and anchors(rel)[fragment],
              string.format("%s: link (%s): no heading #%s in %s", page, target, fragment, rel))
      end
    end
  end

  -- 2. cited files
  local seen = {}
  for path in (prose .. "\n" .. code):gmatch "[%w_%.%-/]+" do
    local top = path:match "^([%w_%-]+)/"
    local is_file = path:match "/[%w_%-%.]*%.%a+$" or path:match "/$"
    if top and TOP[top] and is_file and not seen[path] then
      seen[path] = true
      local p = path:gsub("%.$", "")
      local placeholder = p:match "%u%u%u" or p:match "%*"
      if not placeholder then
        citations = citations + 1
        local in_page_dir = dir ~= "" and normalise(dir .. "/" .. p)
        check(exists(root .. "/" .. p) or (in_page_dir and exists(root .. "/" .. in_page_dir)),
              string.format("%s: cites %s, which is not in the repository", page, p))
      end
    end
  end

  -- 3. no internal specification
  for _, name in ipairs(SPEC) do
    check(not text:find(name, 1, true), string.format("%s cites %s (the internal spec): cite docs/theory/", page, name))
  end
  check(not text:find("spec/", 1, true), page .. " cites the internal spec/ folder: cite docs/theory/")
end

check(links > 50, string.format("the pages have links (%d found)", links))
check(citations > 10, string.format("the pages cite files (%d found)", citations))
print(string.format("%d pages, %d links, %d cited files", #pages, links, citations))
T.done()
