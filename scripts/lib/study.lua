-- study.lua: what the study scripts share - the forward model GOA(C1) of a valve deck (one cached
-- valsalva.run per evaluation), the C1 search report (JSON, CSV, the Fig. 4.5-style SVG), unit
-- conversions and table printing.

local c1 = require("c1")

local M = {}

--- The thesis's six cases (§4.4, §4.5, Fig. 4.39), from their one declaration (valve/cases.hpp) via
--- valsalva.valve.cases(): every field of a case, plus goa (the measured GOA the C1 search targets,
--- cm²: goa_max_cm2) and c1 (the C1 the thesis reports, MPa).
M.thesis_cases = valsalva.valve.cases()
for _, c in ipairs(M.thesis_cases) do c.goa = c.goa_max_cm2 end

function M.thesis_case(name)
  for _, c in ipairs(M.thesis_cases) do if c.name == name then return c end end
  return nil
end

--- kg/m³ -> the deck's density unit. The valve decks use mm, s, t (tonne), N, MPa: 1 kg/m³ = 1e-12 t/mm³.
--- A deck whose RHO is already of order 1e3 is taken to be in kg/m³ (SI), of order 1 in g/cm³.
function M.density_in_deck_units(kg_m3, deck_rho)
  if deck_rho and deck_rho > 100 then return kg_m3, "kg/m³" end
  if deck_rho and deck_rho > 0.1 then return kg_m3 * 1e-3, "g/cm³" end
  return kg_m3 * 1e-12, "t/mm³"
end

