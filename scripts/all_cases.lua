-- all_cases.lua: the thesis's six cases end to end - three in vitro valves and three patients - each
-- with its measured GOA, C1 found by the C1 search, beside the thesis's values (Fig. 4.39).
--
--   valsalva script scripts/all_cases.lua [--jobs N] [--method thesis|brent]
--
-- Decks come from decks/valve/<case>.k (next to this folder) or --decks DIR; --generate makes missing
-- ones with `valsalva valve deck --case NAME -o FILE`. The cases run concurrently (--jobs); each writes
-- <out>/<case>/c1_search.{json,csv,svg}; the summary is <out>/all_cases.{json,csv,svg}.
local study = require("study")

local names = {}
for _, c in ipairs(study.thesis_cases) do names[#names + 1] = c.name end

local opt = valsalva.args(study.with_search_options({
  description = "C1 of the thesis's six cases (Fig. 4.39) from their measured GOA.",
  {"--decks", metavar = "DIR", default = valsalva.script_dir .. "/../decks/valve", help = "folder of <case>.k decks"},
  {"--cases", metavar = "A,B,...", help = "subset of: " .. table.concat(names, ", ")},
  {"--generate", type = "flag", help = "make missing decks with `valsalva valve deck`"},
  {"--generator", default = valsalva.binary, help = "program that generates decks"},
}, {out = "all_cases", jobs = math.min(6, valsalva.cores()), jobs_help = "cases at once"}), arg)

local cases = {}
if opt.cases then
  for n in opt.cases:gmatch("[^,%s]+") do
    local c = study.thesis_case(n)
    if not c then error("unknown case " .. n .. "; cases: " .. table.concat(names, ", "), 0) end
    cases[#cases + 1] = c
  end
else
  cases = study.thesis_cases
end

valsalva.mkdir(opt.out)
local cache = opt.cache or (opt.out .. "/cache")
local jobs = {}
for _, c in ipairs(cases) do
  local path = opt.decks .. "/" .. c.name .. ".k"
  if not valsalva.exists(path) then
    if not opt.generate then
      error(string.format("no deck %s (give --decks DIR, or --generate to make it)", path), 0)
    end
    path = opt.out .. "/decks/" .. c.name .. ".k"
    valsalva.mkdir(opt.out .. "/decks")
    local cmd = {opt.generator, "valve", "deck", "--case", c.name, "-o", path}
    local status = valsalva.execute(cmd)
    if status ~= 0 then error(string.format("generating %s failed (status %d)", c.name, status), 0) end
  end
  jobs[#jobs + 1] = {name = c.name, label = c.label, goa = c.goa, thesis_c1 = c.c1, deck = path}
end

local results, errors = valsalva.map(jobs, function(job)
  local d = valsalva.deck.load(job.deck)
  local res = study.search_deck(d, {target = job.goa, method = opt.method, start = opt.c1_start, tol = opt.tol,
                                    cache = cache, tend = opt.tend, measure = opt.measure})
  study.write_report(res, opt.out .. "/" .. job.name, {case = job.name, deck = job.deck, thesis_c1_mpa = job.thesis_c1})
  return {c1 = res.c1, goa = res.goa, runs = res.runs, converged = res.converged, error_pct = res.error_pct}
end, {jobs = opt.jobs, label = "all cases", keep_going = true})

local rows, summary = {}, {}
local csv = {case = {}, goa_cm2 = {}, c1_mpa = {}, thesis_c1_mpa = {}, ratio = {}, runs = {}}
for i, job in ipairs(jobs) do
  local r = results[i]
  local row = {case = job.name, goa = job.goa, c1 = r and r.c1, thesis = job.thesis_c1,
               ratio = r and r.c1 / job.thesis_c1, runs = r and r.runs, goa_found = r and r.goa,
               note = errors[i] and "FAILED" or (r and not r.converged and "not converged" or nil)}
  rows[#rows + 1] = row
  summary[#summary + 1] = {case = job.name, deck = job.deck, measured_goa_cm2 = job.goa, c1_mpa = row.c1,
                           goa_cm2_at_c1 = row.goa_found, thesis_c1_mpa = job.thesis_c1, ratio_to_thesis = row.ratio,
                           runs = row.runs, converged = r and r.converged, error = errors[i]}
  local n = #csv.case + 1
  csv.case[n], csv.goa_cm2[n], csv.c1_mpa[n] = job.name, job.goa, row.c1
  csv.thesis_c1_mpa[n], csv.ratio[n], csv.runs[n] = job.thesis_c1, row.ratio, row.runs
end

print(string.format("\nC1 per case (%s method)\n", opt.method))
study.print_table(rows, {
  {"case", "case"}, {"measured GOA (cm²)", "goa", "%.3g"}, {"C1 (MPa)", "c1", "%.4g"},
  {"GOA at C1 (cm²)", "goa_found", "%.4g"}, {"thesis C1 (MPa)", "thesis", "%.4g"}, {"ratio", "ratio", "%.3g"},
  {"runs", "runs"}, {"", "note"},
})
for i, e in pairs(errors) do io.stderr:write(jobs[i].name, ": ", e:match("^[^\n]*"), "\n") end

valsalva.json.write(opt.out .. "/all_cases.json", {method = opt.method, cases = summary})
valsalva.csv.write(opt.out .. "/all_cases.csv", csv, {"case", "goa_cm2", "c1_mpa", "thesis_c1_mpa", "ratio", "runs"})
local labels, ours, theirs = {}, {}, {}
for i, job in ipairs(jobs) do
  labels[i] = job.label
  ours[i] = rows[i].c1 or 0 / 0
  theirs[i] = job.thesis_c1
end
valsalva.plot.bars{
  title = "C1 for all cases (thesis Fig. 4.39)", labels = labels, ylabel = "C1 (MPa)", width = 960,
  series = {{name = "Valsalva", values = ours}, {name = "thesis", values = theirs}},
  file = opt.out .. "/all_cases.svg",
}
print(opt.out .. "/all_cases.json, all_cases.csv, all_cases.svg")
if next(errors) then return 3 end
