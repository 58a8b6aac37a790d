-- c1.lua: the C1 search of thesis §4.3 as pure functions of a model goa_of(c1) -> GOA (cm²), so that the
-- same code drives forward runs of a valve deck and the tests' synthetic GOA(C1) curves.
--
--   local c1 = require("c1")
--   local res = c1.search(goa_of, target, {method = "brent", start = 0.1})
--   -- res.c1, res.goa, res.runs, res.table = {{c1=, goa=}, ...} sorted by C1
--
-- Two methods:
--   thesis  Fig. 4.3: raise C1 by fixed steps from the initial guess until the predicted maximum GOA
--           falls below the measured one, then interpolate linearly between the last two C1 values
--           (one more run at the interpolated C1 reports its GOA). Extension: a start whose GOA is
--           already below the target halves C1 until the GOA is above it.
--   brent   (default) bracket the root of f(u) = ln(GOA(e^u) / target) in u = ln C1, expanding by
--           log-log secant steps, then Brent's method on the bracket until |GOA - target| <= tol·target.
--           GOA(C1) is J-shaped (steep, then flat): in log-log coordinates it is far closer to a line,
--           which is what makes secant and interpolation steps pay off.
-- A model can also be given for batches (opts.goa_of_many(list) -> list), used to evaluate several step
-- values at once (thesis method) or several bracket candidates (brent) when jobs > 1.

local M = {}

local function finite(x) return type(x) == "number" and x == x and x ~= math.huge and x ~= -math.huge end