--- The valve_metrics.json field each GOA measure reads: the largest sample (the thesis's maximum
--- GOA) or the largest 20 ms moving average (the plateau without the leaflet's flutter).
M.goa_measures = {max = "goa_max_cm2", plateau = "goa_plateau_cm2"}

--- The forward model of a deck: goa_of(c1) copies the deck, sets parameter `param` (default C1), runs
--- it (cached by deck text) and returns its GOA (opts.measure: "max", default, or "plateau") from
--- valve_metrics.json, and the run.
--- opts: cache (folder), tend, ncpu, param, measure, on_run(c1, goa, r).
function M.goa_function(d, opts)
  opts = opts or {}
  local param = opts.param or "C1"
  local field = M.goa_measures[opts.measure or "max"]
  if not field then error("unknown GOA measure '" .. tostring(opts.measure) .. "'; expected max or plateau", 2) end
  return function(c)
    local dd = d:copy()
    dd.parameters[param] = c
    local r = valsalva.run(dd, {cache = opts.cache or true, tend = opts.tend, ncpu = opts.ncpu, quiet = true, valve = true})
    if not r.ok then
      error(string.format("the run at %s = %.6g failed (status %d): %s [%s]", param, c, r.status, r.message, r.dir), 0)
    end
    local m = r:metrics()
    if type(m[field]) ~= "number" then
      error(string.format("the run at %s = %.6g reported no %s [%s]", param, c, field, r.dir), 0)
    end
    if opts.on_run then opts.on_run(c, m[field], r) end
    return m[field], r
  end
end

--- Several C1 values at once, as processes (valsalva.map), for the searches' look-ahead steps.
function M.goa_many_function(d, opts)
  local goa_of = M.goa_function(d, opts)
  return function(list)
    return (valsalva.map(list, function(c) return (goa_of(c)) end,
      {jobs = opts.jobs, quiet = true, label = "C1 runs"}))
  end
end

--- Runs the C1 search of a deck. opts: target (cm²), method, start, step, tol, jobs, cache, tend, ncpu,
--- log (bool: print each evaluation).
function M.search_deck(d, opts)
  local log
  if opts.log then
    log = function(c, g, n)
      io.stderr:write(string.format("  run %2d: C1 = %-10.5g MPa  GOA = %.4g cm²  (target %.4g)\n", n, c, g, opts.target))
    end
  end
  local sopts = {method = opts.method, start = opts.start, step = opts.step, tol = opts.tol, max_runs = opts.max_runs,
                 jobs = opts.jobs, log = log}
  if (opts.jobs or 1) > 1 then sopts.goa_of_many = M.goa_many_function(d, opts) end
  return c1.search(M.goa_function(d, opts), opts.target, sopts)
end

--- Writes <dir>/c1_search.json, c1_search.csv and c1_search.svg for a search result.
function M.write_report(res, dir, meta)
  meta = meta or {}
  valsalva.mkdir(dir)
  local cs, gs = {}, {}
  for i, row in ipairs(res.table) do cs[i], gs[i] = row.c1, row.goa end
  local report = {
    method = res.method, c1_mpa = res.c1, goa_cm2_at_c1 = res.goa, target_goa_cm2 = res.target,
    error_pct = res.error_pct, converged = res.converged, tol = res.tol, runs = res.runs,
    log_slope = res.log_slope, c1_uncertainty_pct = res.c1_uncertainty_pct, bracket_mpa = res.bracket,
    table = {c1_mpa = cs, goa_cm2 = gs},
    evaluations = res.history,
  }
  for k, v in pairs(meta) do report[k] = v end
  valsalva.json.write(dir .. "/c1_search.json", report)
  valsalva.csv.write(dir .. "/c1_search.csv", {c1_mpa = cs, goa_cm2 = gs}, {"c1_mpa", "goa_cm2"})
  valsalva.plot.lines{
    title = string.format("%s: GOA vs C1 (%s method)", meta.case or meta.deck or "valve", res.method),
    x = cs, series = {{name = "predicted max GOA", y = gs}},
    xlabel = "C1 (MPa)", ylabel = "maximum GOA (cm²)", logx = true,
    hlines = {{y = res.target, label = string.format("measured GOA %.3g cm²", res.target)}},
    vlines = {{x = res.c1, label = string.format("C1 = %.3g MPa", res.c1)}},
    file = dir .. "/c1_search.svg",
  }
  return report
end

--- Appends the options every study script takes (valsalva.args entries) to `spec`:
--- --method, --c1-start, --tol, --out, --cache, --jobs, --tend. o: out (default folder), jobs, jobs_help.
function M.with_search_options(spec, o)
  local common = {
    {"--method", choices = {"thesis", "brent"}, default = "brent",
     help = "thesis: steps + linear interpolation (Fig. 4.3); brent: log-C1 bracketing + Brent"},
    {"--c1-start", type = "number", default = 0.1, help = "initial guess of C1 (MPa)"},
    {"--tol", type = "number", default = 0.01, help = "relative GOA tolerance"},
    {"--out", metavar = "DIR", default = o.out, help = "output folder"},
    {"--cache", metavar = "DIR", help = "run cache (default: OUT/cache)"},
    {"--jobs", type = "integer", default = o.jobs, help = o.jobs_help},
    {"--tend", type = "number", help = "end time override (s)"},
    {"--measure", choices = {"max", "plateau"}, default = "max",
     help = "GOA of a run: largest sample (thesis) or largest 20 ms mean (without flutter)"},
  }
  for _, e in ipairs(common) do spec[#spec + 1] = e end
  return spec
end

--- Prints rows as an aligned text table; columns = {{"title", key, "%fmt"}, ...}.
function M.print_table(rows, columns, out)
  out = out or io.stdout
  local cells, widths = {}, {}
  for j, col in ipairs(columns) do widths[j] = #col[1] end
  for i, row in ipairs(rows) do
    cells[i] = {}
    for j, col in ipairs(columns) do
      local v = row[col[2]]
      local s
      if v == nil then s = col[1] == "" and "" or "-"
      elseif col[3] and type(v) == "number" then s = string.format(col[3], v)
      else s = tostring(v) end
      cells[i][j] = s
      widths[j] = math.max(widths[j], utf8.len(s) or #s)
    end
  end
  local function line(vals)
    local parts = {}
    for j, s in ipairs(vals) do parts[j] = s .. string.rep(" ", widths[j] - (utf8.len(s) or #s)) end
    out:write(table.concat(parts, "  "), "\n")
  end
  local head = {}
  for j, col in ipairs(columns) do head[j] = col[1] end
  line(head)
  local rule = {}
  for j in ipairs(columns) do rule[j] = string.rep("-", widths[j]) end
  line(rule)
  for i in ipairs(rows) do line(cells[i]) end
end

function M.basename(p) return (p:match("([^/]+)$") or p) end
function M.stem(p) return (M.basename(p):gsub("%.[^.]*$", "")) end

return M
