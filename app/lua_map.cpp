// valsalva.map: independent cases of a study run concurrently as forked processes. Each child runs
// fn(case) and sends its result table back over a pipe (a compact binary form of plain Lua values);
// the parent shows one progress display and returns the results in case order.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include <fmt/format.h>

#include "app/lua_internal.hpp"

namespace valsalva::lua {

namespace {

// ----- plain values over a pipe -----------------------------------------------------------------------
// Tags: n nil, T/F booleans, i integer, d float, s string, z json.null, t table (pairs, then the
// metatable to restore: R result, O json object, - none).

void put_u64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), sizeof v); }

void serialize(lua_State* L, int i, std::string& out, int depth) {
  i = lua_absindex(L, i);
  if (depth > 100) throw Error("tables nested too deep (a cycle?)");
  switch (lua_type(L, i)) {
    case LUA_TNIL: out += 'n'; return;
    case LUA_TBOOLEAN: out += lua_toboolean(L, i) ? 'T' : 'F'; return;
    case LUA_TNUMBER:
      if (lua_isinteger(L, i)) {
        out += 'i';
        const lua_Integer v = lua_tointeger(L, i);
        out.append(reinterpret_cast<const char*>(&v), sizeof v);
      } else {
        out += 'd';
        const lua_Number v = lua_tonumber(L, i);
        out.append(reinterpret_cast<const char*>(&v), sizeof v);
      }
      return;
    case LUA_TSTRING: {
      std::size_t n = 0;
      const char* s = lua_tolstring(L, i, &n);
      out += 's';
      put_u64(out, n);
      out.append(s, n);
      return;
    }
    case LUA_TLIGHTUSERDATA:
      if (!lua_touserdata(L, i)) {
        out += 'z';
        return;
      }
      break;
    case LUA_TTABLE: {
      out += 't';
      const std::size_t count_at = out.size();
      put_u64(out, 0);
      std::uint64_t count = 0;
      lua_pushnil(L);
      while (lua_next(L, i)) {
        serialize(L, -2, out, depth + 1);
        serialize(L, -1, out, depth + 1);
        lua_pop(L, 1);
        ++count;
      }
      std::memcpy(&out[count_at], &count, sizeof count);
      char meta = '-';
      if (lua_getmetatable(L, i)) {
        luaL_getmetatable(L, "valsalva.Result");
        if (lua_rawequal(L, -1, -2)) meta = 'R';
        lua_pop(L, 1);
        luaL_getmetatable(L, "valsalva.json.object");
        if (lua_rawequal(L, -1, -2)) meta = 'O';
        lua_pop(L, 2);
      }
      out += meta;
      return;
    }
    default: break;
  }
  throw Error(fmt::format("a {} cannot be sent back from a map case (return plain tables, numbers, strings)",
                          luaL_typename(L, i)));
}

struct Reader {
  const char* p;
  const char* end;
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(end - p) < n) throw Error("valsalva.map: truncated result from a child");
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, p, sizeof v);
    p += sizeof v;
    return v;
  }
};

void deserialize(lua_State* L, Reader& r, int depth) {
  luaL_checkstack(L, 4, "valsalva.map");
  const char tag = r.get<char>();
  switch (tag) {
    case 'n': lua_pushnil(L); return;
    case 'T': lua_pushboolean(L, 1); return;
    case 'F': lua_pushboolean(L, 0); return;
    case 'i': lua_pushinteger(L, r.get<lua_Integer>()); return;
    case 'd': lua_pushnumber(L, r.get<lua_Number>()); return;
    case 'z': lua_pushlightuserdata(L, nullptr); return;
    case 's': {
      const auto n = r.get<std::uint64_t>();
      r.need(n);
      lua_pushlstring(L, r.p, n);
      r.p += n;
      return;
    }
    case 't': {
      const auto n = r.get<std::uint64_t>();
      lua_createtable(L, 0, static_cast<int>(std::min<std::uint64_t>(n, 1u << 20)));
      for (std::uint64_t k = 0; k < n; ++k) {
        deserialize(L, r, depth + 1);
        deserialize(L, r, depth + 1);
        if (lua_isnil(L, -2)) {
          lua_pop(L, 2);
          continue;
        }
        lua_rawset(L, -3);
      }
      const char meta = r.get<char>();
      if (meta == 'R') luaL_setmetatable(L, "valsalva.Result");
      if (meta == 'O') luaL_setmetatable(L, "valsalva.json.object");
      return;
    }
    default: throw Error("valsalva.map: corrupt result from a child");
  }
}