--- An evaluator that remembers every (C1, GOA) pair, never runs the same C1 twice, and keeps count.
local function evaluator(goa_of, opts)
  local hist, memo = {}, {}
  local max_runs = opts.max_runs or 60
  local function key(c) return string.format("%.12g", c) end
  local function store(c, g)
    if not finite(g) or g < 0 then
      error(string.format("GOA at C1 = %.6g MPa is not a usable number (%s)", c, tostring(g)), 0)
    end
    memo[key(c)] = g
    hist[#hist + 1] = {c1 = c, goa = g}
    if opts.log then opts.log(c, g, #hist) end
  end
  local ev = {hist = hist}
  function ev.one(c)
    if not (c > 0) then error(string.format("C1 must be positive (got %g)", c), 0) end
    local g = memo[key(c)]
    if g then return g end
    if #hist >= max_runs then
      error(string.format("no convergence within %d runs (last C1 = %.6g MPa)", max_runs, c), 0)
    end
    store(c, goa_of(c))
    return memo[key(c)]
  end
  --- Several C1 at once through opts.goa_of_many when given (else one by one).
  function ev.many(list)
    local todo = {}
    for _, c in ipairs(list) do if not memo[key(c)] then todo[#todo + 1] = c end end
    if #todo > 0 and opts.goa_of_many and #todo > 1 then
      if #hist + #todo > max_runs then
        error(string.format("no convergence within %d runs", max_runs), 0)
      end
      local goas = opts.goa_of_many(todo)
      for i, c in ipairs(todo) do store(c, goas[i]) end
    else
      for _, c in ipairs(todo) do ev.one(c) end
    end
    local out = {}
    for i, c in ipairs(list) do out[i] = memo[key(c)] end
    return out
  end
  return ev
end

local function sorted_table(hist)
  local t = {}
  for i, h in ipairs(hist) do t[i] = {c1 = h.c1, goa = h.goa} end
  table.sort(t, function(a, b) return a.c1 < b.c1 end)
  return t
end

--- d ln GOA / d ln C1 between two points (the local sensitivity; small = C1 poorly determined).
local function log_slope(c_a, g_a, c_b, g_b)
  if c_a == c_b or g_a <= 0 or g_b <= 0 then return nil end
  return (math.log(g_b) - math.log(g_a)) / (math.log(c_b) - math.log(c_a))
end

--- The evaluated point nearest (in ln C1) to c, preferring the other side of the target.
local function neighbour(ev, c, g, target, any_side)
  local near, near_any
  local function closer(h, best) return not best or math.abs(math.log(h.c1 / c)) < math.abs(math.log(best.c1 / c)) end
  for _, h in ipairs(ev.hist) do
    if h.c1 ~= c then
      if closer(h, near_any) then near_any = h end
      if (h.goa > target) ~= (g > target) and closer(h, near) then near = h end
    end
  end
  if any_side then return near_any end
  return near or near_any
end

local function finish(method, ev, target, tol, c, g, extra, probe)
  if probe then
    -- The local slope needs a nearby point: if none is within 25 % in C1, one more run at 10 % towards
    -- the other side of the target (it may also be the better answer).
    local near = neighbour(ev, c, g, target, true)
    if not near or math.abs(math.log(near.c1 / c)) > math.log(1.25) then
      local cp = c * (g > target and 1.1 or 1 / 1.1)
      local gp = ev.one(cp)
      if math.abs(gp - target) < math.abs(g - target) then c, g = cp, gp end
    end
  end
  local res = {
    method = method, target = target, tol = tol, c1 = c, goa = g, runs = #ev.hist,
    error_pct = 100 * (g - target) / target, converged = math.abs(g - target) <= tol * target,
    history = ev.hist, table = sorted_table(ev.hist),
  }
  for k, v in pairs(extra or {}) do res[k] = v end
  if not res.log_slope then
    -- The secant to the nearest evaluated C1, across the target when there is one: it measures how flat
    -- the curve is where C1 may lie.
    local near = neighbour(ev, c, g, target)
    if near then res.log_slope = log_slope(c, g, near.c1, near.goa) end
  end
  if res.log_slope and res.log_slope ~= 0 then
    -- A GOA known to ±tol pins C1 to about ±tol/|slope| (the J-curve's flat end makes this large).
    res.c1_uncertainty_pct = 100 * tol / math.abs(res.log_slope)
  end
  return res
end

--- The thesis algorithm (Fig. 4.3). opts: start (MPa, default 0.1), step (MPa, default = start),
--- tol (for the `converged` flag only, default 0.01), max_runs, jobs + goa_of_many (step look-ahead).
function M.thesis(goa_of, target, opts)
  opts = opts or {}
  local tol = opts.tol or 0.01
  local start = opts.start or 0.1
  local step = opts.step or start
  local jobs = math.max(1, opts.jobs or 1)
  assert(target > 0 and start > 0 and step > 0, "c1.thesis: target, start and step must be positive")
  local ev = evaluator(goa_of, opts)
  local c_hi, g_hi  -- last C1 with GOA above the target
  local c_lo, g_lo  -- first C1 with GOA at or below it
  local g0 = ev.one(start)
  if g0 > target then
    c_hi, g_hi = start, g0
    local k = 1
    while not c_lo do
      local batch = {}
      for j = 0, jobs - 1 do batch[#batch + 1] = start + (k + j) * step end
      local goas = ev.many(batch)
      for j, c in ipairs(batch) do
        if goas[j] <= target then c_lo, g_lo = c, goas[j]; break end
        c_hi, g_hi = c, goas[j]
      end
      k = k + jobs
    end
  else
    c_lo, g_lo = start, g0
    local c = start
    while not c_hi do
      c = c / 2
      local g = ev.one(c)
      if g > target then c_hi, g_hi = c, g else c_lo, g_lo = c, g end
    end
  end
  -- Linear interpolation between the two C1 values around the measured GOA.
  local c_star = c_hi + (target - g_hi) * (c_lo - c_hi) / (g_lo - g_hi)
  local g_star = ev.one(c_star)
  return finish("thesis", ev, target, tol, c_star, g_star, {
    step = step, bracket = {c_hi, c_lo}, log_slope = log_slope(c_hi, g_hi, c_lo, g_lo),
  })
end

--- Bracketing on ln C1 then Brent's method. opts: start (default 0.1 MPa), tol (default 0.01),
--- max_runs, c1_min / c1_max (default 1e-4 / 1e3 MPa), prior_slope (default -0.5: the first step),
--- jobs + goa_of_many (parallel bracketing).
function M.brent(goa_of, target, opts)
  opts = opts or {}
  local tol = opts.tol or 0.01
  local start = opts.start or 0.1
  local jobs = math.max(1, opts.jobs or 1)
  local c_min, c_max = opts.c1_min or 1e-4, opts.c1_max or 1e3
  assert(target > 0 and start > 0, "c1.brent: target and start must be positive")
  local ev = evaluator(goa_of, opts)
  local best_c, best_g
  local function note(c, g)
    if not best_g or math.abs(g - target) < math.abs(best_g - target) then best_c, best_g = c, g end
    return math.abs(g - target) <= tol * target
  end
  local function f_of(g) return math.log(g / target) end

  -- 1. Bracket: f > 0 means the valve opens too wide, so C1 must grow.
  local u0 = math.log(start)
  local g0 = ev.one(start)
  if note(start, g0) then return finish("brent", ev, target, tol, start, g0, {}, true) end
  local f0 = f_of(g0)
  local dir = f0 > 0 and 1 or -1
  local ua, fa, ub, fb = u0, f0, nil, nil
  -- First step: the log-log line of slope opts.prior_slope (default -0.5, the J curve where C1 is
  -- identifiable: valve decks and thesis Fig. 4.5 give -0.4 .. -0.6) through the start predicts the
  -- crossing; overshoot it by 30 % so that one run usually brackets it.
  local prior = math.abs(opts.prior_slope or -0.5)
  local function step_of(want)
    return dir * math.min(math.log(10), math.max(math.log(1.5), math.abs(want) / jobs))
  end
  local du = step_of(1.3 * f0 / prior)
  while true do
    local cands = {}
    for j = 1, jobs do cands[j] = ua + j * du end
    local cs = {}
    for j, u in ipairs(cands) do cs[j] = math.exp(u) end
    if cs[#cs] > c_max or cs[#cs] < c_min then
      error(string.format("the GOA stays %s the target %.4g cm² (%.4g cm² at C1 = %.4g MPa): no C1 in [%g, %g] MPa "
        .. "matches it", dir > 0 and "above" or "below", target, math.exp(fa) * target, math.exp(ua), c_min, c_max), 0)
    end
    local goas = ev.many(cs)
    local found = false
    local u_prev, f_prev = ua, fa
    for j, g in ipairs(goas) do
      if note(cs[j], g) then return finish("brent", ev, target, tol, cs[j], g, {}, true) end
      local f = f_of(g)
      if (f > 0) ~= (f0 > 0) then ub, fb = cands[j], f; found = true; break end
      u_prev, f_prev, ua, fa = ua, fa, cands[j], f
    end
    if found then break end
    -- Next step: the log-log secant through the last two points predicts the crossing; overshoot it a
    -- little so it brackets, and stay within a factor 1.5 .. 10 per step.
    local slope = (fa - f_prev) / (ua - u_prev)
    local want = (slope ~= 0 and slope == slope) and (-fa / slope) * 1.3 or dir * math.log(4)
    if want * dir <= 0 then want = dir * math.log(4) end
    du = step_of(want)
  end

  -- 2. Brent's method (van Wijngaarden-Dekker-Brent) on [ua, ub] in u = ln C1.
  local a, b, c = ua, ub, ub
  local fc = fb
  local d, e = b - a, b - a
  local u_tol = 1e-7
  for _ = 1, 200 do
    if (fb > 0) == (fc > 0) then c, fc = a, fa; d = b - a; e = d end
    if math.abs(fc) < math.abs(fb) then a, b, c = b, c, b; fa, fb, fc = fb, fc, fb end
    local tol1 = 2 * 2.2e-16 * math.abs(b) + 0.5 * u_tol
    local xm = 0.5 * (c - b)
    if math.abs(xm) <= tol1 then break end  -- the bracket is C1 to 1e-7 relative: GOA is flat here
    if math.abs(e) >= tol1 and math.abs(fa) > math.abs(fb) then
      local s = fb / fa
      local p, q
      if a == c then
        p = 2 * xm * s; q = 1 - s  -- secant
      else
        local qq, r = fa / fc, fb / fc  -- inverse quadratic interpolation
        p = s * (2 * xm * qq * (qq - r) - (b - a) * (r - 1))
        q = (qq - 1) * (r - 1) * (s - 1)
      end
      if p > 0 then q = -q end
      p = math.abs(p)
      if 2 * p < math.min(3 * xm * q - math.abs(tol1 * q), math.abs(e * q)) then
        e = d; d = p / q
      else
        d = xm; e = d  -- bisection
      end
    else
      d = xm; e = d
    end
    a, fa = b, fb
    if math.abs(d) > tol1 then b = b + d else b = b + (xm > 0 and tol1 or -tol1) end
    local g = ev.one(math.exp(b))
    fb = f_of(g)
    if note(math.exp(b), g) then break end
  end
  local lo_c, hi_c = math.exp(math.min(b, c)), math.exp(math.max(b, c))
  return finish("brent", ev, target, tol, best_c, best_g, {bracket = {lo_c, hi_c}}, true)
end

--- Dispatches on opts.method ("brent" default, or "thesis").
function M.search(goa_of, target, opts)
  opts = opts or {}
  local m = opts.method or "brent"
  if m == "brent" then return M.brent(goa_of, target, opts) end
  if m == "thesis" then return M.thesis(goa_of, target, opts) end
  error("c1.search: unknown method '" .. tostring(m) .. "' (thesis or brent)", 2)
end

--- C1 at which a curve goa_of reaches `target`, found by bisection to machine precision (for tests and
--- for checking a search against a known model).
function M.exact(goa_of, target, lo, hi)
  local flo = goa_of(lo) - target
  for _ = 1, 200 do
    local mid = math.sqrt(lo * hi)
    local fm = goa_of(mid) - target
    if (fm > 0) == (flo > 0) then lo, flo = mid, fm else hi = mid end
  end
  return math.sqrt(lo * hi)
end

return M
