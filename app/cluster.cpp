// Studies over MPI ranks (-DVALSALVA_MPI=ON, started by mpirun): every rank runs the same script; a
// valsalva.map spreads its cases over the ranks and shares the answers, and calls with effects outside
// a case (valsalva.run, valsalva.execute, files written) happen on rank 0 only, the others receive
// rank 0's result, so that every rank follows the same path through the script.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#ifdef VALSALVA_MPI
#include <mpi.h>
#endif

#include "app/lua_internal.hpp"

namespace valsalva::lua {

namespace {

struct ClusterState {
  Cluster info;
  bool started = false;
  bool in_case = false;
  int saved_out = -1, saved_err = -1;
};

ClusterState& state() {
  static ClusterState s;
  return s;
}

#ifdef VALSALVA_MPI
bool launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

void check_mpi(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw Error(std::string("valsalva: MPI failed in ") + what);
}
#endif

/// Rank 0's answer of a call made by every rank: 'O' + the value, or 'E' + the error message.
std::string broadcast(std::string packet) {
#ifdef VALSALVA_MPI
  std::uint64_t n = packet.size();
  check_mpi(MPI_Bcast(&n, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD), "MPI_Bcast");
  packet.resize(n);
  check_mpi(MPI_Bcast(packet.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
#endif
  return packet;
}

/// A binding whose effects (a run, a program started) happen once: on rank 0, the others receive its
/// one result. Inside a map case, or in one process, it is the binding itself.
int on_rank0(lua_State* L) {
  const int nargs = lua_gettop(L);
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  if (!cluster_shares_calls()) {
    lua_call(L, nargs, 1);
    return 1;
  }
  // push_back/append: GCC 12 warns, wrongly, about assigning literals here (as in lua_map.cpp).
  std::string packet;
  if (cluster().rank == 0) {
    if (lua_pcall(L, nargs, 1, 0) == LUA_OK) {
      packet.push_back('O');
      try {
        serialize_value(L, -1, packet);
      } catch (const std::exception& e) {
        packet.assign(1, 'E');
        packet.append(e.what());
      }
    } else {
      packet.push_back('E');
      packet.append(lua_tostring(L, -1) ? lua_tostring(L, -1) : "(error object)");
    }
  }
  packet = broadcast(std::move(packet));
  lua_settop(L, 0);
  if (packet.empty() || packet.front() != 'O') {
    // The binding's own message lacks the script's file:line (its caller was this C function).
    luaL_where(L, 1);
    lua_pushstring(L, packet.empty() ? "valsalva: no answer from rank 0" : packet.c_str() + 1);
    lua_concat(L, 2);
    return lua_error(L);
  }
  deserialize_value(L, packet, 1);
  return 1;
}

/// io.open on ranks other than 0 outside a case: writes go to /dev/null (rank 0 writes the file).
int follower_open(lua_State* L) {
  const char* mode = luaL_optstring(L, 2, "r");
  if (cluster_follower() && std::strpbrk(mode, "wa+")) {
    lua_pushstring(L, "/dev/null");
    lua_replace(L, 1);
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

/// os.remove / os.rename on ranks other than 0 outside a case: rank 0 does it.
int follower_skip(lua_State* L) {
  if (cluster_follower()) {
    lua_pushboolean(L, 1);
    return 1;
  }
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, LUA_MULTRET);
  return lua_gettop(L);
}

void finalize() {
#ifdef VALSALVA_MPI
  ClusterState& s = state();
  if (!s.started) return;
  std::fflush(nullptr);
  MPI_Finalize();
  s.started = false;
#endif
}

/// os.exit ends the MPI session first (mpirun reports a rank that exits without it as a failure);
/// a map case's child leaves it to its parent.
int exit_after_finalize(lua_State* L) {
  if (!state().in_case) finalize();
  lua_pushvalue(L, lua_upvalueindex(1));
  lua_insert(L, 1);
  lua_call(L, lua_gettop(L) - 1, 0);
  return 0;
}

void wrap(lua_State* L, const char* table, const char* name, lua_CFunction with) {
  lua_getglobal(L, table);
  lua_getfield(L, -1, name);
  lua_pushcclosure(L, with, 1);
  lua_setfield(L, -2, name);
  lua_pop(L, 1);
}

}  // namespace

const Cluster& cluster() { return state().info; }

bool cluster_spreads() { return cluster().size > 1 && !state().in_case; }
bool cluster_shares_calls() { return cluster_spreads(); }
bool cluster_follower() { return cluster().rank > 0 && !state().in_case; }

ClusterSession::ClusterSession() {
#ifdef VALSALVA_MPI
  ClusterState& s = state();
  if (s.started || !launched_by_mpirun()) return;
  check_mpi(MPI_Init(nullptr, nullptr), "MPI_Init");
  s.started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &s.info.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &s.info.size);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &s.info.ranks_on_host);
  MPI_Comm_free(&node);
  if (s.info.rank > 0) {
    // The script's prints and progress come from rank 0; a case's own output is restored in it.
    std::fflush(nullptr);
    s.saved_out = ::dup(STDOUT_FILENO);
    s.saved_err = ::dup(STDERR_FILENO);
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) {
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::close(null);
    }
  }
#endif
}

ClusterSession::~ClusterSession() { finalize(); }

void cluster_enter_case() {
  ClusterState& s = state();
  s.in_case = true;
  if (s.saved_out >= 0) ::dup2(s.saved_out, STDOUT_FILENO);
  if (s.saved_err >= 0) ::dup2(s.saved_err, STDERR_FILENO);
}

void cluster_abort_on_error(const std::string& err, int status) {
#ifdef VALSALVA_MPI
  ClusterState& s = state();
  if (!s.started || s.info.size < 2 || s.in_case) return;
  if (s.saved_err >= 0) ::dup2(s.saved_err, STDERR_FILENO);
  std::fflush(stdout);
  if (s.info.rank > 0) std::fprintf(stderr, "rank %d: ", s.info.rank);
  std::fprintf(stderr, "%s\n", err.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, status);
#endif
}

void cluster_barrier() {
#ifdef VALSALVA_MPI
  if (cluster_spreads()) check_mpi(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
#endif
}

void cluster_share_answers(std::vector<std::string>& answers, std::vector<bool>& have) {
#ifdef VALSALVA_MPI
  if (!cluster_spreads()) return;
  // Each rank's answers as (index, length, bytes) records, gathered on every rank.
  std::string mine;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    if (!have[i]) continue;
    const std::uint64_t head[2] = {i, answers[i].size()};
    mine.append(reinterpret_cast<const char*>(head), sizeof head);
    mine += answers[i];
  }
  const int size = cluster().size;
  int len = static_cast<int>(mine.size());
  std::vector<int> lens(size), offs(size);
  check_mpi(MPI_Allgather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  std::size_t total = 0;
  for (int r = 0; r < size; ++r) {
    offs[r] = static_cast<int>(total);
    total += static_cast<std::size_t>(lens[r]);
  }
  std::string all(total, '\0');
  check_mpi(MPI_Allgatherv(mine.data(), len, MPI_CHAR, all.data(), lens.data(), offs.data(), MPI_CHAR,
                           MPI_COMM_WORLD),
            "MPI_Allgatherv");
  for (std::size_t p = 0; p + 16 <= all.size();) {
    std::uint64_t head[2];
    std::memcpy(head, all.data() + p, sizeof head);
    p += sizeof head;
    if (head[0] >= answers.size() || head[1] > all.size() - p) throw Error("valsalva.map: corrupt answers from a rank");
    answers[head[0]] = all.substr(p, head[1]);
    have[head[0]] = true;
    p += head[1];
  }
#else
  (void)answers;
  (void)have;
#endif
}

void open_cluster(lua_State* L) {
  // valsalva.rank(), valsalva.ranks(): where this process is (0 and 1 without mpirun).
  lua_pushcfunction(L, [](lua_State* L) {
    lua_pushinteger(L, cluster().rank);
    return 1;
  });
  lua_setfield(L, -2, "rank");
  lua_pushcfunction(L, [](lua_State* L) {
    lua_pushinteger(L, cluster().size);
    return 1;
  });
  lua_setfield(L, -2, "ranks");
  if (cluster().size <= 1) return;
  for (const char* name : {"run", "execute"}) {
    lua_getfield(L, -1, name);
    lua_pushcclosure(L, on_rank0, 1);
    lua_setfield(L, -2, name);
  }
  wrap(L, "io", "open", follower_open);
  wrap(L, "os", "remove", follower_skip);
  wrap(L, "os", "rename", follower_skip);
  wrap(L, "os", "exit", exit_after_finalize);
}

}  // namespace valsalva::lua