// ----- progress -----------------------------------------------------------------------------------------
class Progress {
 public:
  Progress(bool quiet, std::string label, std::size_t total)
      : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1), label_(std::move(label)), total_(total),
        t0_(std::chrono::steady_clock::now()) {}

  /// The single status line (terminals only): done/total, what runs, elapsed time.
  void status(const std::vector<std::string>& running) {
    if (quiet_ || !tty_) return;
    std::string line = fmt::format("{}: {}/{} done, {} running", label_, done_, total_, running.size());
    if (!running.empty()) line += " (" + join(running, ", ") + ")";
    line += fmt::format(", {:.0f} s", elapsed());
    if (line.size() > 150) line = line.substr(0, 147) + "...";
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    std::fflush(stderr);
    shown_ = true;
  }
  void finished(const std::string& name, bool ok, double seconds, const std::vector<std::string>& running) {
    ++done_;
    if (quiet_) return;
    if (tty_) {
      if (!ok) {
        std::fprintf(stderr, "\r\033[K%s: case %s failed after %.1f s\n", label_.c_str(), name.c_str(), seconds);
      }
      status(running);
    } else {
      std::fprintf(stderr, "%s: [%zu/%zu] case %s %s in %.1f s\n", label_.c_str(), done_, total_, name.c_str(),
                   ok ? "done" : "failed", seconds);
      std::fflush(stderr);
    }
  }
  void end() {
    if (!quiet_ && tty_ && shown_) {
      std::fprintf(stderr, "\r\033[K%s: %zu/%zu done in %.1f s\n", label_.c_str(), done_, total_, elapsed());
      std::fflush(stderr);
    }
  }

 private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  bool quiet_, tty_, shown_ = false;
  std::string label_;
  std::size_t total_, done_ = 0;
  std::chrono::steady_clock::time_point t0_;
};

// ----- map ----------------------------------------------------------------------------------------------
struct Running {
  std::size_t index;
  pid_t pid;
  int fd;
  std::string buf;
  std::chrono::steady_clock::time_point start;
};

std::string case_name(lua_State* L, int cases, std::size_t i) {
  lua_rawgeti(L, cases, static_cast<lua_Integer>(i + 1));
  std::string name;
  if (lua_type(L, -1) == LUA_TTABLE) {
    lua_getfield(L, -1, "name");
    if (lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER) name = lua_tostring(L, -1);
    lua_pop(L, 1);
  } else if (lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER) {
    name = lua_tostring(L, -1);
  }
  lua_pop(L, 1);
  return name.empty() ? fmt::format("{}", i + 1) : name;
}

/// What a case's child needs to run fn(case).
struct CaseJob {
  lua_State* L;
  int fn, cases;
  std::size_t index;
};

/// The child's side: fn(case) under a traceback, the answer ('O' value or 'E' message) to `fd`.
void case_body(int fd, void* ctx) {
  const auto& job = *static_cast<CaseJob*>(ctx);
  lua_State* L = job.L;
  cluster_enter_case();
  // The answer: a tag byte, then the value or the message (push_back/append: GCC 12 warns, wrongly,
  // about assigning literals here).
  std::string out;
  lua_pushcfunction(L, lua_traceback);
  const int h = lua_gettop(L);
  lua_pushvalue(L, job.fn);
  lua_rawgeti(L, job.cases, static_cast<lua_Integer>(job.index + 1));
  if (lua_pcall(L, 1, 1, h) == LUA_OK) {
    std::string value;
    try {
      serialize(L, -1, value, 0);
      out.push_back('O');
      out.append(value);
    } catch (const std::exception& e) {
      out.push_back('E');
      out.append("the case's result cannot be sent back: ").append(e.what());
    }
  } else {
    out.push_back('E');
    out.append(lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object)");
  }
  write_all(fd, out);
}

