-- c1_search.lua: the patient-specific leaflet stiffness C1 of a valve deck from a measured GOA (thesis
-- §4.3, Fig. 4.3). Each evaluation is one forward run of the deck with *PARAMETER C1 set; the GOA is
-- the run's maximum geometric orifice area (valve_metrics.json goa_max_cm2).
--
--   valsalva script scripts/c1_search.lua --deck decks/valve/invivo_patient1.k --goa 0.74
--
-- Writes <out>/c1_search.json (c1_mpa, goa_cm2_at_c1, runs, the GOA-vs-C1 table, method),
-- c1_search.csv and c1_search.svg (GOA vs C1 as Fig. 4.5). Runs are cached in <out>/cache by deck text,
-- so running the search again (or with the other method) reuses every C1 already solved.
local study = require("study")

local opt = valsalva.args(study.with_search_options({
  description = "Finds the leaflet stiffness C1 (MPa) whose predicted maximum GOA matches the measured one.",
  {"--deck", metavar = "DECK", required = true, help = "valve deck with *PARAMETER C1"},
  {"--goa", type = "number", metavar = "CM2", required = true, help = "measured GOA (cm²)"},
  {"--c1-step", type = "number", help = "thesis method: C1 increment (MPa; default: the initial guess)"},
  {"--max-runs", type = "integer", default = 60, help = "give up after this many runs"},
  {"--param", default = "C1", help = "the deck parameter searched"},
  {"--ncpu", type = "integer", help = "OpenMP threads per run (default: cores / jobs)"},
  {"--quiet", type = "flag", help = "no line per run"},
}, {out = "c1_search", jobs = 1, jobs_help = "runs at once (look-ahead steps / bracket candidates)"}), arg)

local d = valsalva.deck.load(opt.deck)
local res = study.search_deck(d, {
  target = opt.goa, method = opt.method, start = opt.c1_start, step = opt.c1_step, tol = opt.tol,
  max_runs = opt.max_runs, jobs = opt.jobs, cache = opt.cache or (opt.out .. "/cache"), tend = opt.tend, measure = opt.measure,
  ncpu = opt.ncpu, param = opt.param, log = not opt.quiet,
})
study.write_report(res, opt.out, {deck = opt.deck, deck_hash = d:hash(), case = study.stem(opt.deck)})

print(string.format("%s: C1 = %.4g MPa (GOA %.4g cm² vs measured %.4g, %+.2f %%) after %d runs, %s method%s",
  study.stem(opt.deck), res.c1, res.goa, opt.goa, res.error_pct, res.runs, res.method,
  res.converged and "" or " (NOT within tolerance)"))
if res.log_slope and res.log_slope ~= 0 then
  print(string.format("  a 1 %% error in the measured GOA moves C1 by about %.2g %% (d ln GOA / d ln C1 = %.3g)",
    1 / math.abs(res.log_slope), res.log_slope))
end
print("  " .. opt.out .. "/c1_search.json, c1_search.csv, c1_search.svg")
