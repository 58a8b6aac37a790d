-- map_study.lua: a study for the MPI test (tests/lua/mpi/check_mpi_map.py): decks/default.k at four C1,
-- 8 ms each, through valsalva.map and a cache; one run outside the map; a C1 search (scripts/lib/c1.lua,
-- thesis method, two look-ahead steps at once) on a stand-in "GOA" of real runs; the numbers to results.json.
--   valsalva script map_study.lua DECK OUT CACHE
local deck_path, out, cache = arg[1], arg[2], arg[3]
local d = valsalva.deck.load(deck_path)
valsalva.mkdir(out)

local function last(r, column)
  local g = r:glstat()
  return g[column][#g[column]]
end

-- Outside a map: rank 0 runs it, every rank gets its result.
local base = valsalva.run(d, {cache = cache, tend = 0.004, ncpu = 1})

local cases = {}
for i, c1 in ipairs({0.024, 0.048, 0.072, 0.096}) do cases[i] = {name = "c1_" .. i, c1 = c1} end
local rs = valsalva.map(cases, function(c)
  local e = d:copy()
  e.parameters.C1 = c.c1
  local r = valsalva.run(e, {cache = cache, tend = 0.008})
  return {internal = last(r, "internal_energy"), kinetic = last(r, "kinetic_energy"), cycles = #r:glstat().time,
          cached = r.cached, rank = valsalva.rank()}
end, {quiet = true})

-- The C1 search's runs: a stand-in GOA that falls with C1 as the valve's does (1e-3 / internal energy of
-- the strip at 4 ms), its batches of candidates through valsalva.map.
local c1lib = require("c1")
local function goa_many(list)
  return valsalva.map(list, function(c1)
    local e = d:copy()
    e.parameters.C1 = c1
    return 1e-3 / last(valsalva.run(e, {cache = cache, tend = 0.004}), "internal_energy")
  end, {quiet = true, jobs = #list})
end
local target = 1e-3 / last(base, "internal_energy") * 0.8  -- reached at a C1 above the deck's 0.048
local search = c1lib.search(function(c1) return goa_many({c1})[1] end, target,
                            {method = "thesis", start = 0.02, step = 0.02, jobs = 2, goa_of_many = goa_many})
local searched = {}
for i, h in ipairs(search.history) do searched[i] = string.format("%a %a", h.c1, h.goa) end

local values, cached, ranks = {}, {}, {}
for i, r in ipairs(rs) do
  values[i] = {internal = r.internal, kinetic = r.kinetic, cycles = r.cycles}
  cached[i] = r.cached
  ranks[i] = r.rank
end
-- %a: every bit of the doubles, so that the comparison is exact.
local exact = {}
for i, v in ipairs(values) do exact[i] = string.format("%a %a %d", v.internal, v.kinetic, v.cycles) end
valsalva.json.write(out .. "/results.json", {values = exact, base = string.format("%a", last(base, "internal_energy")),
                                             base_cached = base.cached, cached = cached,
                                             search = {c1 = string.format("%a", search.c1), runs = search.runs,
                                                       converged = search.converged, history = searched}})
valsalva.json.write(out .. "/ranks.json", {ranks = ranks, world = valsalva.ranks()})
local f = assert(io.open(out .. "/log.txt", "w"))  -- written by rank 0 only
f:write("cases ", #rs, "\n")
f:close()
print("done")