int l_map(lua_State* L) {
  if (lua_type(L, 1) != LUA_TTABLE) throw Error("valsalva.map: expected a list of cases");
  if (!lua_isfunction(L, 2)) throw Error("valsalva.map: expected a function fn(case)");
  check_keys(L, 3, "valsalva.map", {"jobs", "quiet", "label", "keep_going"});
  const std::size_t n = lua_rawlen(L, 1);
  // Over MPI ranks (app/cluster.cpp) case i runs on rank i mod ranks, `jobs` counts the cases at once
  // over all ranks, and the cores of a host are shared by the ranks on it. A case's answer depends on
  // the case only, so the answers are the same for any number of ranks.
  const bool spread = cluster_spreads();
  const int ranks = spread ? cluster().size : 1;
  const int rank_cores = std::max(1, core_count() / (spread ? cluster().ranks_on_host : 1));
  const int jobs_opt = static_cast<int>(opt_number(L, 3, "jobs").value_or(ranks * rank_cores));
  const bool quiet = opt_bool(L, 3, "quiet").value_or(false);
  const bool keep_going = opt_bool(L, 3, "keep_going").value_or(false);
  const std::string label = opt_string(L, 3, "label").value_or("map");
  std::vector<std::size_t> mine;
  for (std::size_t i = 0; i < n; ++i)
    if (!spread || static_cast<int>(i % static_cast<std::size_t>(ranks)) == cluster().rank) mine.push_back(i);
  const int per_rank = (std::max(jobs_opt, 1) + ranks - 1) / ranks;
  const std::size_t jobs = static_cast<std::size_t>(std::clamp<int>(per_rank, 1, static_cast<int>(std::max<std::size_t>(mine.size(), 1))));

  std::vector<std::string> names(n);
  for (std::size_t i = 0; i < n; ++i) names[i] = case_name(L, 1, i);
  std::vector<std::string> answers(n);
  std::vector<bool> have(n, false);
  std::vector<Running> running;
  Progress progress(quiet, label, mine.size());
  std::size_t next = 0;
  bool failed = false;
  const int share = std::max(1, rank_cores / static_cast<int>(jobs));
  cluster_barrier();

  auto running_names = [&] {
    std::vector<std::string> v;
    for (const auto& c : running) v.push_back(names[c.index]);
    return v;
  };

  while (next < mine.size() || !running.empty()) {
    while (running.size() < jobs && next < mine.size() && !(failed && !keep_going)) {
      std::vector<int> others;
      for (const auto& c : running) others.push_back(c.fd);
      CaseJob job{L, 2, 1, mine[next]};
      const int saved = default_ncpu();
      default_ncpu() = share;  // what the child inherits: the children share the cores
      const Child child = fork_child("valsalva.map", others, case_body, &job);
      default_ncpu() = saved;
      running.push_back({mine[next], child.pid, child.fd, {}, std::chrono::steady_clock::now()});
      ++next;
    }
    if (running.empty()) break;
    progress.status(running_names());
    std::vector<pollfd> pfds;
    for (const auto& c : running) pfds.push_back({c.fd, POLLIN, 0});
    const int pr = ::poll(pfds.data(), pfds.size(), 1000);
    if (pr < 0 && errno != EINTR) throw Error("valsalva.map: poll failed");
    for (std::size_t k = running.size(); k-- > 0;) {
      if (pr <= 0 || !(pfds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Running& c = running[k];
      char chunk[65536];
      const ssize_t got = ::read(c.fd, chunk, sizeof chunk);
      if (got > 0) {
        c.buf.append(chunk, static_cast<std::size_t>(got));
        continue;
      }
      if (got < 0 && errno == EINTR) continue;
      ::close(c.fd);
      const int st = wait_child(c.pid);
      const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
      if (c.buf.empty()) c.buf = "Ethe process " + exit_text(st) + " without a result (os.exit?)";
      const bool ok = c.buf.front() == 'O';
      failed = failed || !ok;
      answers[c.index] = std::move(c.buf);
      have[c.index] = true;
      const std::size_t idx = c.index;
      running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      progress.finished(names[idx], ok, secs, running_names());
    }
  }
  progress.end();
  cluster_share_answers(answers, have);
  // Every rank now holds every answer: decide from all of them, so all ranks throw (or go on) together.
  for (std::size_t i = 0; i < n; ++i) failed = failed || (have[i] && answers[i].front() == 'E');

  // Results in case order; with keep_going a second table holds the errors by case index.
  if (failed && !keep_going) {
    for (std::size_t i = 0; i < n; ++i)
      if (have[i] && answers[i].front() == 'E')
        throw Error(fmt::format("valsalva.map: case {} failed: {}", names[i], answers[i].substr(1)));
  }
  lua_createtable(L, static_cast<int>(n), 0);
  lua_newtable(L);
  for (std::size_t i = 0; i < n; ++i) {
    if (!have[i]) continue;
    if (answers[i].front() == 'E') {
      lua_pushstring(L, fmt::format("case {} failed: {}", names[i], answers[i].substr(1)).c_str());
      lua_rawseti(L, -2, static_cast<lua_Integer>(i + 1));
      continue;
    }
    Reader r{answers[i].data() + 1, answers[i].data() + answers[i].size()};
    deserialize(L, r, 0);
    lua_rawseti(L, -3, static_cast<lua_Integer>(i + 1));
  }
  return 2;
}

}  // namespace

void serialize_value(lua_State* L, int index, std::string& out) { serialize(L, index, out, 0); }

void deserialize_value(lua_State* L, const std::string& bytes, std::size_t offset) {
  Reader r{bytes.data() + offset, bytes.data() + bytes.size()};
  deserialize(L, r, 0);
}

void open_map(lua_State* L) {
  lua_pushcfunction(L, guarded<l_map>);
  lua_setfield(L, -2, "map");
}

}  // namespace valsalva::lua
